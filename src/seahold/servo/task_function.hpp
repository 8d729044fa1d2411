#pragma once
// The 2 1/2 D task function (6.14) of a controlled point, and the tilt-compensated variant of
// A9, from what the homography estimator gives each period. Frames and the twist convention
// are those of interaction_matrix.hpp.
//
// Estimator quantities (TwoHalfDMeasurement):
//   cRd      rotation current <- desired (4.3.3)
//   n_d      unit normal of the target plane in D: n_d^T X_d = d* for its points X_d
//   det_H    det H = d_c / d*, current over desired camera-to-plane distance (A11)
//   m, m*    normalised co-ordinates of the controlled point now and at the start
//   Z_ratio  Z / Z* of the controlled point (6.6)
// d* itself is not observable; it is estimated off-line (6.13) and given in TaskOptions.
//
// Thesis task (6.14):  e = [x - x*, y - y*, ln(Z/Z*), Omega l],  Omega l = theta-u of cRd^T.
// Depth of the controlled point, needed by L (6.12): with n_c = cRd n_d the normal in C,
//     Z = rho d*,  rho = det H / (n_c^T m~)                                          (6.13)
// or  Z = (Z/Z*) Z*,  Z* = d* / (n_d^T m~*).
//
// Why the thesis task settles off station (A9). Under a current the vehicle rolls and pitches
// by a few degrees at equilibrium, and those angles are not actuated. A camera at the start
// position but pitched by theta sees the point below it at x = -tan(theta) instead of x* = 0
// (rotate [0 0 d*] by Ry(theta)^T). The integral action of (6.26) acts on x - x*, not on the
// pose, so it moves the vehicle until the image error vanishes: by d* tan(theta) along x
// (and d* tan(phi) along y for roll). With d* = 3 m and 2.7 deg of pitch that is 14 cm. The
// tilt also moves Z of the controlled point (Z = d_c / (n_c^T m~)), biasing heave, and puts
// roll and pitch into Omega l, which L_r^+ folds into the yaw demand.
//
// Tilt-compensated task (A9). The homography gives cRd, so the attitude of C relative to the
// level desired camera D (the vehicle starts level) is known: dRc = cRd^T = Rz(psi) Ry(theta)
// Rx(phi). Let V be a virtual camera at C's origin with dRv = Rz(psi): level, with only the
// yaw between D and C. The controlled point seen from V is X_v = vRc X_c, vRc = Ry(theta) Rx(phi),
// m_v = (X_v/Z_v, Y_v/Z_v). Then
//     e = [x_v - x*, y_v - y*, ln(d_c / d*) = ln det H, 0, 0, psi]
// is zero exactly when C is at the start position with the start heading, whatever the roll
// and pitch: m_v depends only on C's position and yaw, and so does d_c (the distance from a
// point to a plane does not depend on the orientation of the camera at that point). Heave
// uses ln det H rather than ln(Z/Z*) because Z of the point moves with the tilt. The rotation
// part keeps only the yaw: the theta-u vector of Rz(psi) is [0 0 psi].
// Its interaction matrix is tiltCompensatedInteraction (interaction_matrix.hpp).
#include <optional>
#include <string>

#include "seahold/core/types.hpp"
#include "seahold/core/result.hpp"

namespace seahold::servo {

struct TwoHalfDMeasurement {
  Mat3 cRd = Mat3::Identity();  ///< rotation current <- desired
  Vec3 n_d = Vec3::UnitZ();     ///< unit plane normal in D
  double det_H = 1.0;           ///< d_c / d*
  Vec2 m = Vec2::Zero();        ///< controlled point now, normalised
  Vec2 m_star = Vec2::Zero();   ///< controlled point at the start, normalised
  double Z_ratio = 1.0;         ///< Z / Z* of the controlled point
};

enum class TaskVariant {
  thesis,            ///< (6.14) as in the thesis
  tilt_compensated,  ///< A9: virtual level camera, heave on ln det H, yaw only
};

enum class DepthSource {
  rho,    ///< Z = rho d* (6.13)
  ratio,  ///< Z = (Z/Z*) Z*, Z* = d* / (n_d^T m*)
};

struct TaskOptions {
  TaskVariant variant = TaskVariant::thesis;
  double d_star = 3.0;  ///< m, distance from D to the plane, estimated off-line (R6.3)
  DepthSource depth = DepthSource::rho;
  /// Empty when valid, else a sentence naming what is wrong.
  std::optional<std::string> validate() const;
};

struct TwoHalfDTask {
  Vec6 e = Vec6::Zero();  ///< task (6.14) or its tilt-compensated variant
  Mat6 L = Mat6::Zero();  ///< e_dot = L nu_s
  Vec2 m = Vec2::Zero();  ///< the controlled point the task uses (m, or m_v through V)
  double Z = 0.0;         ///< m, its depth (in C, or in V for the tilt-compensated task)
  TaskVariant variant = TaskVariant::thesis;
};

/// Z = rho d* with rho = det H / (n_c^T m~) (6.13); nullopt when det H <= 0 or n_c^T m~ <= 0.
std::optional<double> depthFromRho(double det_H, const Vec3& n_c, const Vec2& m, double d_star);

/// Z = (Z/Z*) d* / (n_d^T m~*); nullopt when Z/Z* <= 0 or n_d^T m~* <= 0.
std::optional<double> depthFromRatio(double Z_ratio, const Vec3& n_d, const Vec2& m_star, double d_star);

/// The task and its interaction matrix for one period. Preconditions (checked): cRd is a
/// rotation, n_d has unit norm, options valid. Fails with point_behind_camera for a
/// non-positive det H, Z/Z* or depth, and with degenerate_attitude for a pitch at +-90 deg
/// (tilt-compensated only).
core::Result<TwoHalfDTask> twoHalfDTask(const TwoHalfDMeasurement& meas, const TaskOptions& options = {});

}  // namespace seahold::servo
