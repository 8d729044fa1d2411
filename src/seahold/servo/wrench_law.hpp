#pragma once
// The 2 1/2 D law of a fully actuated vehicle (roll and pitch actuated, e.g. the BlueROV2
// Heavy): the full task (6.14) and its full interaction matrix L (6.15), a PID per body axis,
// and a body wrench as output, to be allocated to the thrusters (vehicle/wrench_allocator.hpp).
//
// The error it regulates is the body-frame displacement that the task measures,
//     delta = L^-1 e,
// to first order the pose of the camera (= body, A3) relative to the desired one: e_dot = L nu,
// so the twist nu = -L^-1 e of the proportional law (6.19) with lambda = K = 1 is -delta (it
// undoes delta in one second). delta is in m (x y z) and rad (the theta-u vector Omega l, whose
// block of L^-1 is the identity, 6.21). The law is
//     tau = -(K_P delta + K_D delta_dot + K_I int delta) + tau_ff,
// delta_dot and int delta as in pid.hpp (A13), gains in physical units per axis:
// K_P in N/m and N m/rad, K_D in N s/m and N m s/rad, K_I in N/(m s) and N m/(rad s).
// tau_ff is a constant feed-forward, the hover wrench g(0) = [0 0 -(W - B) 0 0 0] of Fossen
// (4.6) for a level vehicle: it holds a level vehicle's depth without waiting for the integral.
// Roll and pitch are controlled like the other axes, so no tilt offset (A9) remains to
// compensate: the task is zero only at the desired pose.
#include <optional>
#include <string>

#include "seahold/core/result.hpp"
#include "seahold/core/types.hpp"
#include "seahold/servo/pid.hpp"
#include "seahold/servo/task_function.hpp"

namespace seahold::servo {

struct WrenchLawOptions {
  PidOptions<6> pid;               ///< gains in physical units (see above)
  Vec6 feed_forward = Vec6::Zero();  ///< tau_ff, N and N m
  std::optional<std::string> validate() const;
};

struct WrenchCommand {
  Vec6 tau = Vec6::Zero();    ///< body wrench [X Y Z K M N], N and N m
  Vec6 delta = Vec6::Zero();  ///< L^-1 e, m and rad
  PidOutput<6> pid;           ///< on delta
};

class FullyActuatedTwoHalfDController {
 public:
  /// Precondition: options.validate() is empty (checked).
  explicit FullyActuatedTwoHalfDController(WrenchLawOptions options);
  /// Fails with singular_interaction, the PID untouched, when L is not invertible (the
  /// tilt-compensated task's L always is not: use the thesis task).
  core::Result<WrenchCommand> update(const TwoHalfDTask& task);
  void reset() { pid_.reset(); }

 private:
  WrenchLawOptions options_;
  Pid6 pid_;
};

}  // namespace seahold::servo
