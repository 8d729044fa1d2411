#pragma once
// One stepper-motor axis of the portal robot (thesis 3.1.1-3.1.2, table 3.1; SPEC R2.1-R2.2).
//
// Chain per axis, integrated with a fixed step dt (semi-implicit Euler):
//  1. Profile generator of the motion controller. Jogging: the reference speed v_ref moves
//     towards the jog speed (clamped to +-max_speed) at most at `acceleration` while |v_ref|
//     grows and at `deceleration` while it shrinks (a reversal decelerates to 0 first).
//     Contouring: the jog target is the stopping-distance speed towards the target,
//     sign(e) min(max_speed, sqrt(2 deceleration |e|)), and the profile stops at the target.
//  2. Step generator: the reference position p_ref = integral v_ref is issued as whole steps;
//     a step issued while |v_ref| changes may be lost with probability miss_probability, never
//     more than max_missed_steps in all (the steppers "could miss up to 8 steps without it
//     being reported", table 3.1). The step field sits at x_s = (issued - missed) step_m.
//  3. Mechanics: the carriage follows x_s through the damped coupling with slack of AxisParams.
//  4. Encoder: counts = floor(x_c / q), q = travel_per_rev / counts_per_rev; the measured
//     position counts * q lies in (x_c - q, x_c].
//  5. End limits at 0 and stroke: a carriage that reaches one is stopped there, the profile is
//     zeroed, the steps are re-aligned with the carriage, and motion further into the limit is
//     refused until the axis is jogged away (the flag stays set while it sits on the limit).
#include <cstdint>

#include "seahold/core/random.hpp"
#include "seahold/rig/rig_params.hpp"

namespace seahold::rig {

enum class AxisMode { jog, contour };

/// What an axis reports and what it really does (true_* are not visible to a real controller).
struct AxisState {
  AxisMode mode = AxisMode::jog;
  double jog_speed_mps = 0.0;      ///< commanded jog speed (after the speed limit)
  double v_ref_mps = 0.0;          ///< profile speed
  double a_ref_mps2 = 0.0;         ///< profile acceleration over the last step
  double p_ref_m = 0.0;            ///< profile position
  std::int64_t steps_issued = 0;   ///< the controller's step count (what it "reports")
  int missed_steps = 0;            ///< signed count of lost steps
  std::int64_t encoder_counts = 0;
  double measured_m = 0.0;         ///< encoder_counts * resolution
  double true_position_m = 0.0;    ///< carriage position
  double true_velocity_mps = 0.0;  ///< carriage velocity
  bool at_lower_limit = false;
  bool at_upper_limit = false;
  bool in_position = true;         ///< contouring: the profile has reached its target
};

class StepperAxis {
 public:
  /// Precondition: params.validate() is empty (checked). The carriage starts at rest at
  /// position_m (inside the stroke), steps and encoder aligned with it.
  StepperAxis(AxisParams params, double position_m, std::uint64_t seed);

  /// Jogging mode: run at speed_mps (m/s, clamped to +-max_speed).
  void jog(double speed_mps);
  /// Contouring mode: move to target_m (clamped into the stroke) and stop there.
  void moveTo(double target_m);
  /// Places the carriage at rest at position_m (homing); steps and encoder re-aligned.
  void reset(double position_m);
  /// Advances by dt (s, > 0).
  void advance(double dt);

  const AxisState& state() const { return s_; }
  const AxisParams& params() const { return p_; }

 private:
  void updateProfile(double dt);
  void issueSteps();
  void updateMechanics(double dt);
  void enforceLimits();

  AxisParams p_;
  AxisState s_;
  double target_m_ = 0.0;
  double v_s_prev_ = 0.0;  ///< step-field velocity of the last step
  double x_s_prev_ = 0.0;
  Rng rng_;
};

}  // namespace seahold::rig
