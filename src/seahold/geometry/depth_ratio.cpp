#include "seahold/geometry/depth_ratio.hpp"

#include <cmath>

namespace seahold::geometry {

namespace {
std::optional<double> positiveFinite(double v) {
  if (std::isfinite(v) && v > 0.0) return v;
  return std::nullopt;
}
}  // namespace

// (6.6)
std::optional<double> depthRatio(const Mat3& H, const Mat3& cRd, const Vec3& n_d, const Vec2& m_d, const Vec2& m_c) {
  const double num = n_d.dot(m_d.homogeneous());
  const double den = (cRd * n_d).dot(m_c.homogeneous());
  if (!(num > 0.0) || !(den > 0.0)) return std::nullopt;
  return positiveFinite(H.determinant() * num / den);
}

// (6.13)
std::optional<double> depthOverDesiredDistance(const Mat3& H, const Mat3& cRd, const Vec3& n_d, const Vec2& m_c) {
  const double den = (cRd * n_d).dot(m_c.homogeneous());
  if (!(den > 0.0)) return std::nullopt;
  return positiveFinite(H.determinant() / den);
}

}  // namespace seahold::geometry
