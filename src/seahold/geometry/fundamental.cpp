#include "seahold/geometry/fundamental.hpp"

#include <cmath>

#include <Eigen/SVD>

#include "seahold/geometry/hartley.hpp"
#include "seahold/geometry/null_vector.hpp"

namespace seahold::geometry {

namespace {

bool allFinite(std::span<const Vec2> pts) {
  for (const Vec2& p : pts)
    if (!p.allFinite()) return false;
  return true;
}

double rmsSampson(const Mat3& F, std::span<const Vec2> p_d, std::span<const Vec2> p_c) {
  if (p_d.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < p_d.size(); ++i) {
    const Vec3 a = p_d[i].homogeneous(), b = p_c[i].homogeneous();
    const Vec3 Fa = F * a, Ftb = F.transpose() * b;
    const double r = b.dot(Fa);
    const double g = Fa.head<2>().squaredNorm() + Ftb.head<2>().squaredNorm();
    if (g > 0.0) sum += r * r / g;
  }
  return std::sqrt(sum / static_cast<double>(p_d.size()));
}

}  // namespace

std::optional<std::string> EpipolarFitOptions::validate() const {
  if (!(min_singular_ratio > 0.0 && min_singular_ratio < 1.0))
    return "min_singular_ratio must lie in (0, 1), got " + std::to_string(min_singular_ratio);
  return std::nullopt;
}

// (4.13)-(4.17)
core::Result<FundamentalFit> fitFundamental8Point(std::span<const Vec2> p_d, std::span<const Vec2> p_c,
                                            const EpipolarFitOptions& options) {
  SEAHOLD_CHECK(p_d.size() == p_c.size(), "fitFundamental8Point: point sets differ in size");
  using R = core::Result<FundamentalFit>;
  const std::size_t n = p_d.size();
  if (n < 8) return R::failed(core::Failure::TooFewPoints, "the 8-point algorithm needs at least 8 correspondences");
  if (!allFinite(p_d) || !allFinite(p_c))
    return R::failed(core::Failure::NonFiniteInput, "a point co-ordinate is not finite");
  const auto Td = hartleyTransform(p_d);
  const auto Tc = hartleyTransform(p_c);
  if (!Td || !Tc) return R::failed(core::Failure::DegenerateConfiguration, "all points coincide in one view");

  Mat9 QtQ = Mat9::Zero();
  Vec9 q;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = Td->apply(p_d[i]);
    const Vec2 b = Tc->apply(p_c[i]);
    const double x = a.x(), y = a.y(), xp = b.x(), yp = b.y();
    q << xp * x, xp * y, xp, yp * x, yp * y, yp, x, y, 1.0;  // (4.13)
    QtQ.noalias() += q * q.transpose();
  }
  const NullVector nv = smallestEigenvector(QtQ);
  if (!(nv.trace > 0.0) || std::sqrt(nv.lambda1 / nv.trace) < options.min_singular_ratio)
    return R::failed(core::Failure::DegenerateConfiguration,
                     "the 8-point system has a null space of dimension > 1 (planar scene, pure rotation or repeated points)");
  const Vec9& f = nv.h;
  Mat3 Fhat;
  Fhat << f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8);

  const Eigen::JacobiSVD<Mat3> svd(Fhat, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Vec3 sigma = svd.singularValues();
  sigma(2) = 0.0;  // (4.16)
  const Mat3 Frank2 = svd.matrixU() * sigma.asDiagonal() * svd.matrixV().transpose();
  Mat3 F = Tc->T().transpose() * Frank2 * Td->T();  // (4.17)
  const double norm = F.norm();
  if (!(norm > 0.0) || !std::isfinite(norm))
    return R::failed(core::Failure::SingularMatrix, "the fundamental matrix vanished");
  F /= norm;

  FundamentalFit fit;
  fit.F = F;
  fit.num_points = static_cast<int>(n);
  fit.rms_sampson = rmsSampson(F, p_d, p_c);
  return fit;
}

// (4.21)
Mat3 essentialFromFundamental(const Mat3& F, const Mat3& A) {
  const Mat3 E = A.transpose() * F * A;
  const double norm = E.norm();
  SEAHOLD_CHECK(norm > 0.0 && std::isfinite(norm), "essentialFromFundamental: E vanished");
  return E / norm;
}

Mat3 projectToEssential(const Mat3& E) {
  const Eigen::JacobiSVD<Mat3> svd(E, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 d(1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0), 0.0);
  return svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
}

core::Result<Mat3> fitEssential8Point(std::span<const Vec2> m_d, std::span<const Vec2> m_c, const EpipolarFitOptions& options) {
  const auto fit = fitFundamental8Point(m_d, m_c, options);
  if (!fit) return core::Result<Mat3>::failed(fit.failure(), fit.message());
  return projectToEssential(fit->F);
}

// (4.23)-(4.29)
core::Result<EssentialMotion> motionFromEssential(const Mat3& E, std::span<const Vec2> m_d, std::span<const Vec2> m_c) {
  SEAHOLD_CHECK(m_d.size() == m_c.size(), "motionFromEssential: point sets differ in size");
  using R = core::Result<EssentialMotion>;
  if (!E.allFinite()) return R::failed(core::Failure::NonFiniteInput, "the essential matrix has a non-finite entry");
  if (m_d.empty()) return R::failed(core::Failure::TooFewPoints, "choosing among the four motions needs points");
  if (!allFinite(m_d) || !allFinite(m_c))
    return R::failed(core::Failure::NonFiniteInput, "a point co-ordinate is not finite");
  const Eigen::JacobiSVD<Mat3> svd(E, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 sigma = svd.singularValues();
  if (!(sigma(1) > 1e-9 * sigma(0))) return R::failed(core::Failure::SingularMatrix, "the essential matrix has rank < 2");
  Mat3 U = svd.matrixU(), V = svd.matrixV();
  if (U.determinant() < 0.0) U = -U;  // E is defined up to sign
  if (V.determinant() < 0.0) V = -V;
  Mat3 W;
  W << 0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0;  // (4.25)
  const Mat3 Rs[2] = {U * W * V.transpose(), U * W.transpose() * V.transpose()};
  const Vec3 u3 = U.col(2);

  EssentialMotion best;
  best.num_in_front = -1;
  for (const Mat3& Rm : Rs) {
    for (const double sign : {1.0, -1.0}) {
      const Vec3 t = sign * u3;
      int in_front = 0;
      for (std::size_t i = 0; i < m_d.size(); ++i) {
        // Z_d (R m~_d) - Z_c m~_c = -t, least squares in (Z_d, Z_c).
        const Vec3 a = Rm * m_d[i].homogeneous();
        const Vec3 b = -m_c[i].homogeneous();
        const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b);
        const double at = -a.dot(t), bt = -b.dot(t);
        const double det = aa * bb - ab * ab;
        if (!(std::abs(det) > 1e-14 * aa * bb)) continue;  // ray parallel to the baseline
        const double z_d = (bb * at - ab * bt) / det;
        const double z_c = (aa * bt - ab * at) / det;
        if (z_d > 0.0 && z_c > 0.0) ++in_front;
      }
      if (in_front > best.num_in_front) {
        best.num_in_front = in_front;
        best.cRd = Rm;
        best.ctd_direction = t;
      }
    }
  }
  if (best.num_in_front <= 0) return R::failed(core::Failure::NoValidSolution, "no motion puts a point in front of both cameras");
  return best;
}

}  // namespace seahold::geometry
