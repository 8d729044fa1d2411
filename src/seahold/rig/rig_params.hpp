#pragma once
// Parameters of the emulated Cartesian (portal) robot of thesis chapter 3 (SPEC R2) and of the
// emulation loop that makes it follow a vehicle model (3.3.1, fig. 3.3). Values come from a rig
// file (data/rigs/portal.yaml, read by io/rig_file.hpp); the defaults here are neutral placeholders.
//
// Frames: the rig frame R has its origin at the home (lower) end of each axis; X and Y span the
// horizontal plane of the tank, Z points down. The emulation maps the vehicle's Earth frame W
// (NED) onto R by a translation only: x_W -> X, y_W -> Y (the start point of a run is W's origin).
#include <optional>
#include <string>

#include "seahold/core/types.hpp"
#include "seahold/vehicle/vehicle_model.hpp"

namespace seahold::rig {

using ParameterProblem = vehicle::ParameterProblem;

/// One stepper-motor axis (table 3.1 and 3.1.1), its motion controller's profile limits
/// (Galil DMC-1360 jogging and contouring modes, 3.1.2) and the mechanics between the step
/// field and the measured carriage position.
///
/// Mechanics (a modelling choice: the thesis attributes the velocity overshoot at thrust
/// reversal to "the combined action of the axis inertia and of the mechanical slack", 3.3.2):
/// the carriage (axis inertia, reflected) is pulled towards the step field position x_s through
/// a stiff, damped coupling (the motor's magnetic stiffness and the toothed belt) that has a
/// dead band of width slack_m:
///   d = x_s - x_c,   dz = d - sign(d) slack/2 if |d| > slack/2, else 0,
///   x_c'' = omega_n^2 dz + 2 zeta omega_n (v_s - v_c)  while engaged (dz != 0),
///   x_c'' = -free_damping v_c                          inside the slack.
/// The encoder reads the carriage position x_c, quantised to travel_per_rev / counts_per_rev.
struct AxisParams {
  std::string name = "X";
  double stroke_m = 1.0;                 ///< travel between the two end limits
  double step_m = 1e-4;                  ///< travel per motor step (table 3.1)
  double travel_per_rev_m = 0.1;         ///< travel per motor revolution (100 mm, belt axes)
  int encoder_counts_per_rev = 2000;     ///< 500 lines x 2 channels in quadrature, x4 decoding
  double max_speed_mps = 1.0;            ///< jog speed limit
  double acceleration_mps2 = 1.0;        ///< profile acceleration (|v| increasing)
  double deceleration_mps2 = 1.0;        ///< profile deceleration (|v| decreasing)
  double natural_frequency_radps = 60.0; ///< omega_n of the carriage on its coupling
  double damping_ratio = 0.7;            ///< zeta of the coupling
  double slack_m = 0.0;                  ///< dead band of the belt/coupling (total width)
  double free_damping_per_s = 5.0;       ///< friction rate while coasting inside the slack
  double miss_probability = 0.0;         ///< chance that one step issued while accelerating is lost
  int max_missed_steps = 8;              ///< the most missed steps that can accumulate (table 3.1)

  /// Encoder resolution (m per count).
  double encoderResolution() const { return travel_per_rev_m / encoder_counts_per_rev; }
  /// The first problem found, the key prefixed by `prefix` (e.g. "axes.x.").
  std::optional<ParameterProblem> validate(const std::string& prefix = "") const;
};

/// How the inner loop's step is chosen (R2.3).
enum class InnerStepMode {
  divide,  ///< inner_steps steps of T_vs / inner_steps: model time = rig time = T_vs
  fixed,   ///< steps of inner_step_s (thesis: 6.5 ms), at most inner_steps of them and no more
           ///< than fit in T_vs; the rig then runs on at the last jog speed for the rest of
           ///< the period while the model waits (the thesis's real-time target, 30 x 6.5 = 195 ms)
};

/// Random visual-servo periods (R2.4): T_vs ~ N(mean, sd), never below min_s.
struct PeriodJitter {
  bool enabled = false;
  double mean_s = 0.213;
  double sd_s = 0.115;
};

/// The emulation loop of fig. 3.3.
struct EmulationParams {
  double T_vs_s = 0.2;               ///< nominal visual-servo period
  int inner_steps = 30;              ///< model + jog updates per period
  InnerStepMode inner_step_mode = InnerStepMode::divide;
  double inner_step_s = 0.0065;      ///< T_robot, used by InnerStepMode::fixed
  double K_ix = 1.0;                 ///< 1/s, integral gain of the X velocity loop
  double K_iy = 10.0;                ///< 1/s, integral gain of the Y velocity loop
  Vec3 start_R = Vec3(1.925, 1.385, 0.15);  ///< rig position of W's origin at the start (m)
  PeriodJitter jitter;

  std::optional<ParameterProblem> validate(const std::string& prefix = "") const;
};

struct RigParams {
  std::string name = "portal";
  AxisParams x, y, z;
  double physics_step_s = 2.5e-4;    ///< integration step of the axis mechanics
  EmulationParams emulation;

  const AxisParams& axis(int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  /// Axes, emulation, and the start point inside every stroke.
  std::optional<ParameterProblem> validate() const;
};

}  // namespace seahold::rig
