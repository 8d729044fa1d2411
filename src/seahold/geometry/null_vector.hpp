#pragma once
// Least-squares null vector of a homogeneous linear system Q h = 0 with 9 unknowns (the DLT
// homography (4.32) and the 8-point algorithm (4.14)), from the normal matrix M = Q^T Q.
//
// h is the eigenvector of M of the smallest eigenvalue lambda_0 (the right singular vector of Q
// of the smallest singular value); the second-smallest eigenvalue lambda_1 says whether the
// null space is a line (lambda_1 > 0) or larger (a degenerate configuration). M is accumulated
// row by row in a fixed-size matrix, so nothing is allocated whatever the number of points.
// Accuracy: forming M squares the condition number of Q, so with exact data h is good to about
// eps * trace(M) / lambda_1 (1e-13 for a well spread set, 1e-8 for a nearly collinear one).
// (Inverse iteration on M was measured as no faster on these 9 x 9 systems, so the symmetric
// eigen-solver is used.)
#include <Eigen/Core>

namespace seahold::geometry {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

struct NullVector {
  Vec9 h = Vec9::Zero();  ///< unit null vector (sign arbitrary)
  double lambda0 = 0.0;   ///< smallest eigenvalue of M (clamped at 0)
  double lambda1 = 0.0;   ///< second-smallest eigenvalue of M (clamped at 0)
  double trace = 0.0;     ///< trace(M) >= lambda_max
};

/// Precondition: M symmetric positive semi-definite. A zero or non-finite M gives trace <= 0 or
/// non-finite and lambda1 = 0, which the callers refuse as degenerate.
NullVector smallestEigenvector(const Mat9& M);

}  // namespace seahold::geometry
