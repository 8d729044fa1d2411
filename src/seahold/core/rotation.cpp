#include "seahold/core/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace seahold {

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

double sinc(double x) {
  // sin(x)/x = 1 - x^2/6 + x^4/120 - ...; the series is exact to double precision below 1e-4.
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

Mat3 rotationFromRpy(const Vec3& rpy) {
  const double cphi = std::cos(rpy[0]), sphi = std::sin(rpy[0]);
  const double cth = std::cos(rpy[1]), sth = std::sin(rpy[1]);
  const double cpsi = std::cos(rpy[2]), spsi = std::sin(rpy[2]);
  Mat3 R;  // (2.3)
  R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,
      spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,
      -sth, cth * sphi, cth * cphi;
  return R;
}

Vec3 rpyFromRotation(const Mat3& R) {
  const double sth = std::clamp(-R(2, 0), -1.0, 1.0);
  const double theta = std::asin(sth);
  if (std::abs(sth) > 1.0 - 1e-12) {
    // Gimbal lock: only psi - sign(theta) phi is defined; take phi = 0.
    const double psi = std::atan2(-R(0, 1), R(1, 1));
    return {0.0, theta, psi};
  }
  return {std::atan2(R(2, 1), R(2, 2)), theta, std::atan2(R(1, 0), R(0, 0))};
}

Vec3 thetaUFromRotation(const Mat3& R) {
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  const double theta = std::acos(c);
  const Vec3 w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(theta) u
  if (theta < 1e-6) return 0.5 * w;  // sin(theta) ~ theta
  if (theta < M_PI - 1e-4) return theta / (2.0 * std::sin(theta)) * w;
  // Near pi: R + I = 2 u u^T (1 - cos) ~ 2 u u^T; take the largest column.
  const Mat3 B = 0.5 * (R + Mat3::Identity());
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3 u = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  if (u.dot(w) < 0) u = -u;
  return theta * u.normalized();
}

Mat3 rotationFromThetaU(const Vec3& thetaU) {
  const double theta = thetaU.norm();
  const Mat3 S = skew(thetaU);
  const double half = sinc(theta / 2.0);
  // (1 - cos theta)/theta^2 = sinc^2(theta/2)/2, well defined at 0.
  return Mat3::Identity() + sinc(theta) * S + 0.5 * half * half * S * S;
}

bool isRotation(const Mat3& R, double tol) {
  return (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() < tol &&
         std::abs(R.determinant() - 1.0) < tol;
}

}  // namespace seahold
