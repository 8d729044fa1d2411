#pragma once
// The 3-axis portal robot of thesis chapter 3 (BERGER LAHR PR6/2 + H axis with an added Z axis,
// driven by a Galil DMC-1360): three independent StepperAxis in the rig frame R (origin at the
// home end of each axis, X and Y horizontal, Z down). advance(dt) integrates the three axes with
// the fixed physics step of RigParams (the last sub-step shortened so the time is exact).
#include <array>
#include <cstdint>

#include "seahold/rig/stepper_axis.hpp"

namespace seahold::rig {

enum class Axis { X = 0, Y = 1, Z = 2 };

struct RigState {
  double time_s = 0.0;
  std::array<AxisState, 3> axes;
  Vec3 measured_R() const { return {axes[0].measured_m, axes[1].measured_m, axes[2].measured_m}; }
  Vec3 true_R() const { return {axes[0].true_position_m, axes[1].true_position_m, axes[2].true_position_m}; }
  Vec3 trueVelocity_R() const {
    return {axes[0].true_velocity_mps, axes[1].true_velocity_mps, axes[2].true_velocity_mps};
  }
  bool anyLimit() const;
};

class CartesianRig {
 public:
  /// Precondition: params.validate() is empty (checked). The axes start at rest at
  /// params.emulation.start_R. seed drives the missed steps.
  explicit CartesianRig(RigParams params, std::uint64_t seed = 1);

  void jog(Axis axis, double speed_mps);
  /// Jog speeds of X, Y, Z (m/s).
  void jog(const Vec3& speed_R);
  void moveTo(Axis axis, double target_m);
  void moveTo(const Vec3& target_R);
  /// Homing: all axes at rest at position_R (inside the strokes).
  void reset(const Vec3& position_R);
  /// Advances the rig by dt (s, > 0).
  void advance(double dt);

  RigState state() const;
  const AxisState& axis(Axis a) const { return axes_[static_cast<int>(a)].state(); }
  /// Encoder-measured carriage position in R (m).
  Vec3 measuredPosition_R() const;
  const RigParams& params() const { return params_; }
  double time() const { return time_s_; }

 private:
  RigParams params_;
  std::array<StepperAxis, 3> axes_;
  double time_s_ = 0.0;
};

}  // namespace seahold::rig
