#include "seahold/core/result.hpp"

namespace seahold::core {

std::string_view toString(Failure failure) {
  switch (failure) {
    case Failure::TooFewPoints: return "too_few_points";
    case Failure::NonFiniteInput: return "non_finite_input";
    case Failure::DegenerateConfiguration: return "degenerate_configuration";
    case Failure::SingularMatrix: return "singular_matrix";
    case Failure::NoValidSolution: return "no_valid_solution";
    case Failure::TooFewInliers: return "too_few_inliers";
    case Failure::SingularInteraction: return "singular_interaction";
    case Failure::PointBehindCamera: return "point_behind_camera";
    case Failure::DegenerateAttitude: return "degenerate_attitude";
    case Failure::NonFiniteState: return "non_finite_state";
    case Failure::EulerSingularity: return "euler_singularity";
    case Failure::LimitReached: return "limit_reached";
    case Failure::ModelFailed: return "model_failed";
  }
  return "unknown";
}

}  // namespace seahold::core
