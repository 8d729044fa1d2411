#include "seahold/rig/emulation.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "seahold/core/error.hpp"
#include "seahold/vehicle/kinematics.hpp"

namespace seahold::rig {

RigEmulation::RigEmulation(const vehicle::VehicleModel& model, RigParams params, std::uint64_t seed,
                           vehicle::VehicleState initial)
    : vehicle_(model),
      params_(std::move(params)),
      rig_(params_, seed),
      state_(initial),
      jitter_rng_(Rng::stream(seed, "rig.jitter")) {
  origin_R_ = params_.emulation.start_R.head<2>() - state_.eta.head<2>();
}

Vec2 RigEmulation::toW(const Vec3& p_R) const { return p_R.head<2>() - origin_R_; }

Vec2 RigEmulation::robotPosition() const { return toW(rig_.measuredPosition_R()); }

Vec2 RigEmulation::robotTruePosition() const { return toW(rig_.state().true_R()); }

Vec2 RigEmulation::robotTrueVelocity() const { return rig_.state().trueVelocity_R().head<2>(); }

double RigEmulation::nextPeriod() {
  const auto& e = params_.emulation;
  if (!e.jitter.enabled) return e.T_vs_s;
  const double min_s = e.inner_step_mode == InnerStepMode::fixed ? e.inner_step_s : e.T_vs_s / e.inner_steps;
  return std::max(min_s, jitter_rng_.normal(e.jitter.mean_s, e.jitter.sd_s));
}

StepResult RigEmulation::period(const Vec4& U, const Vec3& Vc_W, double T_vs_s) {
  SEAHOLD_CHECK(std::isfinite(T_vs_s) && T_vs_s > 0.0, "the period must be finite and > 0");
  const auto& e = params_.emulation;
  StepResult r;
  r.T_vs_s = T_vs_s;
  if (e.inner_step_mode == InnerStepMode::divide) {
    r.inner_steps = e.inner_steps;
    r.inner_step_s = T_vs_s / e.inner_steps;
  } else {
    r.inner_step_s = e.inner_step_s;
    r.inner_steps = std::clamp(static_cast<int>(std::floor(T_vs_s / e.inner_step_s + 1e-9)), 1, e.inner_steps);
  }
  const double h = r.inner_step_s;
  const Vec2 K(e.K_ix, e.K_iy);
  const Vec2 start_measured = robotPosition();
  const double t0 = rig_.time();
  double rig_time_used = 0.0;
  for (int k = 0; k < r.inner_steps; ++k) {
    const Vec2 x_k = state_.eta.head<2>();
    const Vec2 e_k = x_k - robotPosition();                            // 1
    const auto pr = vehicle::propagate(vehicle_, state_, Vc_W, U, h, h);  // 2
    if (!pr) {
      r.status = EmulationStatus::model_failed;
      r.model_failure = pr.failure();
      r.message = "the vehicle model's integration failed during the rig emulation";
      return r;
    }
    model_time_s_ += h;
    r.model_time_s += h;
    const Vec2 xdot_mean = (state_.eta.head<2>() - x_k) / h;
    const Vec2 jog = xdot_mean + K.cwiseProduct(e_k);                    // 3
    rig_.jog(Vec3(jog.x(), jog.y(), 0.0));
    rig_.advance(h);                                                     // 4
    rig_time_used += h;
    if (record_) {
      InnerSample s;
      s.t_s = rig_.time();
      s.model_xy_W = state_.eta.head<2>();
      s.model_uv = state_.nu.head<2>();
      s.model_xdot_W = vehicle::etaDot(state_.eta, state_.nu).head<2>();
      s.robot_xy_W = robotPosition();
      s.robot_true_xy_W = robotTruePosition();
      s.robot_velocity_W = robotTrueVelocity();
      s.jog_mps = jog;
      r.samples.push_back(s);
    }
  }
  // Fixed mode: the rig runs on at the last jog speed while the model waits for new thrusters.
  const double rest = T_vs_s - rig_time_used;
  if (rest > 1e-12) rig_.advance(rest);
  robot_velocity_W_ = (robotPosition() - start_measured) / (rig_.time() - t0);
  const RigState rs = rig_.state();
  for (int i = 0; i < 2; ++i) {
    const auto& a = rs.axes[i];
    if (a.at_lower_limit || a.at_upper_limit) {
      r.status = EmulationStatus::limit_reached;
      r.message = fmt::format("the {} axis reached its {} end limit at t = {:.2f} s: the run left the rig's stroke",
                              rig_.params().axis(i).name, a.at_lower_limit ? "lower" : "upper", rig_.time());
      break;
    }
  }
  return r;
}

}  // namespace seahold::rig
