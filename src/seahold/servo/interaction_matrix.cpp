#include "seahold/servo/interaction_matrix.hpp"

#include <cmath>

#include <Eigen/SVD>

#include "seahold/core/error.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::servo {

namespace {

// Below this angle the quotients of sines lose digits to cancellation; their Taylor series,
// truncated after the Omega^2 term, are exact to double precision there.
constexpr double kSmallAngle = 1e-3;

// beta / Omega^2 with beta = 1 - sinc(Omega)/sinc^2(Omega/2) = 1 - (Omega/2) cot(Omega/2)
// = Omega^2/12 + Omega^4/720 + O(Omega^6).
double betaOverOmegaSquared(double Omega) {
  if (Omega < kSmallAngle) return 1.0 / 12.0 + Omega * Omega / 720.0;
  const double half = sinc(Omega / 2.0);
  return (1.0 - sinc(Omega) / (half * half)) / (Omega * Omega);
}

// (1 - sinc(Omega)) / Omega^2 = 1/6 - Omega^2/120 + O(Omega^4).
double oneMinusSincOverOmegaSquared(double Omega) {
  if (Omega < kSmallAngle) return 1.0 / 6.0 - Omega * Omega / 120.0;
  return (1.0 - sinc(Omega)) / (Omega * Omega);
}

}  // namespace

Mat26 pointInteraction(double x, double y, double Z) {
  SEAHOLD_CHECK(Z > 0.0, "pointInteraction needs a positive depth");
  Mat26 L;  // (7.3)
  L << -1.0 / Z, 0.0, x / Z, x * y, -(1.0 + x * x), y,
       0.0, -1.0 / Z, y / Z, 1.0 + y * y, -x * y, -x;
  return L;
}

MatX6 stackedPointInteraction(std::span<const Vec2> s, std::span<const double> Z) {
  SEAHOLD_CHECK(s.size() == Z.size(), "one depth per point");
  MatX6 L(2 * static_cast<Eigen::Index>(s.size()), 6);
  for (std::size_t i = 0; i < s.size(); ++i) {
    L.middleRows<2>(2 * static_cast<Eigen::Index>(i)) = pointInteraction(s[i].x(), s[i].y(), Z[i]);
  }
  return L;
}

Eigen::Matrix2d cogInteraction(double Z_g) {
  SEAHOLD_CHECK(Z_g > 0.0, "cogInteraction needs a positive depth");
  return -Eigen::Matrix2d::Identity() / Z_g;  // (7.5)
}

Mat3 rotationInteraction(const Vec3& thetaU) {
  const double Omega = thetaU.norm();
  const Mat3 S = skew(thetaU);
  // (6.2) as corrected by A12.
  return Mat3::Identity() + 0.5 * S + betaOverOmegaSquared(Omega) * S * S;
}

Mat3 rotationInteractionInverse(const Vec3& thetaU) {
  const double Omega = thetaU.norm();
  const Mat3 S = skew(thetaU);
  const double half = sinc(Omega / 2.0);
  // (6.21) with the sign of the [l]x term that goes with the corrected (6.2).
  return Mat3::Identity() - 0.5 * half * half * S + oneMinusSincOverOmegaSquared(Omega) * S * S;
}

Mat6 twoHalfDInteraction(const Vec2& m, double Z, const Vec3& thetaU) {
  SEAHOLD_CHECK(Z > 0.0, "twoHalfDInteraction needs a positive depth");
  const double x = m.x(), y = m.y();
  Mat6 L = Mat6::Zero();  // (6.12), rows 4-6 per A12
  L.topLeftCorner<3, 3>() << -1.0 / Z, 0.0, x / Z, 0.0, -1.0 / Z, y / Z, 0.0, 0.0, -1.0 / Z;
  L.topRightCorner<3, 3>() << x * y, -(1.0 + x * x), y, 1.0 + y * y, -x * y, -x, -y, x, 0.0;
  L.bottomRightCorner<3, 3>() = rotationInteraction(thetaU);
  return L;
}

Mat6 tiltCompensatedInteraction(const Vec2& m_v, double Z_v, const Mat3& vRc, const Vec3& n_c, double d_c,
                                double phi, double theta) {
  SEAHOLD_CHECK(Z_v > 0.0 && d_c > 0.0, "tiltCompensatedInteraction needs positive depths");
  const double cth = std::cos(theta);
  SEAHOLD_CHECK(std::abs(cth) > 0.0, "tiltCompensatedInteraction needs |pitch| < 90 deg");
  // psi_dot = [0, sin(phi)/cos(theta), cos(phi)/cos(theta)] w: row 3 of J2^-1 (2.4).
  const Eigen::RowVector3d psiRate(0.0, std::sin(phi) / cth, std::cos(phi) / cth);
  const Mat26 Lp = pointInteraction(m_v.x(), m_v.y(), Z_v);
  Mat6 L = Mat6::Zero();
  L.block<2, 3>(0, 0) = Lp.leftCols<3>() * vRc;
  L.block<2, 3>(0, 3) = Lp.col(5) * psiRate;
  L.block<1, 3>(2, 0) = -n_c.transpose() / d_c;
  L.block<1, 3>(5, 3) = psiRate;
  return L;
}

Mat64 reductionMatrix() {
  Mat64 J_r = Mat64::Zero();  // (6.23)
  J_r(0, 0) = 1.0;
  J_r(1, 1) = 1.0;
  J_r(2, 2) = 1.0;
  J_r(5, 3) = 1.0;
  return J_r;
}

Mat64 reducedInteraction(const Mat6& L) { return L * reductionMatrix(); }  // (6.25)

std::optional<Mat46> reducedPseudoInverse(const Mat64& L_r, double rcond) {
  const Eigen::JacobiSVD<Mat64> svd(L_r);
  const Vec4 sigma = svd.singularValues();
  if (!(sigma[0] > 0.0) || sigma[3] < rcond * sigma[0]) return std::nullopt;
  const Eigen::Matrix4d LtL = L_r.transpose() * L_r;
  return Mat46(LtL.ldlt().solve(L_r.transpose()));  // (6.27)
}

}  // namespace seahold::servo
