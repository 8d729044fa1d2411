#include "seahold/vehicle/thruster_allocator.hpp"

#include "seahold/core/error.hpp"
#include "seahold/vehicle/wrench_allocator.hpp"

namespace seahold::vehicle {

const char* toString(DemandKind kind) { return kind == DemandKind::Uvwr ? "[u v w r]" : "body wrench"; }

AllocatedCommand ThrusterAllocator::command(const Vec4&) const {
  SEAHOLD_CHECK(false, std::string("this vehicle's allocator takes a ") + toString(input()) + ", not [u v w r]");
  return {};
}

AllocatedCommand ThrusterAllocator::commandWrench(const Vec6&) const {
  SEAHOLD_CHECK(false, std::string("this vehicle's allocator takes a ") + toString(input()) + ", not a body wrench");
  return {};
}

AllocatedCommand AngusA1Allocator::command(const Vec4& demand) const {
  const ThrusterCommand c = thrusterMapping(demand, options_);
  return {ThrusterVector(c.U), c.saturated, c.non_finite_demand};
}

std::unique_ptr<ThrusterAllocator> makeAllocator(const VehicleModel& model, const ThrusterOptions& options) {
  if (model.kind() == "six_dof" || model.kind() == "surge_sway") return std::make_unique<AngusA1Allocator>(options);
  if (const auto* fossen = dynamic_cast<const FossenModel*>(&model)) {
    auto allocator = WrenchAllocator::create(fossen->params().thrusters);
    SEAHOLD_CHECK(static_cast<bool>(allocator), "a validated thruster set without an allocator: " +
                                                    std::string(allocator.message()));
    return std::make_unique<WrenchAllocator>(std::move(*allocator));
  }
  return nullptr;
}

}  // namespace seahold::vehicle
