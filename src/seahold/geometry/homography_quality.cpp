#include "seahold/geometry/homography_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "seahold/core/error.hpp"
#include "seahold/geometry/hartley.hpp"

namespace seahold::geometry {

std::string_view toString(NoEstimateReason reason) {
  switch (reason) {
    case NoEstimateReason::None: return "";
    case NoEstimateReason::TooFewFeatures: return "too_few_features";
    case NoEstimateReason::FitFailed: return "fit_failed";
    case NoEstimateReason::TooFewInliers: return "too_few_inliers";
    case NoEstimateReason::TooLittleSpread: return "too_little_spread";
    case NoEstimateReason::IllConditioned: return "ill_conditioned";
    case NoEstimateReason::InconsistentMotion: return "inconsistent_motion";
    case NoEstimateReason::FrameUnusable: return "frame_unusable";
    case NoEstimateReason::Decomposition: return "decomposition_failed";
  }
  return "unknown";
}

std::optional<std::string> HomographyQualityOptions::validate() const {
  if (min_inliers < 4) return fmt::format("min_inliers must be >= 4, got {}", min_inliers);
  if (!(min_hull_fraction > 0.0 && min_hull_fraction < 1.0))
    return fmt::format("min_hull_fraction must lie in (0, 1), got {}", min_hull_fraction);
  if (!(min_aspect > 0.0 && min_aspect <= 1.0)) return fmt::format("min_aspect must lie in (0, 1], got {}", min_aspect);
  if (!(max_condition > 1.0 && std::isfinite(max_condition)))
    return fmt::format("max_condition must be a finite number > 1, got {}", max_condition);
  if (!(basin_px >= 0.0 && std::isfinite(basin_px))) return fmt::format("basin_px must be finite and >= 0, got {}", basin_px);
  return std::nullopt;
}

double convexHullArea(std::span<const Vec2> points) {
  if (points.size() < 3) return 0.0;
  std::vector<Vec2> p(points.begin(), points.end());
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  double area = 0.0;  // shoelace over the k - 1 distinct vertices
  for (std::size_t i = 0; i + 1 < k; ++i) area += hull[i].x() * hull[i + 1].y() - hull[i + 1].x() * hull[i].y();
  return 0.5 * std::abs(area);
}

double dltConditionNumber(std::span<const Vec2> p_d, std::span<const Vec2> p_c) {
  SEAHOLD_CHECK(p_d.size() == p_c.size(), "dltConditionNumber: point sets differ in size");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (p_d.size() < 4) return kInf;
  const auto Td = hartleyTransform(p_d), Tc = hartleyTransform(p_c);
  if (!Td || !Tc) return kInf;
  // A^T A of the two rows per correspondence of (4.31): [0 -x~ y' x~ ; x~ 0 -x' x~].
  Eigen::Matrix<double, 9, 9> AtA = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> r1, r2;
  for (std::size_t i = 0; i < p_d.size(); ++i) {
    const Vec3 x = Td->apply(p_d[i]).homogeneous();
    const Vec2 xc = Tc->apply(p_c[i]);
    r1 << 0, 0, 0, -x(0), -x(1), -x(2), xc.y() * x(0), xc.y() * x(1), xc.y() * x(2);
    r2 << x(0), x(1), x(2), 0, 0, 0, -xc.x() * x(0), -xc.x() * x(1), -xc.x() * x(2);
    AtA.noalias() += r1 * r1.transpose() + r2 * r2.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(AtA, Eigen::EigenvaluesOnly);
  const auto& l = eig.eigenvalues();  // ascending: l(0) ~ sigma_9^2, l(1) = sigma_8^2
  if (!(l(1) > 0.0)) return kInf;
  return std::sqrt(l(8) / l(1));
}

HomographyQuality checkHomography(const Mat3& H, std::span<const Vec2> p_d, std::span<const Vec2> p_c, int width,
                                  int height, const HomographyQualityOptions& o, const std::optional<Mat3>& H_prev,
                                  int frames_since_previous) {
  SEAHOLD_CHECK(p_d.size() == p_c.size(), "checkHomography: point sets differ in size");
  SEAHOLD_CHECK(width > 0 && height > 0, "checkHomography: the image must have a positive size");
  HomographyQuality q;
  q.num_inliers = static_cast<int>(p_d.size());
  auto refuse = [&q](NoEstimateReason r, std::string msg) {
    q.reason = r;
    q.message = std::move(msg);
    return q;
  };
  bool finite = H.allFinite();
  for (std::size_t i = 0; i < p_d.size() && finite; ++i) finite = p_d[i].allFinite() && p_c[i].allFinite();
  if (!finite) return refuse(NoEstimateReason::FitFailed, "a non-finite homography or inlier");
  if (q.num_inliers < o.min_inliers)
    return refuse(NoEstimateReason::TooFewInliers, fmt::format("{} inliers, fewer than {}", q.num_inliers, o.min_inliers));

  const double area = static_cast<double>(width) * height;
  q.hull_fraction = std::min(convexHullArea(p_d), convexHullArea(p_c)) / area;
  // sigma_min / sigma_max of the centred cloud: the square root of the scatter's eigenvalue ratio.
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : p_c) c += p;
  c /= static_cast<double>(p_c.size());
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for (const Vec2& p : p_c) S += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
  es.computeDirect(S, Eigen::EigenvaluesOnly);
  const Vec2 ev = es.eigenvalues().cwiseMax(0.0);
  q.aspect = ev(1) > 0 ? std::sqrt(ev(0) / ev(1)) : 0.0;
  if (q.hull_fraction < o.min_hull_fraction)
    return refuse(NoEstimateReason::TooLittleSpread,
                  fmt::format("the inliers cover {:.3g} % of the image, less than {:.3g} %", 100 * q.hull_fraction,
                              100 * o.min_hull_fraction));
  if (q.aspect < o.min_aspect)
    return refuse(NoEstimateReason::TooLittleSpread,
                  fmt::format("the inliers are nearly collinear (spread ratio {:.3g} < {:.3g})", q.aspect, o.min_aspect));

  q.condition = dltConditionNumber(p_d, p_c);
  if (!(q.condition <= o.max_condition))
    return refuse(NoEstimateReason::IllConditioned,
                  fmt::format("condition number {:.3g} of the normalised DLT system exceeds {:.3g}", q.condition,
                              o.max_condition));

  if (H_prev && o.basin_px > 0) {
    for (const Vec2& p : p_d) {
      const Vec3 a = H * p.homogeneous(), b = *H_prev * p.homogeneous();
      if (!(a(2) > 0) || !(b(2) > 0)) {
        q.motion_change_px = std::numeric_limits<double>::infinity();
        break;
      }
      q.motion_change_px = std::max(q.motion_change_px, (a.hnormalized() - b.hnormalized()).norm());
    }
    const double limit = o.basin_px * std::max(1, frames_since_previous);
    if (!(q.motion_change_px <= limit))
      return refuse(NoEstimateReason::InconsistentMotion,
                    fmt::format("the features moved {:.3g} px since the last estimate, more than the tracker's basin "
                                "({:.3g} px)",
                                q.motion_change_px, limit));
  }
  return q;
}

}  // namespace seahold::geometry
