#include "seahold/vehicle/kinematics.hpp"

#include <cmath>

#include "seahold/core/rotation.hpp"

namespace seahold::vehicle {

Mat3 J1(const Vec3& rpy) { return rotationFromRpy(rpy); }  // (2.3)

Mat3 J2(const Vec3& rpy) {
  const double cphi = std::cos(rpy[0]), sphi = std::sin(rpy[0]);
  const double cth = std::cos(rpy[1]), tth = std::tan(rpy[1]);
  Mat3 T;  // (2.4)
  T << 1.0, sphi * tth, cphi * tth,
      0.0, cphi, -sphi,
      0.0, sphi / cth, cphi / cth;
  return T;
}

Mat6 J(const Vec6& eta) {
  Mat6 Jm = Mat6::Zero();  // (2.2)
  const Vec3 rpy = eta.tail<3>();
  Jm.topLeftCorner<3, 3>() = J1(rpy);
  Jm.bottomRightCorner<3, 3>() = J2(rpy);
  return Jm;
}

Vec6 etaDot(const Vec6& eta, const Vec6& nu) {
  const Vec3 rpy = eta.tail<3>();
  Vec6 d;  // (2.1)
  d.head<3>() = J1(rpy) * nu.head<3>();
  d.tail<3>() = J2(rpy) * nu.tail<3>();
  return d;
}

Vec3 bodyCurrent(const Vec6& eta, const Vec3& Vc_W) {
  return J1(eta.tail<3>()).transpose() * Vc_W;  // (2.28)
}

Vec6 relativeVelocity(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W) {
  Vec6 nu_tilde = nu;
  nu_tilde.head<3>() -= bodyCurrent(eta, Vc_W);
  return nu_tilde;
}

}  // namespace seahold::vehicle
