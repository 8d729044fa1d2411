#pragma once
// Least-squares null vector of a homogeneous linear system Q h = 0 with 9 unknowns (the DLT
// homography (4.32) and the 8-point algorithm (4.14)), from the normal matrix M = Q^T Q.
//
// h is the eigenvector of M of the smallest eigenvalue lambda_0 (the right singular vector of Q
// of the smallest singular value). It is found by inverse iteration on M + mu I,
// mu = 1e-12 trace(M), whose Cholesky factor exists for any M >= 0; each step multiplies the
// error by (lambda_0 + mu) / (lambda_1 + mu). The second-smallest eigenvalue lambda_1, which
// says whether the null space is a line (lambda_1 > 0) or larger (a degenerate configuration),
// is estimated by a few steps of the same iteration restricted to the orthogonal complement of
// h. The estimate is a Rayleigh quotient there, so it never underestimates lambda_1 by more than
// rounding; it converges as lambda_1 / lambda_2, so it is tight exactly when it matters (a
// near-degenerate system, lambda_1 << lambda_2) and may exceed lambda_1 otherwise.
// Fixed-size, allocation-free, about ten times faster than a full 9 x 9 eigen-decomposition.
#include <Eigen/Core>

namespace seahold::geometry {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

struct NullVector {
  Vec9 h = Vec9::Zero();  ///< unit null vector (sign arbitrary)
  double lambda0 = 0.0;   ///< h^T M h
  double lambda1 = 0.0;   ///< estimate of the second-smallest eigenvalue of M
  double trace = 0.0;     ///< trace(M) >= lambda_max
};

/// Precondition: M symmetric positive semi-definite (only its lower triangle is read).
NullVector smallestEigenvector(const Mat9& M);

}  // namespace seahold::geometry
