#pragma once
// The command held in a period without a fresh measurement (run.hpp): the last fresh output
// with its demand (and body wrench) replaced by the fresh ones low-pass filtered,
//   d_k = d_{k-1} + (1 - exp(-T_s / tau)) (u_k - d_{k-1}),   tau = 5 s,
// the thrust that balanced the current, without the limit cycle's swing that the very last
// command may be caught in. Zero thrust before the first fresh period.
#include "seahold/sim/laws/law.hpp"

namespace seahold::sim {

class HoldPolicy {
 public:
  static constexpr double kTimeConstantS = 5.0;
  /// T_s: the control period (s), > 0.
  explicit HoldPolicy(double T_s);
  /// Records the output of a fresh period.
  void fresh(const ControlOutput& out);
  /// What a period without a fresh measurement commands.
  ControlOutput held() const;

 private:
  double a_;
  ControlOutput last_;
  Vec4 demand_ = Vec4::Zero();
  Vec6 wrench_ = Vec6::Zero();
  bool have_ = false;
};

}  // namespace seahold::sim
