#pragma once
// Homography of a plane between the desired view D and the current view C (4.3).
//
// Co-ordinates: everything here is in NORMALISED image co-ordinates m = A^-1 p (4.8); the caller
// converts pixels (camera::normalisedFromPixel). m is the 2-vector (x, y); its homogeneous form
// is m~ = [x y 1]^T.
//
// Convention (fixed for seahold, the convention of OpenCV's decomposeHomographyMat):
//   - H maps D to C: m~_c ~ H m~_d.
//   - The plane is n_d^T X_d = d, with n_d the unit normal in frame D pointing from the camera
//     towards the plane and d > 0 the distance of D's centre to the plane, in metres.
//   - With X_c = cRd X_d + ctd,
//         H = cRd + (ctd / d) n_d^T                                              (4.36)
//     (the thesis writes R - t n^T / d for the plane n^T M + d = 0, i.e. its normal is -n_d).
//   - Scaled so that its middle singular value is 1 and with the sign that gives positive
//     depths ((H m~_d)_3 > 0: Z_c = Z_d (H m~_d)_3), det H = d_c / d, the ratio of the current to
//     the desired camera-plane distance (A11).
#include <optional>
#include <span>
#include <string>

#include "seahold/core/types.hpp"
#include "seahold/core/result.hpp"

namespace seahold::geometry {

struct HomographyFitOptions {
  /// The DLT system is declared degenerate when the ratio of its second-smallest to its largest
  /// singular value is below this (collinear or coincident points: the null space is not a line).
  double min_singular_ratio = 1e-6;
  /// The fitted H is declared singular when sigma_3(H) / sigma_1(H) is below this.
  double min_condition = 1e-8;
  /// Empty when valid, else a sentence naming what is wrong.
  std::optional<std::string> validate() const;
};

struct HomographyFit {
  Mat3 H = Mat3::Identity();          ///< D -> C, normalised by normaliseHomography
  double rms_transfer_error = 0.0;    ///< sqrt(mean |m_c - pi(H m~_d)|^2), normalised units
  int num_points = 0;
};

/// Normalised DLT (4.31)-(4.32) with Hartley normalisation (4.15) of both point sets.
/// m_d[i] <-> m_c[i] are corresponding normalised points, n >= 4, no three of four collinear.
/// Fails (never NaN) with TooFewPoints (n < 4), NonFiniteInput, DegenerateConfiguration (the
/// system has a null space of dimension > 1: collinear or coincident points) or SingularMatrix.
/// Precondition: m_d.size() == m_c.size(). Allocation-free.
core::Result<HomographyFit> fitHomographyDlt(std::span<const Vec2> m_d, std::span<const Vec2> m_c,
                                       const HomographyFitOptions& options = {});

/// A11 scaling: H / sigma_2(H), with the sign that gives positive depths, (H m~_d)_3 > 0 for
/// the majority of the points m_d; with no points, the sign that makes det H > 0.
/// Precondition: H finite with sigma_2(H) > 0.
Mat3 normaliseHomography(const Mat3& H, std::span<const Vec2> m_d = {});

/// H = cRd + ctd_over_d n_d^T (4.36), with ctd_over_d = ctd / d (see the convention above).
Mat3 homographyFromMotion(const Mat3& cRd, const Vec3& ctd_over_d, const Vec3& n_d);

/// pi(H m~): the normalised point H maps m to. Precondition: (H m~)_3 != 0.
Vec2 transferPoint(const Mat3& H, const Vec2& m);

/// sqrt(mean_i |m_c[i] - pi(H m~_d[i])|^2); 0 for no points.
double rmsTransferError(const Mat3& H, std::span<const Vec2> m_d, std::span<const Vec2> m_c);

}  // namespace seahold::geometry
