#pragma once
// The planar-motion estimator of the loop and of `seahold track` (DESIGN.md): correspondences
// desired <-> current (normalised co-ordinates) -> homography (4.3.2, DLT or RANSAC) -> Tsai's
// decomposition (4.3.3) -> the motion (cRd, ctd/d, n_d), det H = d_c/d* and the depth ratio
// Z/Z* of a controlled point (6.6): the 2 1/2 D measurement.
// The normal chosen among Tsai's candidates is the one closest to the previous estimate (n* at
// the start), among those that put every point in front of both cameras (A11). When none does,
// the estimate fails (NoValidSolution), unless the homography is a rotation to within the
// fit's noise (translationResolved is false): near the station t/d -> 0, the case-1 normal is
// made of noise and may put a point behind a camera, but the data then cannot tell the normal
// at all, so the measurement is Tsai's case 3 (the rotation nearest H, t = 0, the prior normal
// kept), as for an exact rotation.
#include <cstdint>
#include <optional>
#include <vector>

#include "seahold/core/random.hpp"
#include "seahold/core/result.hpp"
#include "seahold/core/types.hpp"
#include "seahold/geometry/tsai_decomposition.hpp"

namespace seahold::geometry {

struct PlanarMotionEstimatorOptions {
  bool robust = false;          ///< RANSAC instead of plain DLT (R3.6)
  Vec3 n_star = Vec3::UnitZ();  ///< prior normal at the start
  bool decompose = true;        ///< false: the homography and det H only (the 2-D laws need no more)
};

/// The fitted homography, before its decomposition.
struct HomographyEstimate {
  Mat3 H = Mat3::Identity();  ///< normalised, D -> C (homography.hpp)
  int num_inliers = 0;
  double rms_transfer_error = 0.0;  ///< of the points fitted (the inliers), normalised units
  double spread = 0.0;              ///< RMS distance of the points m_d from their centroid
  std::vector<std::uint8_t> inlier; ///< 1 for a point the fit kept, per correspondence
};

struct PlanarMotionEstimate {
  Mat3 H = Mat3::Identity();   ///< normalised, D -> C
  int num_inliers = 0;
  double det_H = 1.0;          ///< d_c / d*
  PlanarMotion motion;         ///< cRd, ctd/d, n_d (identity and n* without decomposition)
  bool normal_observable = true;  ///< false when the prior normal was kept (case 3)
  Vec2 m_star = Vec2::Zero();  ///< controlled point in D, normalised
  Vec2 m = Vec2::Zero();       ///< controlled point in C, normalised
  double Z_ratio = 1.0;        ///< Z / Z* of the controlled point (6.6)
};

/// False when the relative gaps of the singular values sigma_H of H (which carry t/d) are
/// within what a fit of num_points points with RMS transfer error rms_transfer_error and RMS
/// spread `spread` about their centroid (normalised units) makes of a pure rotation (the bound
/// is derived in the source). True for an exact fit (<= 4 points or zero spread).
bool translationResolved(const Vec3& sigma_H, double rms_transfer_error, int num_points, double spread);

class PlanarMotionEstimator {
 public:
  explicit PlanarMotionEstimator(PlanarMotionEstimatorOptions options);
  /// m_d, m_c: corresponding normalised points. The controlled point is m_star_ctrl in the
  /// desired image and m_ctrl now; without m_ctrl it is the homography's transfer of m_star_ctrl
  /// (used with tracked features, where any one feature may be lost). Fails for a degenerate or
  /// too small set (the homography's reason), and with NoValidSolution when every
  /// decomposition puts a point behind a camera and the translation is resolved.
  core::Result<PlanarMotionEstimate> estimate(const std::vector<Vec2>& m_d, const std::vector<Vec2>& m_c,
                                              const Vec2& m_star_ctrl, const std::optional<Vec2>& m_ctrl, Rng& rng);
  /// The first stage alone: the homography of m_d -> m_c (DLT, or RANSAC when robust).
  core::Result<HomographyEstimate> fitHomography(const std::vector<Vec2>& m_d, const std::vector<Vec2>& m_c,
                                                 Rng& rng) const;
  /// estimate() from an already fitted (and gated) homography: its decomposition, or only H and
  /// det H when options.decompose is false.
  core::Result<PlanarMotionEstimate> fromFit(const HomographyEstimate& fit, const std::vector<Vec2>& m_d,
                                             const Vec2& m_star_ctrl, const std::optional<Vec2>& m_ctrl);
  /// The second stage: the decomposition of a fitted homography (options.decompose is ignored).
  /// Updates the prior normal when the normal is observable.
  core::Result<PlanarMotionEstimate> decompose(const HomographyEstimate& fit, const std::vector<Vec2>& m_d,
                                               const Vec2& m_star_ctrl, const std::optional<Vec2>& m_ctrl);
  void reset() { prior_n_d_ = options_.n_star; }
  const Vec3& priorNormal() const { return prior_n_d_; }

 private:
  PlanarMotionEstimatorOptions options_;
  Vec3 prior_n_d_;
};

}  // namespace seahold::geometry
