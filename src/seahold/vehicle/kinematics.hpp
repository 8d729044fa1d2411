#pragma once
// Kinematics of an underwater vehicle (thesis 2.1, Fossen's notation).
//
// eta = [x y z phi theta psi]: position of the body origin in the Earth frame W (NED: x north,
//       y east, z down, metres) and ZYX Euler angles (roll, pitch, yaw; radians).
// nu  = [u v w p q r]: linear (m/s) and angular (rad/s) velocity of the body, in the body frame B
//       (x forward, y starboard, z down).
#include "seahold/core/types.hpp"

namespace seahold::vehicle {

/// Sines and cosines of the Euler angles, computed once for J1, J2 and g(eta).
struct EulerTrig {
  double cphi, sphi, cth, sth, cpsi, spsi;
  explicit EulerTrig(const Vec3& rpy);
  Mat3 J1() const;  ///< (2.3)
  Mat3 J2() const;  ///< (2.4), precondition cth != 0
};

/// J1(eta_o) = wRb = Rz(psi) Ry(theta) Rx(phi) (2.3); rotates body vectors into W.
/// Same matrix as seahold::rotationFromRpy.
Mat3 J1(const Vec3& rpy);

/// J2(eta_o) (2.4): maps the body rates [p q r] to the Euler-angle rates [phi theta psi]_dot:
///   [1  s(phi)t(theta)  c(phi)t(theta)]
///   [0  c(phi)         -s(phi)        ]
///   [0  s(phi)/c(theta) c(phi)/c(theta)]
/// Precondition: |theta| < pi/2 (the Euler angles are singular at cos(theta) = 0).
Mat3 J2(const Vec3& rpy);

/// J(eta) = blockdiag(J1, J2) (2.2).
Mat6 J(const Vec6& eta);

/// eta_dot = J(eta) nu (2.1). Precondition: |theta| < pi/2.
Vec6 etaDot(const Vec6& eta, const Vec6& nu);

/// Body-frame current [u_c v_c w_c] = J1^T [X_c Y_c Z_c]_dot (2.28), from the sea current
/// velocity Vc_W (m/s) given in the Earth frame.
Vec3 bodyCurrent(const Vec6& eta, const Vec3& Vc_W);

/// bodyCurrent with the trigonometry already done.
Vec3 bodyCurrent(const EulerTrig& trig, const Vec3& Vc_W);

/// Velocity relative to the water nu_tilde = [u-u_c, v-v_c, w-w_c, p, q, r] (2.29), with the
/// body current from bodyCurrent(eta, Vc_W).
Vec6 relativeVelocity(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W);

}  // namespace seahold::vehicle
