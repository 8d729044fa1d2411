#include "seahold/geometry/tsai_decomposition.hpp"

#include <cmath>

#include <Eigen/SVD>

// GCC 12 reports Eigen's 3x3 JacobiSVD as possibly reading its singular values uninitialised (a
// false positive, shown when Eigen comes from the precompiled header).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace seahold::geometry {

std::optional<std::string> TsaiOptions::validate() const {
  if (!(multiplicity_tol > 0.0 && multiplicity_tol < 1.0))
    return "multiplicity_tol must lie in (0, 1), got " + std::to_string(multiplicity_tol);
  if (!(rotation_tol >= multiplicity_tol && rotation_tol < 1.0))
    return "rotation_tol must lie in [multiplicity_tol, 1), got " + std::to_string(rotation_tol);
  if (!(min_condition > 0.0 && min_condition < 1.0))
    return "min_condition must lie in (0, 1), got " + std::to_string(min_condition);
  return std::nullopt;
}

core::Result<TsaiDecomposition> decomposeHomographyTsai(const Mat3& H, const TsaiOptions& options) {
  TsaiDecomposition out;
  if (!H.allFinite()) {
    return core::fail(core::Failure::NonFiniteInput, "the homography has a non-finite entry");
  }
  // Square input: no QR preconditioning needed.
  const Eigen::JacobiSVD<Mat3, Eigen::NoQRPreconditioner> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  out.sigma = svd.singularValues();
  const double sigma1 = out.sigma(0), sigma2 = out.sigma(1), sigma3 = out.sigma(2);
  if (!(sigma1 > 0.0) || !(sigma3 > options.min_condition * sigma1)) {
    return core::fail(core::Failure::SingularMatrix, "the homography is singular");
  }
  const Mat3& U = svd.matrixU();
  const Mat3& V = svd.matrixV();
  const double s = (U.determinant() * V.determinant() > 0.0) ? 1.0 : -1.0;
  const Mat3 Hn = H / sigma2;
  const double s1 = sigma1 / sigma2, s3 = sigma3 / sigma2;
  const double g12 = (sigma1 - sigma2) / sigma1, g23 = (sigma2 - sigma3) / sigma1;
  const bool rotation = g12 < options.rotation_tol && g23 < options.rotation_tol;
  const bool equal12 = g12 < options.multiplicity_tol;
  const bool equal23 = g23 < options.multiplicity_tol;

  auto add = [&out](const Mat3& R, const Vec3& n, const Mat3& Hn_) {
    PlanarMotion& m = out.storage[static_cast<std::size_t>(out.count++)];
    m.cRd = R;
    m.n_d = n;
    m.ctd_over_d = (Hn_ - R) * n;  // (H - R) n = t n^T n = t
  };

  if (rotation) {
    // (4.47): H / sigma = U V^T. With s = -1 it is a reflection, no motion.
    out.multiplicity = 3;
    out.normal_observable = false;
    if (s < 0.0) {
      return core::fail(core::Failure::NoValidSolution,
                        "equal singular values with det H < 0: a reflection, not a rotation");
    }
    PlanarMotion& m = out.storage[0];
    m.cRd = U * V.transpose();
    m.ctd_over_d = Vec3::Zero();
    m.n_d = Vec3::Zero();
    out.count = 1;
    return out;
  }

  if (equal12 || equal23) {
    // (4.43)-(4.45) and their cyclic permutation.
    out.multiplicity = 2;
    const int k = equal12 ? 2 : 0;  // the distinct singular value's index
    Vec3 diag = Vec3::Ones();
    diag(k) = s;
    const Mat3 R = U * diag.asDiagonal() * V.transpose();
    const Vec3 n = V.col(k);
    add(R, n, Hn);
    add(R, -n, Hn);
    return out;
  }

  // (4.38)-(4.42), in forms that stay accurate near multiplicity 2 (see the header).
  out.multiplicity = 1;
  const double a = std::sqrt(s1 * s1 - 1.0);  // |delta| = a / c
  const double c = std::sqrt(1.0 - s3 * s3);
  const double norm = std::sqrt(s1 * s1 - s3 * s3);  // sqrt(a^2 + c^2)
  const double alpha = (1.0 + s * s1 * s3) / (s1 + s * s3);
  const double beta_abs = a * c / (s1 + s * s3);
  for (const double eps : {1.0, -1.0}) {
    const double beta = -eps * beta_abs;  // sign(beta) = -sign(delta)
    Mat3 M;
    M << alpha, 0.0, beta,  //
        0.0, 1.0, 0.0,      //
        -s * beta, 0.0, s * alpha;
    const Mat3 R = U * M * V.transpose();
    const Vec3 n = (eps * a * V.col(0) + c * V.col(2)) / norm;  // w (delta V_1 + V_3), unit
    add(R, n, Hn);
    add(R, -n, Hn);
  }
  return out;
}

std::optional<PlanarMotion> selectMotion(const TsaiDecomposition& result, std::span<const Vec2> m_d, const Vec3& prior_n_d) {
  const double prior_norm = prior_n_d.norm();
  SEAHOLD_CHECK(prior_norm > 0.0 && std::isfinite(prior_norm), "selectMotion: the prior normal must be non-zero");
  if (result.count == 0) return std::nullopt;
  if (!result.normal_observable) {
    PlanarMotion m = result.storage[0];
    m.ctd_over_d = Vec3::Zero();
    m.n_d = prior_n_d / prior_norm;
    return m;
  }
  int best = -1;
  double best_dot = -2.0;
  for (int i = 0; i < result.count; ++i) {
    const PlanarMotion& m = result.storage[static_cast<std::size_t>(i)];
    const Mat3 H = m.cRd + m.ctd_over_d * m.n_d.transpose();
    const Vec3 n_c = m.cRd * m.n_d;
    bool in_front = true;
    for (const Vec2& p : m_d) {
      const Vec3 md = p.homogeneous();
      const Vec3 mc = H * md;  // Z_c / Z_d times m~_c
      if (!(m.n_d.dot(md) > 0.0) || !(mc(2) > 0.0) || !(n_c.dot(mc) > 0.0)) {
        in_front = false;
        break;
      }
    }
    if (!in_front) continue;
    const double dot = m.n_d.dot(prior_n_d) / prior_norm;
    if (dot > best_dot) {
      best_dot = dot;
      best = i;
    }
  }
  if (best < 0) return std::nullopt;
  return result.storage[static_cast<std::size_t>(best)];
}

}  // namespace seahold::geometry
