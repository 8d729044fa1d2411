#pragma once
// The plant of the closed loop: the vehicle model alone, or the vehicle model carried by the
// emulated Cartesian rig of chapter 3 (the camera then rides on the robot, which follows the
// model's surge and sway; R2.3). One call advances one control period under held thrust.
#include <memory>
#include <optional>
#include <string>

#include "seahold/core/pose.hpp"
#include "seahold/core/random.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/rig/emulation.hpp"
#include "seahold/vehicle/propagator.hpp"

namespace seahold::sim {

class Plant {
 public:
  /// Keeps references to both: they must outlive the plant (a temporary scenario is refused).
  Plant(const io::Scenario& scenario, const vehicle::VehicleModel& model);
  Plant(io::Scenario&&, const vehicle::VehicleModel&) = delete;
  Plant(const io::Scenario&, vehicle::VehicleModel&&) = delete;

  /// Pose and velocity of what carries the camera: the vehicle, or the robot (level, at the
  /// rig's height) whose x, y follow the model.
  const vehicle::VehicleState& state() const { return state_; }
  /// The camera's pose in the Earth frame (camera = body, A3).
  Pose cameraPose() const { return poseFromEta(state_.eta); }
  /// Earth-frame horizontal velocity of the carrier (the ground-truth PID's measurement).
  Vec2 velocityW() const;
  /// Length of the next control period: T_s, or a jittered one on the rig (R2.4). Under a jitter
  /// fault of severity s, on either plant: max(h, N(213 ms, (115 ms s)^2)), h the integration
  /// step (the thesis's measured periods, R2.4), from the scenario's "fault.jitter" stream.
  double nextPeriod(std::optional<double> jitter_severity = std::nullopt);
  /// Advances T_s under the commands U; a failure (non-finite state, a rig end limit) is returned
  /// as a sentence. A vehicle whose thrusters lag (VehicleModel::commandTimeConstants) is
  /// advanced one integration step h at a time, each under the mean over the step of the
  /// exponential approach of the acting commands to U,
  ///   U_a(t + s) = U + (U_a(t) - U) e^(-s / tau_i),   mean over h: U + (U_a - U) tau_i / h (1 - e^(-h / tau_i)),
  /// exact for the impulse of a thrust linear in the command.
  std::optional<std::string> advance(const vehicle::ThrusterVector& U, const Vec3& Vc_W, double T_s);
  /// The commands acting on the thrusters now: those last given, or their lagged values.
  const vehicle::ThrusterVector& actingCommands() const { return acting_; }

 private:
  const io::Scenario& scenario_;
  const vehicle::VehicleModel& model_;
  std::unique_ptr<rig::RigEmulation> rig_;
  vehicle::VehicleState state_;
  Eigen::VectorXd time_constants_;  ///< empty: the commands act at once
  vehicle::ThrusterVector acting_;
  Rng jitter_rng_;
  void syncFromRig();
};

}  // namespace seahold::sim
