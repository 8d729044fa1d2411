#include "seahold/sim/point_sensor.hpp"

#include <cmath>
#include <limits>

namespace seahold::sim {

namespace {
constexpr double kNoiseFocalPx = 800.0;  // f of sigma_pix = f sigma_m / d* (6.3.4)
}

PointSensor::PointSensor(camera::Intrinsics K, std::vector<Vec3> points_W, PointSensorOptions options)
    : K_(K), points_W_(std::move(points_W)), options_(options) {
  // NaN until a point is first projected (a point behind the camera has no image).
  const Vec2 missing = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  obs_.m.assign(points_W_.size(), missing);
  obs_.pixel.assign(points_W_.size(), missing);
  obs_.visible.assign(points_W_.size(), 0);
}

const Correspondences& PointSensor::observe(const Pose& wMc, Rng& rng) {
  const Pose cMw = wMc.inverse();
  const double sigma_m = options_.sigma_pix * options_.noise_depth_m / kNoiseFocalPx;
  auto draw = [&] {  // (6.31)
    const double n = rng.normal(0.0, 1.0) * sigma_m;
    const double th = rng.normal(0.0, 2.0 * M_PI);
    return Vec3(n * std::cos(th), n * std::sin(th), n);
  };
  const Vec3 shared = sigma_m > 0 && !options_.per_point ? draw() : Vec3::Zero();
  obs_.num_visible = 0;
  for (std::size_t i = 0; i < points_W_.size(); ++i) {
    const Vec3 offset = sigma_m > 0 ? (options_.per_point ? draw() : shared) : Vec3::Zero();
    const auto m = camera::projectNormalised(cMw * points_W_[i] + offset);
    obs_.visible[i] = 0;
    if (!m) continue;
    Vec2 px = camera::pixelFromNormalised(K_, *m);
    if (options_.quantise_px) px = px.array().round();
    // Outside a bounded image the projection is still recorded (so a point that starts out of
    // view has a defined pixel_star), but the point is not seen.
    obs_.pixel[i] = px;
    obs_.m[i] = options_.quantise_px ? camera::normalisedFromPixel(K_, px) : *m;
    if (options_.bounded && !camera::insideImage(K_, px, options_.margin_px)) continue;
    obs_.visible[i] = 1;
    ++obs_.num_visible;
  }
  if (!have_desired_) {
    obs_.m_star = obs_.m;
    obs_.pixel_star = obs_.pixel;
    desired_visible_ = obs_.visible;
    have_desired_ = true;
  }
  for (std::size_t i = 0; i < points_W_.size(); ++i)  // a point never seen at the start has no m*
    if (obs_.visible[i] && !desired_visible_[i]) obs_.visible[i] = 0, --obs_.num_visible;
  for (std::size_t i = 0; i < points_W_.size(); ++i)
    if (!obs_.visible[i]) obs_.pixel[i] = obs_.pixel_star[i];
  return obs_;
}

}  // namespace seahold::sim
