#include "seahold/geometry/homography.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "seahold/geometry/hartley.hpp"
#include "seahold/geometry/null_vector.hpp"

namespace seahold::geometry {

namespace {

/// sigma_1 >= sigma_2 >= sigma_3 of H from the closed-form eigenvalues of H^T H; sigma_3 from
/// |det H| / (sigma_1 sigma_2), which keeps its relative accuracy when H is nearly singular.
Vec3 singularValues(const Mat3& H) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(H.transpose() * H, Eigen::EigenvaluesOnly);
  const Vec3 lambda = eig.eigenvalues().cwiseMax(0.0);  // ascending
  const double s1 = std::sqrt(lambda(2)), s2 = std::sqrt(lambda(1));
  const double s3 = (s1 * s2 > 0.0) ? std::abs(H.determinant()) / (s1 * s2) : 0.0;
  return Vec3(s1, s2, s3);
}

Mat3 normaliseWithSigma2(const Mat3& H, double sigma2, std::span<const Vec2> m_d) {
  Mat3 Hn = H / sigma2;
  bool flip = false;
  if (m_d.empty()) {
    flip = Hn.determinant() < 0.0;
  } else {
    int positive = 0;
    for (const Vec2& m : m_d)
      if (Hn.row(2).dot(m.homogeneous()) > 0.0) ++positive;
    flip = 2 * positive < static_cast<int>(m_d.size());
  }
  return flip ? Mat3(-Hn) : Hn;
}

bool allFinite(std::span<const Vec2> pts) {
  for (const Vec2& p : pts)
    if (!p.allFinite()) return false;
  return true;
}

}  // namespace

std::optional<std::string> HomographyFitOptions::validate() const {
  if (!(min_singular_ratio > 0.0 && min_singular_ratio < 1.0))
    return "min_singular_ratio must lie in (0, 1), got " + std::to_string(min_singular_ratio);
  if (!(min_condition > 0.0 && min_condition < 1.0))
    return "min_condition must lie in (0, 1), got " + std::to_string(min_condition);
  return std::nullopt;
}

Vec2 transferPoint(const Mat3& H, const Vec2& m) {
  const Vec3 q = H * m.homogeneous();
  return q.hnormalized();
}

double rmsTransferError(const Mat3& H, std::span<const Vec2> m_d, std::span<const Vec2> m_c) {
  SEAHOLD_CHECK(m_d.size() == m_c.size(), "rmsTransferError: point sets differ in size");
  if (m_d.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < m_d.size(); ++i) sum += (m_c[i] - transferPoint(H, m_d[i])).squaredNorm();
  return std::sqrt(sum / static_cast<double>(m_d.size()));
}

Mat3 homographyFromMotion(const Mat3& cRd, const Vec3& ctd_over_d, const Vec3& n_d) {
  return cRd + ctd_over_d * n_d.transpose();  // (4.36)
}

Mat3 normaliseHomography(const Mat3& H, std::span<const Vec2> m_d) {
  const double sigma2 = singularValues(H)(1);
  SEAHOLD_CHECK(std::isfinite(sigma2) && sigma2 > 0.0, "normaliseHomography: sigma_2(H) must be positive");
  return normaliseWithSigma2(H, sigma2, m_d);
}

// (4.31)-(4.32), normalised as in (4.15)-(4.17).
core::Result<HomographyFit> fitHomographyDlt(std::span<const Vec2> m_d, std::span<const Vec2> m_c,
                                       const HomographyFitOptions& options) {
  SEAHOLD_CHECK(m_d.size() == m_c.size(), "fitHomographyDlt: point sets differ in size");
  using R = core::Result<HomographyFit>;
  const std::size_t n = m_d.size();
  if (n < 4) return R::failed(core::Failure::TooFewPoints, "a homography needs at least 4 correspondences");
  if (!allFinite(m_d) || !allFinite(m_c))
    return R::failed(core::Failure::NonFiniteInput, "a point co-ordinate is not finite");

  const auto Td = hartleyTransform(m_d);
  const auto Tc = hartleyTransform(m_c);
  if (!Td || !Tc) return R::failed(core::Failure::DegenerateConfiguration, "all points coincide in one view");

  // Q^T Q accumulated row by row: fixed size, no allocation (see null_vector.hpp).
  Mat9 QtQ = Mat9::Zero();
  Vec9 r1, r2;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = Td->apply(m_d[i]);
    const Vec2 b = Tc->apply(m_c[i]);
    const double x = a.x(), y = a.y(), xp = b.x(), yp = b.y();
    r1 << x, y, 1.0, 0.0, 0.0, 0.0, -xp * x, -xp * y, -xp;
    r2 << 0.0, 0.0, 0.0, x, y, 1.0, -yp * x, -yp * y, -yp;
    QtQ.noalias() += r1 * r1.transpose();
    QtQ.noalias() += r2 * r2.transpose();
  }
  const NullVector nv = smallestEigenvector(QtQ);
  if (!(nv.trace > 0.0) || std::sqrt(nv.lambda1 / nv.trace) < options.min_singular_ratio)
    return R::failed(core::Failure::DegenerateConfiguration,
                     "the DLT system has a null space of dimension > 1 (collinear or repeated points)");
  const Vec9& h = nv.h;
  Mat3 Hn;
  Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  const Mat3 H = Tc->Tinv() * Hn * Td->T();  // (4.17)

  const Vec3 sigma = singularValues(H);
  if (!(sigma(2) > options.min_condition * sigma(0)) || !(sigma(1) > 0.0) || !H.allFinite())
    return R::failed(core::Failure::SingularMatrix, "the fitted homography is singular");

  HomographyFit fit;
  fit.H = normaliseWithSigma2(H, sigma(1), m_d);
  fit.num_points = static_cast<int>(n);
  fit.rms_transfer_error = rmsTransferError(fit.H, m_d, m_c);
  return fit;
}

}  // namespace seahold::geometry
