#include "seahold/rig/stepper_axis.hpp"

#include <algorithm>
#include <cmath>

#include "seahold/core/error.hpp"

namespace seahold::rig {

StepperAxis::StepperAxis(AxisParams params, double position_m, std::uint64_t seed)
    : p_(std::move(params)), rng_(Rng::stream(seed, "rig.axis." + p_.name)) {
  const auto problem = p_.validate();
  SEAHOLD_CHECK(!problem, problem ? problem->message() : "");
  reset(position_m);
}

void StepperAxis::reset(double position_m) {
  SEAHOLD_CHECK(std::isfinite(position_m) && position_m >= 0.0 && position_m <= p_.stroke_m,
                "axis position outside the stroke");
  const double q = p_.encoderResolution();
  s_ = AxisState{};
  s_.p_ref_m = position_m;
  s_.steps_issued = std::llround(position_m / p_.step_m);
  s_.true_position_m = position_m;
  s_.encoder_counts = static_cast<std::int64_t>(std::floor(position_m / q));
  s_.measured_m = s_.encoder_counts * q;
  x_s_prev_ = s_.steps_issued * p_.step_m;
  v_s_prev_ = 0.0;
  target_m_ = position_m;
  enforceLimits();
}

void StepperAxis::jog(double speed_mps) {
  SEAHOLD_CHECK(std::isfinite(speed_mps), "jog speed must be finite");
  s_.mode = AxisMode::jog;
  s_.jog_speed_mps = std::clamp(speed_mps, -p_.max_speed_mps, p_.max_speed_mps);
  s_.in_position = false;
}

void StepperAxis::moveTo(double target_m) {
  SEAHOLD_CHECK(std::isfinite(target_m), "target must be finite");
  s_.mode = AxisMode::contour;
  target_m_ = std::clamp(target_m, 0.0, p_.stroke_m);
  s_.in_position = false;
}

void StepperAxis::updateProfile(double dt) {
  double target_v = s_.jog_speed_mps;
  if (s_.mode == AxisMode::contour) {
    const double e = target_m_ - s_.p_ref_m;
    if (s_.in_position) {
      s_.a_ref_mps2 = 0.0;
      return;
    }
    target_v = std::copysign(std::min(p_.max_speed_mps, std::sqrt(2.0 * p_.deceleration_mps2 * std::abs(e))), e);
  }
  // Motion into an end limit is refused.
  if ((s_.at_lower_limit && target_v < 0.0) || (s_.at_upper_limit && target_v > 0.0)) target_v = 0.0;
  const double v = s_.v_ref_mps;
  const double dv = target_v - v;
  const bool speeding_up = (v == 0.0) || ((v > 0.0) == (dv > 0.0));
  const double rate = speeding_up ? p_.acceleration_mps2 : p_.deceleration_mps2;
  double v_new = v + std::clamp(dv, -rate * dt, rate * dt);
  // A reversal passes through zero: stop at zero within this step rather than cross at the
  // deceleration rate.
  if (v != 0.0 && (v > 0.0) != (v_new > 0.0) && v_new != 0.0) v_new = 0.0;
  double p_new = s_.p_ref_m + 0.5 * (v + v_new) * dt;
  if (s_.mode == AxisMode::contour && (target_m_ - s_.p_ref_m) * (target_m_ - p_new) <= 0.0) {
    // Arrived within this step: stop on the target.
    p_new = target_m_;
    v_new = 0.0;
    s_.in_position = true;
  }
  s_.a_ref_mps2 = (v_new - v) / dt;
  s_.p_ref_m = p_new;
  s_.v_ref_mps = v_new;
}

void StepperAxis::issueSteps() {
  const std::int64_t wanted = std::llround(s_.p_ref_m / p_.step_m);
  const std::int64_t n = wanted - s_.steps_issued;
  if (n == 0) return;
  const int dir = n > 0 ? 1 : -1;
  const bool accelerating = std::abs(s_.a_ref_mps2) > 1e-9;
  if (p_.miss_probability > 0.0 && accelerating) {
    for (std::int64_t k = 0; k < std::abs(n); ++k) {
      if (rng_.uniform() < p_.miss_probability) {
        // A lost step loses motion in the direction of travel; the total stays bounded.
        const int next = s_.missed_steps + dir;
        if (std::abs(next) <= p_.max_missed_steps) s_.missed_steps = next;
      }
    }
  }
  s_.steps_issued = wanted;
}

void StepperAxis::updateMechanics(double dt) {
  const double x_s = (s_.steps_issued - s_.missed_steps) * p_.step_m;
  const double v_s = (x_s - x_s_prev_) / dt;
  const double w = p_.natural_frequency_radps;
  const double half = 0.5 * p_.slack_m;
  const double d = x_s - s_.true_position_m;
  double acc = 0.0;
  if (d > half || d < -half) {
    const double dz = d - std::copysign(half, d);
    acc = w * w * dz + 2.0 * p_.damping_ratio * w * (v_s - s_.true_velocity_mps);
  } else {
    acc = -p_.free_damping_per_s * s_.true_velocity_mps;
  }
  s_.true_velocity_mps += acc * dt;
  s_.true_position_m += s_.true_velocity_mps * dt;
  x_s_prev_ = x_s;
  v_s_prev_ = v_s;
}

void StepperAxis::enforceLimits() {
  s_.at_lower_limit = false;
  s_.at_upper_limit = false;
  if (s_.true_position_m <= 0.0 || s_.true_position_m >= p_.stroke_m) {
    const bool lower = s_.true_position_m <= 0.0;
    const double x = lower ? 0.0 : p_.stroke_m;
    const bool moving_in = lower ? (s_.v_ref_mps < 0.0 || s_.true_velocity_mps < 0.0)
                                 : (s_.v_ref_mps > 0.0 || s_.true_velocity_mps > 0.0);
    s_.true_position_m = x;
    if (moving_in) {
      // The limit switch stops the axis: profile zeroed, steps realigned with the carriage.
      s_.true_velocity_mps = 0.0;
      s_.v_ref_mps = 0.0;
      s_.a_ref_mps2 = 0.0;
      s_.p_ref_m = x;
      s_.steps_issued = std::llround(x / p_.step_m) + s_.missed_steps;
      x_s_prev_ = (s_.steps_issued - s_.missed_steps) * p_.step_m;
      if (s_.mode == AxisMode::jog) s_.jog_speed_mps = 0.0;
      else target_m_ = x;
    }
    (lower ? s_.at_lower_limit : s_.at_upper_limit) = true;
  }
  const double q = p_.encoderResolution();
  s_.encoder_counts = static_cast<std::int64_t>(std::floor(s_.true_position_m / q + 1e-9));
  s_.measured_m = s_.encoder_counts * q;
}

void StepperAxis::advance(double dt) {
  SEAHOLD_CHECK(std::isfinite(dt) && dt > 0.0, "axis step must be > 0");
  updateProfile(dt);
  issueSteps();
  updateMechanics(dt);
  enforceLimits();
}

}  // namespace seahold::rig
