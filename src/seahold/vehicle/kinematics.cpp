#include "seahold/vehicle/kinematics.hpp"

#include <cmath>

#include "seahold/core/rotation.hpp"

namespace seahold::vehicle {

EulerTrig::EulerTrig(const Vec3& rpy)
    : cphi(std::cos(rpy[0])), sphi(std::sin(rpy[0])), cth(std::cos(rpy[1])), sth(std::sin(rpy[1])),
      cpsi(std::cos(rpy[2])), spsi(std::sin(rpy[2])) {}

Mat3 EulerTrig::J1() const {
  Mat3 R;  // (2.3)
  R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,
      spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,
      -sth, cth * sphi, cth * cphi;
  return R;
}

Mat3 EulerTrig::J2() const {
  const double tth = sth / cth;
  Mat3 T;  // (2.4)
  T << 1.0, sphi * tth, cphi * tth,
      0.0, cphi, -sphi,
      0.0, sphi / cth, cphi / cth;
  return T;
}

Mat3 J1(const Vec3& rpy) { return rotationFromRpy(rpy); }

Mat3 J2(const Vec3& rpy) { return EulerTrig(rpy).J2(); }

Mat6 J(const Vec6& eta) {
  const EulerTrig trig(eta.tail<3>());
  Mat6 Jm = Mat6::Zero();  // (2.2)
  Jm.topLeftCorner<3, 3>() = trig.J1();
  Jm.bottomRightCorner<3, 3>() = trig.J2();
  return Jm;
}

Vec6 etaDot(const Vec6& eta, const Vec6& nu) {
  const EulerTrig trig(eta.tail<3>());
  Vec6 d;  // (2.1)
  d.head<3>() = trig.J1() * nu.head<3>();
  d.tail<3>() = trig.J2() * nu.tail<3>();
  return d;
}

Vec3 bodyCurrent(const Vec6& eta, const Vec3& Vc_W) { return bodyCurrent(EulerTrig(eta.tail<3>()), Vc_W); }

Vec3 bodyCurrent(const EulerTrig& trig, const Vec3& Vc_W) {
  return trig.J1().transpose() * Vc_W;  // (2.28)
}

Vec6 relativeVelocity(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W) {
  Vec6 nu_tilde = nu;
  nu_tilde.head<3>() -= bodyCurrent(eta, Vc_W);
  return nu_tilde;
}

}  // namespace seahold::vehicle
