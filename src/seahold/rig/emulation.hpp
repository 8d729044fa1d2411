#pragma once
// The emulation of a vehicle's surge and sway on the portal robot (thesis 3.3.1, fig. 3.3;
// SPEC R2.3-R2.4). Each visual-servo period T_vs the thruster values U are held and the
// inner loop runs n times with step h (InnerStepMode: n = 30, h = T_vs / 30 by default; or the
// thesis's T_robot = 6.5 ms):
//   1. e_k = x_W(t_k) - X_p(t_k)                       (position error, encoder-measured X_p)
//   2. the vehicle model is integrated one step h (one RK4 step, same U and current)
//   3. jog_x = xdot_W,k+1/2 + K_ix e_k                 (PI velocity loop, see below)
//   4. the robot jogs at jog_x for h.
// The same on Y with K_iy; Z is held at the rig height. xdot_W,k+1/2 = (x_W(t_k+1) - x_W(t_k))/h
// is the model's mean velocity over the step, the feed-forward (proportional) part. The
// integral part: the thesis names K_ix, K_iy "integration coefficients" of a "simple PI
// velocity control" fed by the encoders. The integral of the velocity error,
// int (xdot_W - Xdot_p) dt, is exactly the difference of the two displacements since the start,
// which is e_k (both start together), so K_i (1/s) multiplies the position error; with
// K_ix = 1, K_iy = 10 (3.3.2) a velocity lag on X is corrected with a 1 s time constant, on Y
// with 0.1 s. The model position x_W = eta(0..1) is that of W; the robot's is
// X_p - start_R.x + eta_0.x (W's axes are parallel to the rig's).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "seahold/core/random.hpp"
#include "seahold/rig/cartesian_rig.hpp"
#include "seahold/vehicle/propagator.hpp"

namespace seahold::rig {

enum class EmulationStatus {
  ok,
  limit_reached,  ///< an axis sits on an end limit: the run left the rig's strokes
  model_failed,   ///< the vehicle model's integration failed (see model_failure)
};

/// One inner step, recorded when RigEmulation::recordInnerSteps(true).
struct InnerSample {
  double t_s = 0.0;           ///< rig time at the end of the step
  Vec2 model_xy_W;            ///< m
  Vec2 model_uv;              ///< body surge/sway velocity u, v (m/s)
  Vec2 model_xdot_W;          ///< Earth-frame velocity of the model (m/s)
  Vec2 robot_xy_W;            ///< encoder-measured (m)
  Vec2 robot_true_xy_W;       ///< carriage (m)
  Vec2 robot_velocity_W;      ///< carriage velocity (m/s)
  Vec2 jog_mps;               ///< jog speeds commanded for this step
};

struct StepResult {
  EmulationStatus status = EmulationStatus::ok;
  std::string message;        ///< a sentence when status != ok
  std::optional<core::Failure> model_failure;  ///< why the model integration failed (model_failed)
  double T_vs_s = 0.0;        ///< length of this period (rig time)
  double model_time_s = 0.0;  ///< model time integrated in this period (< T_vs in fixed mode)
  int inner_steps = 0;
  double inner_step_s = 0.0;
  std::vector<InnerSample> samples;  ///< empty unless recording
  bool ok() const { return status == EmulationStatus::ok; }
};

class RigEmulation {
 public:
  /// The model is borrowed and must outlive the emulation. Precondition: params.validate()
  /// is empty (checked). The rig starts at rest at params.emulation.start_R, the model at
  /// initial (W's origin is where the rig starts). seed drives missed steps and jitter.
  RigEmulation(const vehicle::VehicleModel& model, RigParams params, std::uint64_t seed = 1,
               vehicle::VehicleState initial = {});

  /// One period of length T_vs_s (> 0, finite) with thrusters U and current Vc_W (W, m/s).
  StepResult period(const Vec4& U, const Vec3& Vc_W, double T_vs_s);
  /// One period of the nominal length, or of a random length when jitter is enabled.
  StepResult period(const Vec4& U, const Vec3& Vc_W) { return period(U, Vc_W, nextPeriod()); }
  /// The next period length: T_vs, or max(min, N(mean, sd)) with jitter (R2.4), where min is
  /// one inner step (inner_step_s in fixed mode, T_vs / inner_steps in divide mode).
  double nextPeriod();

  /// Encoder-measured robot position in W (m): what the thesis plots as the robot's.
  Vec2 robotPosition() const;
  /// Carriage position in W (m): where the camera really is.
  Vec2 robotTruePosition() const;
  /// Velocity from the encoders by straight differentiation over the last period (m/s), as
  /// the thesis computed it (3.3.2).
  Vec2 robotVelocity() const { return robot_velocity_W_; }
  /// Carriage velocity (m/s).
  Vec2 robotTrueVelocity() const;
  /// Carriage position in the rig frame R (m), z at the rig's height.
  Vec3 cameraPosition_R() const { return rig_.state().true_R(); }

  const vehicle::VehicleState& model() const { return state_; }
  const CartesianRig& rig() const { return rig_; }
  double time() const { return rig_.time(); }
  double modelTime() const { return model_time_s_; }
  void recordInnerSteps(bool on) { record_ = on; }

 private:
  Vec2 toW(const Vec3& p_R) const;

  const vehicle::VehicleModel& vehicle_;
  RigParams params_;
  CartesianRig rig_;
  vehicle::VehicleState state_;
  Vec2 origin_R_;  ///< rig X, Y of W's origin
  double model_time_s_ = 0.0;
  Vec2 robot_velocity_W_ = Vec2::Zero();
  Rng jitter_rng_;
  bool record_ = false;
};

}  // namespace seahold::rig
