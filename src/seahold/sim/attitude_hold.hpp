#pragma once
// An autopilot's inner roll and pitch loop under a body-wrench law (scenario
// control.attitude_hold). A BlueROV2 under ArduSub holds roll and pitch from its IMU at 400 Hz,
// far above the visual rate. At the visual rate alone (a 0.2 s period and one period of delay)
// the added-mass (Munk) moment overcomes a level vehicle's pitch stiffness in surge flows above
// vehicle::munkDivergenceSpeed (vehicle/fossen_capacity.hpp; 0.38 m/s for bluerov2-points).
// With the hold, each control period of T_s is advanced in n = round(rate_hz T_s) steps of
// h = T_s / n; at each, the roll and pitch moments of the law's (delayed) wrench are replaced by
//   K = -Kp_roll e_phi - Ki_roll sum(e_phi h) - Kd_roll p,   e_phi = phi - phi*,
//   M = -Kp_pitch e_theta - Ki_pitch sum(e_theta h) - Kd_pitch q,   e_theta = theta - theta*,
// from the vehicle's attitude and body rates (an ideal AHRS: no noise, no delay), phi* and
// theta* the station's (initial.eta), and the wrench is allocated again. The integral takes out
// the tilt that a steady moment (the Munk moment of an oblique flow) leaves under Kp alone. The
// visual law keeps x, y, z and yaw.
#include "seahold/core/types.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/vehicle/vehicle_model.hpp"

namespace seahold::sim {

class AttitudeHoldLoop {
 public:
  AttitudeHoldLoop(const io::AttitudeHold& gains, const Vec2& target_rad) : gains_(gains), target_(target_rad) {}

  /// One inner step of h seconds: tau with its roll and pitch moments (components 3, 4) from the
  /// loop, whose integral then advances by the angle error times h.
  Vec6 apply(const Vec6& tau, const vehicle::VehicleState& state, double h);
  /// The inner steps of one control period of T_s: round(rate_hz T_s), at least 1.
  int steps(double T_s) const;
  const Vec2& integral() const { return integral_; }  ///< sum of (angle - target) h, rad s

 private:
  io::AttitudeHold gains_;
  Vec2 target_;
  Vec2 integral_ = Vec2::Zero();
};

}  // namespace seahold::sim
