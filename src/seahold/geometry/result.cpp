#include "seahold/geometry/result.hpp"

namespace seahold::geometry {

std::string_view toString(GeometryFailure failure) {
  switch (failure) {
    case GeometryFailure::None: return "none";
    case GeometryFailure::TooFewPoints: return "too_few_points";
    case GeometryFailure::NonFiniteInput: return "non_finite_input";
    case GeometryFailure::DegenerateConfiguration: return "degenerate_configuration";
    case GeometryFailure::SingularMatrix: return "singular_matrix";
    case GeometryFailure::NoValidSolution: return "no_valid_solution";
    case GeometryFailure::TooFewInliers: return "too_few_inliers";
  }
  return "unknown";
}

}  // namespace seahold::geometry
