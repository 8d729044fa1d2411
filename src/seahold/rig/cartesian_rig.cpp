#include "seahold/rig/cartesian_rig.hpp"

#include <cmath>

#include "seahold/core/error.hpp"

namespace seahold::rig {

namespace {
const RigParams& checked(const RigParams& p) {
  const auto problem = p.validate();
  SEAHOLD_CHECK(!problem, problem ? problem->message() : "");
  return p;
}
}  // namespace

bool RigState::anyLimit() const {
  for (const auto& a : axes)
    if (a.at_lower_limit || a.at_upper_limit) return true;
  return false;
}

CartesianRig::CartesianRig(RigParams params, std::uint64_t seed)
    : params_(checked(params)),
      axes_{StepperAxis(params_.x, params_.emulation.start_R.x(), seed),
            StepperAxis(params_.y, params_.emulation.start_R.y(), seed),
            StepperAxis(params_.z, params_.emulation.start_R.z(), seed)} {}

void CartesianRig::jog(Axis axis, double speed_mps) { axes_[static_cast<int>(axis)].jog(speed_mps); }

void CartesianRig::jog(const Vec3& speed_R) {
  for (int i = 0; i < 3; ++i) axes_[i].jog(speed_R[i]);
}

void CartesianRig::moveTo(Axis axis, double target_m) { axes_[static_cast<int>(axis)].moveTo(target_m); }

void CartesianRig::moveTo(const Vec3& target_R) {
  for (int i = 0; i < 3; ++i) axes_[i].moveTo(target_R[i]);
}

void CartesianRig::reset(const Vec3& position_R) {
  for (int i = 0; i < 3; ++i) axes_[i].reset(position_R[i]);
}

void CartesianRig::advance(double dt) {
  SEAHOLD_CHECK(std::isfinite(dt) && dt > 0.0, "rig step must be > 0");
  const double h = params_.physics_step_s;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / h - 1e-9)));
  const double hs = dt / n;
  for (int k = 0; k < n; ++k)
    for (auto& a : axes_) a.advance(hs);
  time_s_ += dt;
}

RigState CartesianRig::state() const {
  RigState s;
  s.time_s = time_s_;
  for (int i = 0; i < 3; ++i) s.axes[i] = axes_[i].state();
  return s;
}

Vec3 CartesianRig::measuredPosition_R() const {
  return {axes_[0].state().measured_m, axes_[1].state().measured_m, axes_[2].state().measured_m};
}

}  // namespace seahold::rig
