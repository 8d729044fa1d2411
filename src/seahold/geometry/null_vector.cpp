#include "seahold/geometry/null_vector.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace seahold::geometry {

NullVector smallestEigenvector(const Mat9& M) {
  NullVector out;
  out.trace = M.trace();
  if (!(out.trace > 0.0) || !std::isfinite(out.trace)) return out;
  const Eigen::SelfAdjointEigenSolver<Mat9> eig(M);
  if (eig.info() != Eigen::Success) return out;
  out.h = eig.eigenvectors().col(0);
  out.lambda0 = std::max(eig.eigenvalues()(0), 0.0);
  out.lambda1 = std::max(eig.eigenvalues()(1), 0.0);
  return out;
}

}  // namespace seahold::geometry
