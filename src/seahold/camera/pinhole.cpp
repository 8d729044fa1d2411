#include "seahold/camera/pinhole.hpp"

#include <cmath>

namespace seahold::camera {

Mat3 Intrinsics::A() const {
  Mat3 A;
  A << alpha_x, skew, x0, 0, alpha_y, y0, 0, 0, 1;
  return A;
}

Mat3 Intrinsics::Ainv() const {
  Mat3 Ai;  // closed-form inverse of the upper-triangular A
  Ai << 1.0 / alpha_x, -skew / (alpha_x * alpha_y), (skew * y0 - alpha_y * x0) / (alpha_x * alpha_y),
      0, 1.0 / alpha_y, -y0 / alpha_y, 0, 0, 1;
  return Ai;
}

std::optional<std::string> Intrinsics::validate() const {
  for (double v : {alpha_x, alpha_y, skew, x0, y0})
    if (!std::isfinite(v)) return "intrinsics must be finite numbers";
  if (alpha_x <= 0 || alpha_y <= 0) return "focal lengths alpha_x, alpha_y must be positive";
  if (width <= 0 || height <= 0) return "image width and height must be positive";
  return std::nullopt;
}

Vec2 pixelFromNormalised(const Intrinsics& K, const Vec2& m) {
  return {K.alpha_x * m.x() + K.skew * m.y() + K.x0, K.alpha_y * m.y() + K.y0};
}

Vec2 normalisedFromPixel(const Intrinsics& K, const Vec2& p) {
  const double y = (p.y() - K.y0) / K.alpha_y;
  return {(p.x() - K.x0 - K.skew * y) / K.alpha_x, y};
}

bool insideImage(const Intrinsics& K, const Vec2& p, double margin) {
  return p.x() >= margin && p.y() >= margin && p.x() < K.width - margin && p.y() < K.height - margin;
}

std::optional<Vec2> projectNormalised(const Vec3& p_c, double min_depth) {
  if (!(p_c.z() > min_depth)) return std::nullopt;
  return Vec2(p_c.x() / p_c.z(), p_c.y() / p_c.z());
}

}  // namespace seahold::camera
