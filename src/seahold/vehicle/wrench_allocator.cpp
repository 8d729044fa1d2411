#include "seahold/vehicle/wrench_allocator.hpp"

#include <cmath>

#include "seahold/core/error.hpp"

namespace seahold::vehicle {

core::Result<WrenchAllocator> WrenchAllocator::create(const ThrusterSet& thrusters) {
  const int n = thrusters.size();
  Eigen::VectorXd f_min(n), f_max(n);
  for (int i = 0; i < n; ++i) {
    f_min[i] = thrusters.thrusters[static_cast<std::size_t>(i)].curve.minThrust();
    f_max[i] = thrusters.thrusters[static_cast<std::size_t>(i)].curve.maxThrust();
  }
  allocation::AllocatorOptions options;
  for (int dof : thrusters.underactuated) options.controlled[static_cast<std::size_t>(dof)] = false;
  auto allocator = allocation::Allocator::create(thrusters.allocationMatrix(), f_min, f_max, options);
  if (!allocator) return core::fail(allocator.failure(), std::string(allocator.message()));
  return WrenchAllocator(thrusters, std::move(*allocator));
}

AllocatedCommand WrenchAllocator::commandWrench(const Vec6& tau) const {
  AllocatedCommand out;
  Vec6 t = tau;
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(t[i])) t[i] = 0.0, out.non_finite_demand = true;
  const auto a = allocator_.allocate(t);
  SEAHOLD_CHECK(static_cast<bool>(a), "allocation of a finite wrench failed: " + std::string(a.message()));
  out.saturated = a->saturated();
  out.U.resize(thrusters_.size());
  for (int i = 0; i < thrusters_.size(); ++i)
    out.U[i] = thrusters_.thrusters[static_cast<std::size_t>(i)].curve.commandFor(a->f[i]);
  return out;
}

bool WrenchAllocator::atLimit(const ThrusterVector& U) const {
  SEAHOLD_CHECK(U.size() == thrusters_.size(), "one command per thruster");
  for (int i = 0; i < thrusters_.size(); ++i) {
    const ThrustCurve& c = thrusters_.thrusters[static_cast<std::size_t>(i)].curve;
    if (U[i] <= c.minCommand() || U[i] >= c.maxCommand()) return true;
  }
  return false;
}

}  // namespace seahold::vehicle
