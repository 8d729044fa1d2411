#pragma once
// Sequences with a known homography: a real photograph (the CC0 gravel picture of data/textures)
// seen through plane-to-image maps G_k, frame k = photo(G_k^-1 x) by bicubic warping, so that a
// point at x in frame 0 is at H_k0 x = G_k G_0^-1 x in frame k (the ground truth). Also the
// homography error used by the tracker tests and the plain OpenCV pipeline they compare against.
#include <cmath>
#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "seahold/core/random.hpp"
#include "seahold/core/types.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/robust_homography.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::tracking::test {

/// data/textures/gravel.png (SEAHOLD_DATA_DIR, set by CTest); empty if it cannot be read.
inline cv::Mat gravelPhoto() {
  const char* env = std::getenv("SEAHOLD_DATA_DIR");
  const std::filesystem::path dir = env != nullptr && *env != '\0' ? env : "data";
  return cv::imread((dir / "textures" / "gravel.png").string(), cv::IMREAD_GRAYSCALE);
}

/// Plane (photo) pixels to image pixels: the image centre `c` looks at photo point `centre`,
/// rotated by roll (rad) about the optical axis, scaled by `scale`, then a small perspective
/// (p1, p2 per px) about the image centre.
inline Mat3 viewOf(const Vec2& centre, double roll, double scale, const Vec2& c, double p1 = 0, double p2 = 0) {
  Mat3 T0 = Mat3::Identity(), R = Mat3::Identity(), T1 = Mat3::Identity(), P = Mat3::Identity();
  T0.topRightCorner<2, 1>() = -centre;
  R.topLeftCorner<2, 2>() << scale * std::cos(roll), -scale * std::sin(roll), scale * std::sin(roll),
      scale * std::cos(roll);
  P(2, 0) = p1;
  P(2, 1) = p2;
  T1.topRightCorner<2, 1>() = c;
  Mat3 Tc = Mat3::Identity(), Tci = Mat3::Identity();
  Tc.topRightCorner<2, 1>() = c;
  Tci.topRightCorner<2, 1>() = -c;
  return Tc * P * Tci * T1 * R * T0;
}

/// The frame seen through G (photo -> image), size `size`, times `gain`, plus Gaussian noise.
inline cv::Mat render(const cv::Mat& photo, const Mat3& G, cv::Size size, double gain = 1.0,
                      double noise_sd = 0.0, Rng* rng = nullptr) {
  cv::Mat Gcv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) Gcv.at<double>(r, c) = G(r, c);
  }
  cv::Mat warped;
  photo.convertTo(warped, CV_32F);
  cv::Mat out;
  cv::warpPerspective(warped, out, Gcv, size, cv::INTER_CUBIC, cv::BORDER_REFLECT);
  out *= gain;
  if (noise_sd > 0.0 && rng != nullptr) {
    for (int r = 0; r < out.rows; ++r) {
      for (int c = 0; c < out.cols; ++c) out.at<float>(r, c) += static_cast<float>(rng->normal(0.0, noise_sd));
    }
  }
  cv::Mat out8;
  out.convertTo(out8, CV_8U);
  return out8;
}

inline Vec2 apply(const Mat3& H, const Vec2& x) {
  const Vec3 p = H * Vec3(x.x(), x.y(), 1.0);
  return p.head<2>() / p.z();
}

/// Mean transfer error of H against the truth over a 9 x 9 grid of the image, px.
inline double homographyError(const Mat3& H, const Mat3& truth, cv::Size size) {
  double sum = 0;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) {
      const Vec2 x((size.width - 1) * i / 8.0, (size.height - 1) * j / 8.0);
      sum += (apply(H, x) - apply(truth, x)).norm();
    }
  }
  return sum / 81.0;
}

/// Homography from the tracker's converged features, reference -> current, by RANSAC with a
/// 1 px inlier threshold and a DLT refit on the inliers (the loop's estimator); false with
/// fewer than 4 or a degenerate set.
inline bool estimate(const Tracker& tracker, Mat3& H, Rng& rng) {
  std::vector<Vec2> ref, cur;
  for (const Feature& f : tracker.features()) {
    if (f.tracked() && f.converged) {
      ref.push_back(f.first_px);
      cur.push_back(f.position_px);
    }
  }
  if (ref.size() < 4) return false;
  const auto fit = geometry::fitHomographyRobust(ref, cur, rng, {.inlier_threshold = 1.0});
  if (!fit) return false;
  H = fit->H / fit->H(2, 2);
  return H.allFinite();
}

/// Mean and max distance of the tracked features to their true positions H_true first_px.
struct PositionError {
  double mean = 0.0, max = 0.0;
  int n = 0;
};
inline PositionError positionError(const Tracker& tracker, const Mat3& truth) {
  PositionError e;
  for (const Feature& f : tracker.features()) {
    if (!f.tracked()) continue;
    const double d = (f.position_px - apply(truth, f.first_px)).norm();
    e.mean += d;
    e.max = std::max(e.max, d);
    ++e.n;
  }
  if (e.n > 0) e.mean /= e.n;
  return e;
}

}  // namespace seahold::tracking::test
