#include "seahold/tracking/relocaliser.hpp"

#include <cmath>

#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "seahold/core/error.hpp"

namespace seahold::tracking {

namespace {

cv::Mat grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat g;
  cv::cvtColor(image, g, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return g;
}

/// Signed area of the quadrilateral q0 q1 q2 q3 (shoelace), and whether it is convex with every
/// turn of one sign.
bool convexQuad(const std::vector<Vec2>& q, double& area) {
  double s = 0.0;
  int positive = 0, negative = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec2 &a = q[i], &b = q[(i + 1) % 4], &c = q[(i + 2) % 4];
    s += a.x() * b.y() - b.x() * a.y();
    const double turn = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
    (turn > 0 ? positive : negative) += 1;
  }
  area = 0.5 * s;
  return positive == 4 || negative == 4;
}

}  // namespace

std::optional<std::string> RelocaliserOptions::validate() const {
  if (!(max_keypoints >= 50 && max_keypoints <= 100000))
    return fmt::format("relocaliser max_keypoints must lie in [50, 100000], got {}", max_keypoints);
  if (!(ratio > 0.0 && ratio < 1.0)) return fmt::format("relocaliser ratio must lie in (0, 1), got {}", ratio);
  if (!(ransac_px > 0.0 && ransac_px <= 100.0))
    return fmt::format("relocaliser ransac_px must lie in (0, 100], got {}", ransac_px);
  if (min_inliers < 8) return fmt::format("relocaliser min_inliers must be >= 8, got {}", min_inliers);
  if (!(min_inlier_fraction >= 0.0 && min_inlier_fraction < 1.0))
    return fmt::format("relocaliser min_inlier_fraction must lie in [0, 1), got {}", min_inlier_fraction);
  if (!(max_scale > 1.0 && std::isfinite(max_scale)))
    return fmt::format("relocaliser max_scale must be a finite number > 1, got {}", max_scale);
  const geometry::HomographyQualityOptions gate{.min_inliers = min_inliers,
                                                .min_hull_fraction = min_hull_fraction,
                                                .max_condition = max_condition};
  if (auto problem = gate.validate()) return "relocaliser " + *problem;
  return std::nullopt;
}

std::string_view toString(DescriptorMethod method) { return method == DescriptorMethod::Sift ? "sift" : "orb"; }

std::optional<DescriptorMethod> descriptorMethodFromString(std::string_view name) {
  if (name == "sift") return DescriptorMethod::Sift;
  if (name == "orb") return DescriptorMethod::Orb;
  return std::nullopt;
}

Relocaliser::Relocaliser(const RelocaliserOptions& options) : options_(options) {
  if (auto problem = options_.validate()) throw InputError("relocaliser options", "", "", *problem);
  if (options_.method == DescriptorMethod::Sift) detector_ = cv::SIFT::create(options_.max_keypoints);
  else detector_ = cv::ORB::create(options_.max_keypoints);
}

void Relocaliser::describe(const cv::Mat& image, std::vector<cv::KeyPoint>& keypoints, cv::Mat& descriptors) const {
  keypoints.clear();
  descriptors.release();
  detector_->detectAndCompute(grey(image), cv::noArray(), keypoints, descriptors);
}

void Relocaliser::setReference(const cv::Mat& reference) {
  SEAHOLD_CHECK(!reference.empty() && reference.depth() == CV_8U, "Relocaliser::setReference: an empty or non 8-bit image");
  describe(reference, ref_keypoints_, ref_descriptors_);
  ref_size_ = reference.size();
}

