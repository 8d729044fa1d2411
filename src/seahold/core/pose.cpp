#include "seahold/core/pose.hpp"

#include "seahold/core/rotation.hpp"

namespace seahold {

Pose poseFromEta(const Vec6& eta) { return {rotationFromRpy(eta.tail<3>()), eta.head<3>()}; }

}  // namespace seahold
