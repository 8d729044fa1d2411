#include "seahold/geometry/null_vector.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "seahold/core/random.hpp"
#include "seahold/core/result.hpp"

namespace seahold::geometry {
namespace {

/// M = Q^T Q for a random Q with a prescribed null space dimension (0, 1 or 2) plus noise.
Mat9 randomNormalMatrix(Rng& rng, int null_dim, double noise) {
  Eigen::Matrix<double, 20, 9> Q;
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 9; ++c) Q(r, c) = rng.normal();
  Eigen::Matrix<double, 9, Eigen::Dynamic> N(9, null_dim);
  for (int k = 0; k < null_dim; ++k)
    for (int c = 0; c < 9; ++c) N(c, k) = rng.normal();
  if (null_dim > 0) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(N);
    const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(9, null_dim);
    Q -= Q * basis * basis.transpose();
  }
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 9; ++c) Q(r, c) += noise * rng.normal();
  return Q.transpose() * Q;
}

TEST(NullVector, IsTheSmallestEigenpair) {
  Rng rng(42);
  for (int k = 0; k < 300; ++k) {
    const double noise = (k % 3 == 0) ? 0.0 : (k % 3 == 1 ? 1e-6 : 1e-2);
    const Mat9 M = randomNormalMatrix(rng, 1, noise);
    const NullVector nv = smallestEigenvector(M);
    const Eigen::SelfAdjointEigenSolver<Mat9> eig(M);
    const Vec9 h = eig.eigenvectors().col(0);
    EXPECT_NEAR(std::abs(nv.h.dot(h)), 1.0, 1e-12) << k;
    EXPECT_NEAR(nv.h.norm(), 1.0, 1e-14);
    EXPECT_NEAR(nv.lambda0, std::max(eig.eigenvalues()(0), 0.0), 1e-12 * nv.trace);
    EXPECT_NEAR(nv.lambda1, eig.eigenvalues()(1), 1e-13 * nv.trace);
    EXPECT_LT((M * nv.h - nv.lambda0 * nv.h).norm(), 1e-12 * nv.trace);
    EXPECT_NEAR(nv.trace, M.trace(), 1e-12 * M.trace());
  }
}

TEST(NullVector, FlagsATwoDimensionalNullSpace) {
  Rng rng(43);
  for (int k = 0; k < 50; ++k) {
    const Mat9 M = randomNormalMatrix(rng, 2, 0.0);
    const NullVector nv = smallestEigenvector(M);
    // rounding only: the DLT and 8-point tests refuse lambda_1 / trace < 1e-12
    EXPECT_LT(nv.lambda1, 1e-14 * nv.trace);
    EXPECT_LT(nv.lambda0, 1e-14 * nv.trace);
  }
}

TEST(NullVector, ZeroOrNonFiniteMatrixHasNoNullVector) {
  NullVector nv = smallestEigenvector(Mat9::Zero());
  EXPECT_EQ(nv.trace, 0.0);
  EXPECT_EQ(nv.lambda1, 0.0);
  Mat9 M = Mat9::Identity();
  M(3, 3) = std::numeric_limits<double>::infinity();
  nv = smallestEigenvector(M);
  EXPECT_EQ(nv.lambda1, 0.0);
}

}  // namespace
}  // namespace seahold::geometry
