#pragma once
// Rigid transforms in the visual-servoing notation: aMb is the pose of frame b in frame a,
// so p_a = aMb * p_b. Compose only when the inner letters match: wMc = wMb * bMc.
// Frames: W (Earth, NED), B (body), C (camera), D (desired camera), O (target).
#include "seahold/core/types.hpp"

namespace seahold {

struct Pose {
  Mat3 R = Mat3::Identity();  ///< aRb
  Vec3 t = Vec3::Zero();      ///< atb: origin of b expressed in a

  static Pose identity() { return {}; }

  /// aMb * bMc = aMc (4.2)
  Pose operator*(const Pose& bMc) const { return {R * bMc.R, R * bMc.t + t}; }
  /// p_a = aMb p_b
  Vec3 operator*(const Vec3& p_b) const { return R * p_b + t; }
  /// bMa = aMb^-1 = [aRb^T, -aRb^T atb] (4.3)
  Pose inverse() const { return {R.transpose(), -R.transpose() * t}; }
  /// 4x4 homogeneous matrix (4.1)
  Mat4 matrix() const {
    Mat4 T = Mat4::Identity();
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = t;
    return T;
  }
};

/// Pose of the body in the Earth frame from Fossen's eta = [x y z phi theta psi].
Pose poseFromEta(const Vec6& eta);

}  // namespace seahold