core::Result<Relocalisation> Relocaliser::locate(const cv::Mat& current) const {
  using core::Failure;
  SEAHOLD_CHECK(hasReference(), "Relocaliser::locate: no reference image");
  if (current.empty()) return core::fail(Failure::TooFewPoints, "the current image is empty");
  if (current.depth() != CV_8U) return core::fail(Failure::NonFiniteInput, "the current image is not 8-bit");
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  describe(current, keypoints, descriptors);
  const int need = options_.min_inliers;
  if (static_cast<int>(keypoints.size()) < need || static_cast<int>(ref_keypoints_.size()) < need)
    return core::fail(Failure::TooFewPoints, fmt::format("{} keypoints in the current image and {} in the reference, "
                                                         "need {}", keypoints.size(), ref_keypoints_.size(), need));

  // Ratio test on the two nearest reference descriptors of each current descriptor.
  cv::BFMatcher matcher(options_.method == DescriptorMethod::Sift ? cv::NORM_L2 : cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(descriptors, ref_descriptors_, knn, 2);
  std::vector<cv::Point2f> pr, pc;
  for (const auto& m : knn) {
    if (m.size() < 2 || !(m[0].distance < options_.ratio * m[1].distance)) continue;
    pr.push_back(ref_keypoints_[static_cast<std::size_t>(m[0].trainIdx)].pt);
    pc.push_back(keypoints[static_cast<std::size_t>(m[0].queryIdx)].pt);
  }
  Relocalisation out;
  out.matches = static_cast<int>(pr.size());
  if (out.matches < need)
    return core::fail(Failure::TooFewPoints, fmt::format("{} descriptor matches passed the ratio test, need {}", out.matches, need));

  std::vector<unsigned char> mask;
  const cv::Mat Hcv = cv::findHomography(pr, pc, cv::RANSAC, options_.ransac_px, mask, 2000, 0.999);
  if (Hcv.empty()) return core::fail(Failure::DegenerateConfiguration, "RANSAC found no homography");
  Mat3 H;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) H(r, c) = Hcv.at<double>(r, c);
  if (!H.allFinite() || std::abs(H(2, 2)) < 1e-12)
    return core::fail(Failure::SingularMatrix, "RANSAC's homography is not finite");
  H /= H(2, 2);

  std::vector<Vec2> in_r, in_c;
  double sq = 0.0;
  for (std::size_t i = 0; i < pr.size(); ++i) {
    if (!mask[i]) continue;
    in_r.emplace_back(pr[i].x, pr[i].y);
    in_c.emplace_back(pc[i].x, pc[i].y);
    const Vec3 q = H * in_r.back().homogeneous();
    sq += (q.hnormalized() - in_c.back()).squaredNorm();
  }
  out.inliers = static_cast<int>(in_r.size());
  out.rms_px = out.inliers > 0 ? std::sqrt(sq / out.inliers) : 0.0;
  if (out.inliers < options_.min_inlier_fraction * out.matches)
    return core::fail(Failure::TooFewInliers, fmt::format("{} RANSAC inliers of {} matches, less than {:.0f} %",
                                                          out.inliers, out.matches, 100 * options_.min_inlier_fraction));

  // The gate on the inliers, over the smaller of the two images.
  const geometry::HomographyQualityOptions gate{.min_inliers = need,
                                                .min_hull_fraction = options_.min_hull_fraction,
                                                .max_condition = options_.max_condition};
  const int w = std::min(current.cols, ref_size_.width), h = std::min(current.rows, ref_size_.height);
  const auto q = geometry::checkHomography(H, in_r, in_c, w, h, gate);
  if (!q.ok())
    return core::fail(q.reason == geometry::NoEstimateReason::TooFewInliers ? Failure::TooFewInliers
                                                                            : Failure::DegenerateConfiguration,
                      fmt::format("{}: {}", geometry::toString(q.reason), q.message));

  // H itself: the reference image's corners in front of the camera, a convex image, a
  // plausible scale.
  const double W = ref_size_.width, Hh = ref_size_.height;
  std::vector<Vec2> quad;
  for (const Vec2& p : {Vec2(0, 0), Vec2(W, 0), Vec2(W, Hh), Vec2(0, Hh)}) {
    const Vec3 m = H * p.homogeneous();
    if (!(m(2) > 0)) return core::fail(Failure::DegenerateConfiguration, "the homography maps a corner of the reference "
                                                                         "image behind the camera");
    quad.push_back(m.hnormalized());
  }
  double area = 0.0;
  if (!convexQuad(quad, area) || !(area > 0))
    return core::fail(Failure::DegenerateConfiguration, "the homography folds the reference image (its corners map to "
                                                        "a non-convex or mirrored quadrilateral)");
  const double scale2 = area / (W * Hh), max2 = options_.max_scale * options_.max_scale;
  if (!(scale2 >= 1.0 / max2 && scale2 <= max2))
    return core::fail(Failure::DegenerateConfiguration,
                      fmt::format("the homography scales the reference image's area by {:.3g}, beyond [{:.3g}, {:.3g}]",
                                  scale2, 1.0 / max2, max2));
  out.H_cur_ref = H;
  return out;
}

}  // namespace seahold::tracking
