#include "seahold/servo/task_function.hpp"

#include <cmath>

#include "seahold/core/error.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/servo/interaction_matrix.hpp"

namespace seahold::servo {

namespace {

Vec3 homogeneous(const Vec2& m) { return {m.x(), m.y(), 1.0}; }

// cos(pitch) below this leaves yaw and its rate undefined (gimbal lock of ZYX angles).
constexpr double kMinCosPitch = 1e-6;

core::Result<TwoHalfDTask> thesisTask(const TwoHalfDMeasurement& meas, const TaskOptions& options) {
  const Vec3 n_c = meas.cRd * meas.n_d;
  const std::optional<double> Z =
      options.depth == DepthSource::rho ? depthFromRho(meas.det_H, n_c, meas.m, options.d_star)
                                        : depthFromRatio(meas.Z_ratio, meas.n_d, meas.m_star, options.d_star);
  if (!Z) return core::fail(core::Failure::PointBehindCamera, "controlled point has no positive depth");
  if (!(meas.Z_ratio > 0.0)) return core::fail(core::Failure::PointBehindCamera, "Z/Z* is not positive");
  TwoHalfDTask task;
  task.variant = TaskVariant::thesis;
  const Vec3 thetaU = thetaUFromRotation(meas.cRd.transpose());
  task.e << meas.m - meas.m_star, std::log(meas.Z_ratio), thetaU;  // (6.14)
  task.L = twoHalfDInteraction(meas.m, *Z, thetaU);
  task.m = meas.m;
  task.Z = *Z;
  return task;
}

core::Result<TwoHalfDTask> tiltCompensatedTask(const TwoHalfDMeasurement& meas, const TaskOptions& options) {
  if (!(meas.det_H > 0.0)) return core::fail(core::Failure::PointBehindCamera, "det H is not positive");
  const Mat3 dRc = meas.cRd.transpose();
  const Vec3 rpy = rpyFromRotation(dRc);
  const double phi = rpy[0], theta = rpy[1], psi = rpy[2];
  if (std::abs(std::cos(theta)) < kMinCosPitch) {
    return core::fail(core::Failure::DegenerateAttitude, "pitch at +-90 deg: yaw undefined");
  }
  const Mat3 vRc = Eigen::AngleAxisd(theta, Vec3::UnitY()).toRotationMatrix() *
                   Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
  const Vec3 ray_v = vRc * homogeneous(meas.m);  // X_v / Z
  const Vec3 n_c = meas.cRd * meas.n_d;
  const Vec3 n_v = vRc * n_c;
  if (!(ray_v.z() > 0.0)) return core::fail(core::Failure::PointBehindCamera, "point behind the level camera");
  const Vec2 m_v = ray_v.head<2>() / ray_v.z();
  const double d_c = options.d_star * meas.det_H;
  const double nm = n_v.dot(homogeneous(m_v));
  if (!(nm > 0.0)) return core::fail(core::Failure::PointBehindCamera, "point not on the plane in front");
  TwoHalfDTask task;
  task.variant = TaskVariant::tilt_compensated;
  task.e << m_v - meas.m_star, std::log(meas.det_H), 0.0, 0.0, psi;
  task.m = m_v;
  task.Z = d_c / nm;
  task.L = tiltCompensatedInteraction(m_v, task.Z, vRc, n_c, d_c, phi, theta);
  return task;
}

}  // namespace

std::optional<std::string> TaskOptions::validate() const {
  if (!(d_star > 0.0) || !std::isfinite(d_star)) return "d_star must be a positive finite distance in metres";
  return std::nullopt;
}

std::optional<double> depthFromRho(double det_H, const Vec3& n_c, const Vec2& m, double d_star) {
  const double nm = n_c.dot(homogeneous(m));
  if (!(det_H > 0.0) || !(nm > 0.0)) return std::nullopt;
  return det_H / nm * d_star;  // (6.13)
}

std::optional<double> depthFromRatio(double Z_ratio, const Vec3& n_d, const Vec2& m_star, double d_star) {
  const double nm = n_d.dot(homogeneous(m_star));
  if (!(Z_ratio > 0.0) || !(nm > 0.0)) return std::nullopt;
  return Z_ratio * d_star / nm;
}

core::Result<TwoHalfDTask> twoHalfDTask(const TwoHalfDMeasurement& meas, const TaskOptions& options) {
  const auto invalid = options.validate();
  SEAHOLD_CHECK(!invalid, invalid.value_or(""));
  SEAHOLD_CHECK(isRotation(meas.cRd, 1e-6), "cRd must be a rotation");
  SEAHOLD_CHECK(std::abs(meas.n_d.norm() - 1.0) < 1e-6, "n_d must have unit norm");
  return options.variant == TaskVariant::thesis ? thesisTask(meas, options) : tiltCompensatedTask(meas, options);
}

}  // namespace seahold::servo
