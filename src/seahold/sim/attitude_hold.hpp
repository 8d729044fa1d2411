#pragma once
// An autopilot's inner roll and pitch loop under a body-wrench law (scenario
// control.attitude_hold). A BlueROV2 under ArduSub holds roll and pitch from its IMU at 400 Hz,
// far above the visual rate. At the visual rate alone (a 0.2 s period and one period of delay)
// the added-mass (Munk) moment overcomes a level vehicle's pitch stiffness in surge flows above
// vehicle::munkDivergenceSpeed (vehicle/fossen_capacity.hpp; 0.38 m/s for bluerov2-points).
// With the hold, each control period of T_s is advanced in n = round(rate_hz T_s) sub-steps; at
// each, the roll and pitch moments of the law's (delayed) wrench are replaced by
//   K = -Kp_roll (phi - phi*) - Kd_roll p,   M = -Kp_pitch (theta - theta*) - Kd_pitch q
// from the vehicle's attitude and body rates (an ideal AHRS: no noise, no delay), phi* and
// theta* the station's (initial.eta), and the wrench is allocated again. The visual law keeps
// x, y, z and yaw.
#include "seahold/core/types.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/vehicle/vehicle_model.hpp"

namespace seahold::sim {

/// tau with its roll and pitch moments (components 3, 4) from the inner loop.
Vec6 holdAttitude(const Vec6& tau, const vehicle::VehicleState& state, const io::AttitudeHold& hold,
                  const Vec2& target_rad);

/// The inner steps of one control period of T_s: round(rate_hz T_s), at least 1.
int attitudeSubsteps(const io::AttitudeHold& hold, double T_s);

}  // namespace seahold::sim
