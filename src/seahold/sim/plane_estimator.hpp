#pragma once
// The estimator of the loop (DESIGN.md): correspondences desired <-> current (normalised
// co-ordinates) -> homography (4.3.2, DLT or RANSAC) -> Tsai's decomposition (4.3.3) -> the
// 2 1/2 D measurement of a controlled point: cRd, n_d, det H = d_c/d*, Z/Z* (6.6).
// The normal chosen among Tsai's candidates is the one closest to the previous estimate (n* at
// the start), among those that put every point in front of both cameras (A11). When none does,
// the estimate fails (NoValidSolution), unless the homography is a rotation to within the
// fit's noise (translationResolved is false): near the station t/d -> 0, the case-1 normal is
// made of noise and may put a point behind a camera, but the data then cannot tell the normal
// at all, so the measurement is Tsai's case 3 (the rotation nearest H, t = 0, the prior normal
// kept), as for an exact rotation.
#include <optional>
#include <string>
#include <vector>

#include "seahold/core/random.hpp"
#include "seahold/core/types.hpp"
#include "seahold/core/result.hpp"
#include "seahold/servo/task_function.hpp"

namespace seahold::sim {

struct PlaneEstimatorOptions {
  bool robust = false;       ///< RANSAC instead of plain DLT (R3.6)
  Vec3 n_star = Vec3::UnitZ();  ///< prior normal at the start
  bool decompose = true;     ///< false: the homography and det H only (the 2-D laws need no more)
};

struct PlaneEstimate {
  servo::TwoHalfDMeasurement measurement;
  Mat3 H = Mat3::Identity();  ///< normalised, D -> C
  int num_inliers = 0;
};

/// False when the relative gaps of the singular values sigma_H of H (which carry t/d) are
/// within what a fit of num_points points with RMS transfer error rms_transfer_error and RMS
/// spread `spread` about their centroid (normalised units) makes of a pure rotation (the bound
/// is derived in the source). True for an exact fit (<= 4 points or zero spread).
bool translationResolved(const Vec3& sigma_H, double rms_transfer_error, int num_points, double spread);

class PlaneEstimator {
 public:
  explicit PlaneEstimator(PlaneEstimatorOptions options);
  /// m_d, m_c: corresponding normalised points. The controlled point is m_star_ctrl in the
  /// desired image and m_ctrl now; without m_ctrl it is the homography's transfer of m_star_ctrl
  /// (used with tracked features, where any one feature may be lost). Fails (with the geometry
  /// module's reason) for a degenerate or too small set, and with NoValidSolution when every
  /// decomposition puts a point behind a camera and the translation is resolved.
  core::Result<PlaneEstimate> estimate(const std::vector<Vec2>& m_d, const std::vector<Vec2>& m_c,
                                           const Vec2& m_star_ctrl, const std::optional<Vec2>& m_ctrl, Rng& rng);
  void reset() { prior_n_d_ = options_.n_star; }

 private:
  PlaneEstimatorOptions options_;
  Vec3 prior_n_d_;
};

}  // namespace seahold::sim
