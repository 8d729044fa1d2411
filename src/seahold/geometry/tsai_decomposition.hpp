#pragma once
// Motion and plane from a homography by Tsai's SVD method (4.38)-(4.47), corrected per A11.
//
// Input: H in normalised co-ordinates, D -> C, H ~ cRd + (ctd/d) n_d^T (see homography.hpp).
// Let H / sigma_2 = U diag(s1, 1, s3) V^T (s1 >= 1 >= s3 > 0), s = det U det V, and let U_i,
// V_i be the i-th COLUMNS of U and V (the thesis says rows; A11).
//
// Sign convention. The thesis writes H = R - t n^T / d for the plane n^T M + d = 0; seahold
// writes H = R + t n^T / d for n_d^T X_d = d (d > 0), so n_d is the thesis's -n. Tsai's
// formulas (4.38)-(4.40) as printed satisfy R + t n^T = H / sigma_2, which is seahold's form,
// so they are used as printed, with t = ctd / d and n = n_d. Every candidate returned satisfies
// cRd + ctd_over_d n_d^T = H / sigma_2 exactly.
//
// Multiplicity of the singular values, decided with the relative gaps
// g12 = (sigma_1 - sigma_2) / sigma_1 and g23 = (sigma_2 - sigma_3) / sigma_1 (see TsaiOptions):
// both below rotation_tol is case 3; one below multiplicity_tol is case 2; otherwise case 1.
//   1. all distinct (4.38)-(4.42): with delta = +-sqrt((s1^2 - 1) / (1 - s3^2)),
//        alpha = (1 + s s1 s3) / (s1 + s s3),   |beta| = sqrt((s1^2 - 1)(1 - s3^2)) / (s1 + s s3),
//        sign(beta) = -sign(delta),
//        cRd = U [alpha 0 beta; 0 1 0; -s beta 0 s alpha] V^T,
//        n_d = w (delta V_1 + V_3), |n_d| = 1 (w = +-1 / sqrt(1 + delta^2)),
//        ctd/d = (H / sigma_2 - cRd) n_d   (= w^-1 [-beta U_1 + (s3 - s alpha) U_3], (4.39)).
//      Two signs of delta times two signs of w: FOUR candidates (A11).
//   2. two equal (4.43)-(4.45): sigma_1 = sigma_2 > sigma_3 gives cRd = U diag(1, 1, s) V^T,
//      n_d = +-V_3, ctd/d = (s3 - s) U_3 (+-); sigma_1 > sigma_2 = sigma_3 (the cyclic
//      permutation) gives cRd = U diag(s, 1, 1) V^T, n_d = +-V_1, ctd/d = (s1 - s) U_1 (+-).
//      The translation is along the normal. TWO candidates (sign of w).
//   3. all equal (4.47): a pure rotation, cRd = U V^T (= H / sigma_1), t = 0; the normal cannot
//      be observed: ONE candidate with n_d = 0 and normal_observable = false. (With gaps
//      below rotation_tol but not zero, cRd = U V^T is the rotation nearest H / sigma_2.)
// The derivation of case 1's closed forms from the printed ones: with s2 = 1,
// alpha = (s1 + s s3 delta^2) / (1 + delta^2) simplifies to the form above, and
// 1 - alpha^2 = (s1^2 - 1)(1 - s3^2) / (s1 + s s3)^2.
//
// Why two tolerances. To first order the gaps are of the size of |ctd/d| (unless ctd is along
// the normal, when one gap is exactly 0), so
//   - case 3 is right whenever both gaps are below rotation_tol: treating a translation of that
//     relative size as none errs by O(rotation_tol) in cRd (default 1e-7: 0.3 um at d = 3 m),
//     and a near-identity H (a vehicle on station) keeps the prior normal instead of one
//     made of rounding;
//   - case 2 forced on a gap g errs by O(sqrt g) in n_d, whereas the case-1 forms err by
//     O(eps / sqrt g) (the singular vectors of a near-repeated pair are ill-defined but are
//     weighted by sqrt g); the two balance at g ~ eps, hence multiplicity_tol = 1e-13.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "seahold/core/types.hpp"
#include "seahold/core/result.hpp"

namespace seahold::geometry {

struct PlanarMotion {
  Mat3 cRd = Mat3::Identity();       ///< rotation D -> C
  Vec3 ctd_over_d = Vec3::Zero();    ///< translation of D in C over the desired distance d (1/m * m)
  Vec3 n_d = Vec3::UnitZ();          ///< unit plane normal in D (zero when not observable)
};

struct TsaiOptions {
  /// Case 2 when one relative gap is below this (see the header comment).
  double multiplicity_tol = 1e-13;
  /// Case 3 (pure rotation) when both relative gaps are below this.
  double rotation_tol = 1e-7;
  /// H is refused as singular when sigma_3 / sigma_1 is below this.
  double min_condition = 1e-9;
  std::optional<std::string> validate() const;
};

struct TsaiDecomposition {
  int multiplicity = 0;                  ///< 1, 2 or 3
  Vec3 sigma = Vec3::Zero();             ///< singular values of H as given, descending
  bool normal_observable = true;         ///< false in case 3
  std::array<PlanarMotion, 4> storage{}; ///< candidates [0, count)
  int count = 0;

  std::span<const PlanarMotion> candidates() const { return {storage.data(), static_cast<std::size_t>(count)}; }
};

/// All (cRd, ctd/d, n_d) that explain H (see above). Fails with NonFiniteInput, SingularMatrix
/// or (equal singular values with det H < 0) NoValidSolution. A negative-determinant H (s = -1)
/// with distinct singular values is decomposed too; its candidates put the plane behind one
/// camera and selectMotion rejects them. Allocation-free on success.
core::Result<TsaiDecomposition> decomposeHomographyTsai(const Mat3& H, const TsaiOptions& options = {});

/// Choice among the candidates (A11): keep those that put every point m_d in front of both
/// cameras, n_d^T m~_d > 0 and n_c^T m~_c > 0 with n_c = cRd n_d and m~_c ~ H m~_d, H the
/// candidate's own cRd + ctd_over_d n_d^T (so Z_d = d / n_d^T m~_d and Z_c = d_c / n_c^T m~_c
/// are positive); then the one whose normal is closest to prior_n_d (the previous estimate, n*
/// at the start). In case 3 the motion is returned with t = 0 and n_d = the normalised prior.
/// nullopt when no candidate passes. Precondition: prior_n_d is non-zero.
std::optional<PlanarMotion> selectMotion(const TsaiDecomposition& result, std::span<const Vec2> m_d, const Vec3& prior_n_d);

}  // namespace seahold::geometry
