#include "seahold/tracking/feature.hpp"

namespace seahold::tracking {

std::string_view toString(LossReason reason) {
  switch (reason) {
    case LossReason::none: return "none";
    case LossReason::left_image: return "left_image";
    case LossReason::diverged: return "diverged";
    case LossReason::low_texture: return "low_texture";
    case LossReason::x84_outlier: return "x84_outlier";
    case LossReason::not_relocated: return "not_relocated";
  }
  return "unknown";
}

std::string_view toString(FeatureStatus status) {
  return status == FeatureStatus::tracked ? "tracked" : "lost";
}

}  // namespace seahold::tracking
