#include "seahold/servo/result.hpp"

namespace seahold::servo {

const char* toString(Failure reason) {
  switch (reason) {
    case Failure::none: return "none";
    case Failure::too_few_points: return "too_few_points";
    case Failure::singular_interaction: return "singular_interaction";
    case Failure::point_behind_camera: return "point_behind_camera";
    case Failure::degenerate_attitude: return "degenerate_attitude";
  }
  return "unknown";
}

}  // namespace seahold::servo
