#pragma once
// The chapter 6 sensor: ideal projection of known target points, with the tracking noise of
// (6.31) and optionally a bounded image and pixel quantisation.
//
// (6.31): at every period k each 3-D point (camera frame) is moved by n(k) [cos th(k), sin th(k), 1] with
// n ~ N(0, sigma_m), th ~ N(0, 2 pi); sigma_pix = f sigma_m / d* with f = 800 px (6.3.4), so
// sigma_m = sigma_pix d* / 800. As printed, one draw per period is shared by all points
// (per_point = false); per_point draws each point independently.
#include <vector>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/pose.hpp"
#include "seahold/core/random.hpp"
#include "seahold/sim/correspondences.hpp"

namespace seahold::sim {

struct PointSensorOptions {
  bool bounded = false;        ///< false: infinite image plane (the thesis's ch. 6 runs)
  double margin_px = 0.0;
  double sigma_pix = 0.0;
  double noise_depth_m = 3.0;  ///< d* in sigma_m = sigma_pix d* / 800
  bool per_point = false;
  bool quantise_px = false;
};


class PointSensor {
 public:
  PointSensor(camera::Intrinsics K, std::vector<Vec3> points_W, PointSensorOptions options);
  /// Observes the points from camera pose wMc; draws noise from rng. The first observation
  /// defines the desired image (m_star, pixel_star) of every later one.
  const Correspondences& observe(const Pose& wMc, Rng& rng);
  const camera::Intrinsics& intrinsics() const { return K_; }
  std::size_t size() const { return points_W_.size(); }

 private:
  camera::Intrinsics K_;
  std::vector<Vec3> points_W_;
  PointSensorOptions options_;
  Correspondences obs_;
  std::vector<char> desired_visible_;
  bool have_desired_ = false;
};

}  // namespace seahold::sim
