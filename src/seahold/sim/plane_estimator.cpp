#include "seahold/sim/plane_estimator.hpp"

#include <algorithm>

#include "seahold/geometry/depth_ratio.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/robust_homography.hpp"
#include "seahold/geometry/tsai_decomposition.hpp"

namespace seahold::sim {

using geometry::GeometryFailure;

PlaneEstimator::PlaneEstimator(PlaneEstimatorOptions options) : options_(options), prior_n_d_(options.n_star) {}

geometry::Result<PlaneEstimate> PlaneEstimator::estimate(const std::vector<Vec2>& m_d, const std::vector<Vec2>& m_c,
                                                         const Vec2& m_star_ctrl, const std::optional<Vec2>& m_ctrl,
                                                         Rng& rng) {
  PlaneEstimate out;
  if (options_.robust) {
    auto fit = geometry::fitHomographyRobust(m_d, m_c, rng);
    if (!fit) return geometry::Result<PlaneEstimate>::failed(fit.failure(), fit.message());
    out.H = fit->H;
    out.num_inliers = fit->num_inliers;
  } else {
    auto fit = geometry::fitHomographyDlt(m_d, m_c);
    if (!fit) return geometry::Result<PlaneEstimate>::failed(fit.failure(), fit.message());
    out.H = fit->H;
    out.num_inliers = static_cast<int>(m_d.size());
  }
  if (!options_.decompose) {
    out.measurement.det_H = out.H.determinant();
    return out;
  }
  const auto tsai = geometry::decomposeHomographyTsai(out.H);
  if (!tsai.ok()) return geometry::Result<PlaneEstimate>::failed(tsai.failure, tsai.message);
  auto motion = geometry::selectMotion(tsai, m_d, prior_n_d_);
  if (!motion && tsai.count > 0) {
    // Near the station H is close to a rotation: t/d -> 0 and the normal of case 1 is ill
    // conditioned, so with noisy points every candidate may put some point behind a camera by a
    // rounding error. The candidates then differ mainly by their normal; keep the one closest
    // to the previous normal, which is the continuous choice.
    const auto cands = tsai.candidates();
    motion = *std::max_element(cands.begin(), cands.end(), [&](const auto& a, const auto& b) {
      return a.n_d.dot(prior_n_d_) < b.n_d.dot(prior_n_d_);
    });
  }
  if (!motion)
    return geometry::Result<PlaneEstimate>::failed(GeometryFailure::NoValidSolution,
                                                   "no decomposition puts every point in front of both cameras");
  const Vec2& md = m_star_ctrl;
  const Vec2 mc = m_ctrl ? *m_ctrl : geometry::transferPoint(out.H, m_star_ctrl);
  const auto ratio = geometry::depthRatio(out.H, motion->cRd, motion->n_d, md, mc);
  if (!ratio)
    return geometry::Result<PlaneEstimate>::failed(GeometryFailure::SingularMatrix,
                                                   "the depth ratio Z/Z* of the controlled point is undefined");
  if (tsai.normal_observable) prior_n_d_ = motion->n_d;
  servo::TwoHalfDMeasurement& meas = out.measurement;
  meas.cRd = motion->cRd;
  meas.n_d = motion->n_d;
  meas.det_H = out.H.determinant();
  meas.m = mc;
  meas.m_star = md;
  meas.Z_ratio = *ratio;
  return out;
}

}  // namespace seahold::sim
