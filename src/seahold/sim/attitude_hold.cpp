#include "seahold/sim/attitude_hold.hpp"

#include <algorithm>
#include <cmath>

namespace seahold::sim {

Vec6 holdAttitude(const Vec6& tau, const vehicle::VehicleState& state, const io::AttitudeHold& hold,
                  const Vec2& target_rad) {
  Vec6 out = tau;
  for (int i = 0; i < 2; ++i)  // roll (dof 3) and pitch (dof 4)
    out(3 + i) = -hold.Kp(i) * (state.eta(3 + i) - target_rad(i)) - hold.Kd(i) * state.nu(3 + i);
  return out;
}

int attitudeSubsteps(const io::AttitudeHold& hold, double T_s) {
  return std::max(1, static_cast<int>(std::lround(hold.rate_hz * T_s)));
}

}  // namespace seahold::sim
