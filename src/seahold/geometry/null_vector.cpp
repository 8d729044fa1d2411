#include "seahold/geometry/null_vector.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace seahold::geometry {

namespace {

constexpr int kMaxIterations = 60;
constexpr int kComplementIterations = 12;

Vec9 startVector() {
  Vec9 v;
  v << 0.31, -0.47, 0.23, 0.61, -0.17, 0.41, -0.29, 0.53, 0.37;
  return v.normalized();
}

NullVector fromEigenSolver(const Mat9& M) {
  const Eigen::SelfAdjointEigenSolver<Mat9> eig(M.selfadjointView<Eigen::Lower>());
  NullVector out;
  out.h = eig.eigenvectors().col(0);
  out.lambda0 = std::max(eig.eigenvalues()(0), 0.0);
  out.lambda1 = std::max(eig.eigenvalues()(1), 0.0);
  out.trace = M.trace();
  return out;
}

}  // namespace

NullVector smallestEigenvector(const Mat9& M_lower) {
  const Mat9 M = M_lower.selfadjointView<Eigen::Lower>();
  NullVector out;
  out.trace = M.trace();
  if (!(out.trace > 0.0) || !std::isfinite(out.trace)) return out;  // all zero: lambda1 = 0 flags it
  const double mu = 1e-12 * out.trace;
  Mat9 S = M;
  S.diagonal().array() += mu;
  const Eigen::LLT<Mat9> llt(S);
  if (llt.info() != Eigen::Success) return fromEigenSolver(M);

  Vec9 x = startVector();
  for (int i = 0; i < kMaxIterations; ++i) {
    Vec9 y = llt.solve(x);
    y.normalize();
    if (y.dot(x) < 0.0) y = -y;
    const double change = (y - x).squaredNorm();
    x = y;
    if (change < 1e-30) break;
  }
  out.h = x;
  out.lambda0 = std::max(x.dot(M * x), 0.0);

  Vec9 z = startVector().reverse();
  z -= x.dot(z) * x;
  z.normalize();
  for (int i = 0; i < kComplementIterations; ++i) {
    z = llt.solve(z);
    z -= x.dot(z) * x;
    const double norm = z.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return fromEigenSolver(M);
    z /= norm;
  }
  out.lambda1 = std::max(z.dot(M * z), 0.0);
  return out;
}

}  // namespace seahold::geometry
