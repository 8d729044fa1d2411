#pragma once
// Rotations: ZYX Euler angles (Fossen's roll phi, pitch theta, yaw psi), skew matrices,
// theta-u (axis-angle) vectors and the cardinal sine.
//
// Notation: aRb rotates vectors expressed in frame b into frame a (p_a = aRb p_b).
#include "seahold/core/types.hpp"

namespace seahold {

/// [v]x such that [v]x w = v x w.
Mat3 skew(const Vec3& v);

/// sinc(x) = sin(x)/x, with sinc(0) = 1 (6.3); a Taylor branch below 1e-4.
double sinc(double x);

/// Rotation from body to Earth for ZYX Euler angles rpy = [phi theta psi]:
/// wRb = Rz(psi) Ry(theta) Rx(phi). This is J1 of (2.3).
Mat3 rotationFromRpy(const Vec3& rpy);

/// Inverse of rotationFromRpy, theta in [-pi/2, pi/2]; at the gimbal lock (|theta| = pi/2)
/// phi is set to 0 and psi absorbs the rotation.
Vec3 rpyFromRotation(const Mat3& R);

/// theta-u vector of R: u theta with |u| = 1, theta in [0, pi]. theta = 0 gives zero.
/// Near theta = pi the axis is taken from the symmetric part of R.
Vec3 thetaUFromRotation(const Mat3& R);

/// Rodrigues' formula: R = I + sinc(theta) [theta u]x + (1 - cos theta)/theta^2 [theta u]x^2.
Mat3 rotationFromThetaU(const Vec3& thetaU);

/// True if R^T R = I and det R = +1 to within tol.
bool isRotation(const Mat3& R, double tol = 1e-9);

}  // namespace seahold
