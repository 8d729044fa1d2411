#pragma once
// Two-view epipolar geometry of a general (non-planar) scene (4.2).
//
// Views: the first (desired) view D and the second (current) view C, X_c = cRd X_d + ctd.
//   - Fundamental matrix, pixels p~ = [u v 1]^T: p~_c^T F p~_d = 0                  (4.12)
//   - Essential matrix, normalised co-ordinates m~ = A^-1 p~:
//       m~_c^T E m~_d = 0,   E = A^T F A (4.21) = [ctd]x cRd (4.22), up to scale and sign.
// F and E are returned with unit Frobenius norm (their sign is arbitrary). E has singular values
// (1/sqrt 2)(1, 1, 0) after projection onto the essential manifold.
//
// Degeneracies: a planar scene or a pure rotation (ctd = 0) leave the 8-point system with a null
// space of dimension > 1; both are refused as DegenerateConfiguration (use the homography then).
#include <optional>
#include <span>
#include <string>

#include "seahold/core/types.hpp"
#include "seahold/core/result.hpp"

namespace seahold::geometry {

struct EpipolarFitOptions {
  /// The system is degenerate when its second-smallest over its largest singular value is below this.
  double min_singular_ratio = 1e-6;
  std::optional<std::string> validate() const;
};

struct FundamentalFit {
  Mat3 F = Mat3::Zero();        ///< p~_c^T F p~_d = 0, rank 2, |F|_F = 1
  double rms_sampson = 0.0;     ///< RMS Sampson distance of the points, in the points' unit
  int num_points = 0;
};

/// Normalised 8-point algorithm (4.13)-(4.17): Hartley normalisation of each view, least-squares
/// null vector of Q (4.14), rank 2 enforced by zeroing the smallest singular value (4.16),
/// denormalised F = T_c^T F' T_d (4.17). n >= 8 correspondences p_d[i] <-> p_c[i] (any unit:
/// pixels or normalised). Precondition: equal sizes. Allocation-free.
core::Result<FundamentalFit> fitFundamental8Point(std::span<const Vec2> p_d, std::span<const Vec2> p_c,
                                            const EpipolarFitOptions& options = {});

/// E = A^T F A (4.21) for one camera with calibration matrix A, scaled to unit Frobenius norm.
Mat3 essentialFromFundamental(const Mat3& F, const Mat3& A);

/// The closest essential matrix: U diag(1, 1, 0) V^T / sqrt 2 from the SVD of E.
Mat3 projectToEssential(const Mat3& E);

/// E directly from normalised co-ordinates: the 8-point algorithm on m_d, m_c, then
/// projectToEssential.
core::Result<Mat3> fitEssential8Point(std::span<const Vec2> m_d, std::span<const Vec2> m_c,
                                const EpipolarFitOptions& options = {});

struct EssentialMotion {
  Mat3 cRd = Mat3::Identity();
  Vec3 ctd_direction = Vec3::UnitZ();  ///< ctd / |ctd|: the scale is not observable
  int num_in_front = 0;                ///< points triangulated in front of both cameras
};

/// Motion from E (4.23)-(4.29): with E = U diag(1, 1, 0) V^T (det U, det V > 0),
/// W = [0 -1 0; 1 0 0; 0 0 1], the four solutions are cRd in {U W V^T, U W^T V^T} and
/// ctd ~ +-U_3 (U's third column). Each point is triangulated (least squares of
/// Z_c m~_c = Z_d cRd m~_d + ctd) and the solution with the most points at positive depth in both
/// views is returned. Fails on non-finite E, E of rank < 2, no points or no point in front.
core::Result<EssentialMotion> motionFromEssential(const Mat3& E, std::span<const Vec2> m_d, std::span<const Vec2> m_c);

}  // namespace seahold::geometry
