#include "seahold/geometry/hartley.hpp"

#include <algorithm>
#include <cmath>

namespace seahold::geometry {

Mat3 HartleyTransform::T() const {
  Mat3 T;
  T << 1.0 / scale, 0.0, -centroid.x() / scale,  //
      0.0, 1.0 / scale, -centroid.y() / scale,    //
      0.0, 0.0, 1.0;
  return T;
}

Mat3 HartleyTransform::Tinv() const {
  Mat3 Ti;
  Ti << scale, 0.0, centroid.x(),  //
      0.0, scale, centroid.y(),     //
      0.0, 0.0, 1.0;
  return Ti;
}

// (4.15)
std::optional<HartleyTransform> hartleyTransform(std::span<const Vec2> points, double min_scale) {
  if (points.empty()) return std::nullopt;
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : points) c += p;
  c /= static_cast<double>(points.size());
  double sum = 0.0;
  for (const Vec2& p : points) sum += (p - c).norm();
  const double s = sum / (static_cast<double>(points.size()) * std::sqrt(2.0));
  if (!std::isfinite(s) || !c.allFinite() || s <= min_scale * std::max(1.0, c.norm())) return std::nullopt;
  return HartleyTransform{c, s};
}

}  // namespace seahold::geometry
