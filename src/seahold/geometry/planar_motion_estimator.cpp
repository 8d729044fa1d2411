#include "seahold/geometry/planar_motion_estimator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "seahold/geometry/depth_ratio.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/robust_homography.hpp"

namespace seahold::geometry {

namespace {

/// RMS distance of the points from their centroid (normalised units; all points, inliers or not).
double spreadOf(const std::vector<Vec2>& m) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : m) c += p;
  c /= static_cast<double>(m.size());
  double s2 = 0.0;
  for (const Vec2& p : m) s2 += (p - c).squaredNorm();
  return std::sqrt(s2 / static_cast<double>(m.size()));
}

/// The rotation nearest H / sigma_2, U V^T (Tsai's case 3, (4.47)), t = 0; nullopt for det H < 0.
std::optional<PlanarMotion> nearestRotation(const Mat3& H) {
  const Eigen::JacobiSVD<Mat3, Eigen::NoQRPreconditioner> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3 R = svd.matrixU() * svd.matrixV().transpose();
  if (!(R.determinant() > 0.0)) return std::nullopt;
  PlanarMotion m;
  m.cRd = R;
  m.ctd_over_d = Vec3::Zero();
  return m;
}

}  // namespace

bool translationResolved(const Vec3& sigma_H, double rms_transfer_error, int num_points, double spread) {
  // H = R + (t/d) n^T: the gaps g12, g23 of the singular values of H (relative to sigma_1) are
  // O(|t/d|), and zero for a rotation. A fit error E in H moves each singular value by at most
  // ||E||_2 (Weyl), so each gap by at most 2 ||E||_2. For N points with transfer noise sigma,
  // the 8 fitted parameters leave an RMS residual eps = sigma sqrt(1 - 4/N) and move the
  // transfer at the points by sigma sqrt(8 / (2N)) = 2 sigma / sqrt(N) RMS; an entry of E
  // that multiplies x or y is that divided by the points' spread r (normalised), so
  // ||E|| <~ 2 sigma / (sqrt(N) min(r, 1)). The translation is resolved when a gap exceeds
  // three times the largest gap that noise alone makes, 3 x 2 ||E||.
  const double n = static_cast<double>(num_points);
  if (n <= 4.0 || !(spread > 0.0)) return true;  // an exact fit: no residual to measure the noise by
  const double sigma = rms_transfer_error / std::sqrt(1.0 - 4.0 / n);
  const double E = 2.0 * sigma / (std::sqrt(n) * std::min(spread, 1.0));
  const double s1 = sigma_H(0);
  const double g12 = (sigma_H(0) - sigma_H(1)) / s1, g23 = (sigma_H(1) - sigma_H(2)) / s1;
  return std::max(g12, g23) > 3.0 * 2.0 * E;
}

PlanarMotionEstimator::PlanarMotionEstimator(PlanarMotionEstimatorOptions options)
    : options_(options), prior_n_d_(options.n_star) {}

core::Result<HomographyEstimate> PlanarMotionEstimator::fitHomography(const std::vector<Vec2>& m_d,
                                                                     const std::vector<Vec2>& m_c, Rng& rng) const {
  HomographyEstimate out;
  if (options_.robust) {
    auto fit = fitHomographyRobust(m_d, m_c, rng);
    if (!fit) return fit.error();
    out.H = fit->H;
    out.num_inliers = fit->num_inliers;
    out.rms_transfer_error = fit->rms_inlier_error;
    out.inlier = std::move(fit->inlier);
  } else {
    auto fit = fitHomographyDlt(m_d, m_c);
    if (!fit) return fit.error();
    out.H = fit->H;
    out.num_inliers = static_cast<int>(m_d.size());
    out.rms_transfer_error = fit->rms_transfer_error;
    out.inlier.assign(m_d.size(), 1);
  }
  out.spread = spreadOf(m_d);
  return out;
}

core::Result<PlanarMotionEstimate> PlanarMotionEstimator::decompose(const HomographyEstimate& fit,
                                                                   const std::vector<Vec2>& m_d,
                                                                   const Vec2& m_star_ctrl,
                                                                   const std::optional<Vec2>& m_ctrl) {
  PlanarMotionEstimate out;
  out.H = fit.H;
  out.num_inliers = fit.num_inliers;
  out.det_H = fit.H.determinant();
  const auto decomposition = decomposeHomographyTsai(fit.H);
  if (!decomposition) return decomposition.error();
  const TsaiDecomposition& tsai = *decomposition;
  auto motion = selectMotion(tsai, m_d, prior_n_d_);
  bool normal_observable = tsai.normal_observable;
  if (!motion && tsai.count > 0 &&
      !translationResolved(tsai.sigma, fit.rms_transfer_error, fit.num_inliers, fit.spread)) {
    // Every candidate puts a point behind a camera, but the singular-value gaps (which carry
    // t/d) are within the fit's noise: the normal is not observable and H is a rotation to
    // within the noise, Tsai's case 3 (A11). See translationResolved.
    motion = nearestRotation(fit.H);
    if (motion) motion->n_d = prior_n_d_.normalized();
    normal_observable = false;
  }
  if (!motion)
    return core::fail(core::Failure::NoValidSolution, "no decomposition puts every point in front of both cameras");
  const Vec2& md = m_star_ctrl;
  const Vec2 mc = m_ctrl ? *m_ctrl : transferPoint(fit.H, m_star_ctrl);
  const auto ratio = depthRatio(fit.H, motion->cRd, motion->n_d, md, mc);
  if (!ratio) return core::fail(core::Failure::SingularMatrix, "the depth ratio Z/Z* of the controlled point is undefined");
  if (normal_observable) prior_n_d_ = motion->n_d;
  out.motion = *motion;
  out.normal_observable = normal_observable;
  out.m = mc;
  out.m_star = md;
  out.Z_ratio = *ratio;
  return out;
}

core::Result<PlanarMotionEstimate> PlanarMotionEstimator::estimate(const std::vector<Vec2>& m_d,
                                                                  const std::vector<Vec2>& m_c,
                                                                  const Vec2& m_star_ctrl,
                                                                  const std::optional<Vec2>& m_ctrl, Rng& rng) {
  auto fit = fitHomography(m_d, m_c, rng);
  if (!fit) return fit.error();
  return fromFit(*fit, m_d, m_star_ctrl, m_ctrl);
}

core::Result<PlanarMotionEstimate> PlanarMotionEstimator::fromFit(const HomographyEstimate& fit,
                                                                 const std::vector<Vec2>& m_d,
                                                                 const Vec2& m_star_ctrl,
                                                                 const std::optional<Vec2>& m_ctrl) {
  if (!options_.decompose) {
    PlanarMotionEstimate out;
    out.H = fit.H;
    out.num_inliers = fit.num_inliers;
    out.det_H = fit.H.determinant();
    return out;
  }
  return decompose(fit, m_d, m_star_ctrl, m_ctrl);
}

}  // namespace seahold::geometry
