#include "seahold/sim/attitude_hold.hpp"

#include <algorithm>
#include <cmath>

namespace seahold::sim {

Vec6 AttitudeHoldLoop::apply(const Vec6& tau, const vehicle::VehicleState& state, double h) {
  const Vec2 error = state.eta.segment<2>(3) - target_;  // roll, pitch (dof 3, 4)
  Vec6 out = tau;
  out.segment<2>(3) = -(gains_.Kp.cwiseProduct(error) + gains_.Ki.cwiseProduct(integral_) +
                        gains_.Kd.cwiseProduct(state.nu.segment<2>(3)));
  integral_ += h * error;
  return out;
}

int AttitudeHoldLoop::steps(double T_s) const {
  return std::max(1, static_cast<int>(std::lround(gains_.rate_hz * T_s)));
}

}  // namespace seahold::sim
