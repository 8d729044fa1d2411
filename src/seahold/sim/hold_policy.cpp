#include "seahold/sim/hold_policy.hpp"

#include <cmath>

#include "seahold/core/error.hpp"

namespace seahold::sim {

HoldPolicy::HoldPolicy(double T_s) : a_(1.0 - std::exp(-T_s / kTimeConstantS)) {
  SEAHOLD_CHECK(T_s > 0.0 && std::isfinite(T_s), "HoldPolicy: the control period must be > 0");
}

void HoldPolicy::fresh(const ControlOutput& out) {
  last_ = out;
  demand_ = have_ ? Vec4(demand_ + a_ * (out.demand - demand_)) : out.demand;
  wrench_ = have_ ? Vec6(wrench_ + a_ * (out.wrench - wrench_)) : out.wrench;
  have_ = true;
}

ControlOutput HoldPolicy::held() const {
  ControlOutput out = last_;
  out.demand = demand_;
  out.wrench = wrench_;
  return out;
}

}  // namespace seahold::sim
