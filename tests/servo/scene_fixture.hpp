#pragma once
// Exact geometry of a planar scene seen from a desired camera D and a current camera C, used
// as the oracle of the servo tests: the estimator's quantities are computed from the poses.
#include <cmath>

#include "seahold/core/pose.hpp"
#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/servo/task_function.hpp"

namespace seahold::servo::test {

struct PlanarScene {
  Vec3 n_d = Vec3::UnitZ();  ///< unit normal in D
  double d_star = 3.0;       ///< n_d^T X_d = d_star
  Vec3 P_d{0.0, 0.0, 3.0};   ///< the controlled point, on the plane, in D
};

/// A random plane tilted up to max_tilt from the optical axis, at 1-4 m, and a controlled point
/// on it seen at |x|, |y| <= 0.4 from D.
inline PlanarScene randomScene(Rng& rng, double max_tilt = 0.7) {
  PlanarScene s;
  const double tilt = rng.uniform(0.0, max_tilt), az = rng.uniform(-M_PI, M_PI);
  s.n_d = Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
  s.d_star = rng.uniform(1.0, 4.0);
  const Vec3 ray(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), 1.0);
  s.P_d = s.d_star / s.n_d.dot(ray) * ray;
  return s;
}

/// A scene whose controlled point is seen at m_star from D.
inline PlanarScene sceneWithPoint(const Vec3& n_d, double d_star, const Vec2& m_star) {
  PlanarScene s;
  s.n_d = n_d.normalized();
  s.d_star = d_star;
  const Vec3 ray(m_star.x(), m_star.y(), 1.0);
  s.P_d = d_star / s.n_d.dot(ray) * ray;
  return s;
}

/// exp of a body twist xi = [v; w] (one unit of time): the pose of the moved frame in the old.
inline Pose se3Exp(const Vec6& xi) {
  const Vec3 v = xi.head<3>(), w = xi.tail<3>();
  const double th = w.norm();
  const Mat3 S = skew(w);
  const double half = sinc(th / 2.0);
  const double a = 0.5 * half * half;                                         // (1 - cos)/th^2
  const double b = th < 1e-4 ? 1.0 / 6.0 - th * th / 120.0 : (th - std::sin(th)) / (th * th * th);
  Pose M;
  M.R = rotationFromThetaU(w);
  M.t = (Mat3::Identity() + a * S + b * S * S) * v;
  return M;
}

/// The estimator's quantities for camera pose dMc (pose of C in D), exactly.
inline TwoHalfDMeasurement measure(const PlanarScene& s, const Pose& dMc) {
  const Pose cMd = dMc.inverse();
  const Vec3 X_c = cMd * s.P_d;
  TwoHalfDMeasurement m;
  m.cRd = cMd.R;
  m.n_d = s.n_d;
  m.det_H = (s.d_star - s.n_d.dot(dMc.t)) / s.d_star;
  m.m = X_c.head<2>() / X_c.z();
  m.m_star = s.P_d.head<2>() / s.P_d.z();
  m.Z_ratio = X_c.z() / s.P_d.z();
  return m;
}

inline Pose poseFromRpyAndPosition(const Vec3& rpy, const Vec3& t) { return {rotationFromRpy(rpy), t}; }

}  // namespace seahold::servo::test
