#include "seahold/rig/rig_params.hpp"

#include <cmath>

#include <fmt/format.h>

namespace seahold::rig {

namespace {

std::optional<ParameterProblem> positive(const std::string& key, double v) {
  if (!std::isfinite(v) || v <= 0.0) return ParameterProblem{key, fmt::format("{}", v), "a finite number > 0"};
  return std::nullopt;
}

std::optional<ParameterProblem> nonNegative(const std::string& key, double v) {
  if (!std::isfinite(v) || v < 0.0) return ParameterProblem{key, fmt::format("{}", v), "a finite number >= 0"};
  return std::nullopt;
}

}  // namespace

std::optional<ParameterProblem> AxisParams::validate(const std::string& p) const {
  if (auto e = positive(p + "stroke_m", stroke_m)) return e;
  if (auto e = positive(p + "step_m", step_m)) return e;
  if (auto e = positive(p + "travel_per_rev_m", travel_per_rev_m)) return e;
  if (encoder_counts_per_rev <= 0)
    return ParameterProblem{p + "encoder_counts_per_rev", fmt::format("{}", encoder_counts_per_rev), "an integer > 0"};
  if (auto e = positive(p + "max_speed_mps", max_speed_mps)) return e;
  if (auto e = positive(p + "acceleration_mps2", acceleration_mps2)) return e;
  if (auto e = positive(p + "deceleration_mps2", deceleration_mps2)) return e;
  if (auto e = positive(p + "natural_frequency_radps", natural_frequency_radps)) return e;
  if (auto e = positive(p + "damping_ratio", damping_ratio)) return e;
  if (auto e = nonNegative(p + "slack_m", slack_m)) return e;
  if (auto e = nonNegative(p + "free_damping_per_s", free_damping_per_s)) return e;
  if (!std::isfinite(miss_probability) || miss_probability < 0.0 || miss_probability > 1.0)
    return ParameterProblem{p + "miss_probability", fmt::format("{}", miss_probability), "a number in [0, 1]"};
  if (max_missed_steps < 0)
    return ParameterProblem{p + "max_missed_steps", fmt::format("{}", max_missed_steps), "an integer >= 0"};
  return std::nullopt;
}

std::optional<ParameterProblem> EmulationParams::validate(const std::string& p) const {
  if (auto e = positive(p + "T_vs_s", T_vs_s)) return e;
  if (inner_steps < 1) return ParameterProblem{p + "inner_steps", fmt::format("{}", inner_steps), "an integer >= 1"};
  if (auto e = positive(p + "inner_step_s", inner_step_s)) return e;
  if (auto e = nonNegative(p + "K_ix", K_ix)) return e;
  if (auto e = nonNegative(p + "K_iy", K_iy)) return e;
  if (auto e = positive(p + "jitter.mean_s", jitter.mean_s)) return e;
  if (auto e = nonNegative(p + "jitter.sd_s", jitter.sd_s)) return e;
  return std::nullopt;
}

std::optional<ParameterProblem> RigParams::validate() const {
  const char* keys[3] = {"axes.x.", "axes.y.", "axes.z."};
  for (int i = 0; i < 3; ++i)
    if (auto e = axis(i).validate(keys[i])) return e;
  if (auto e = positive("physics_step_s", physics_step_s)) return e;
  if (physics_step_s > 1e-3)
    return ParameterProblem{"physics_step_s", fmt::format("{}", physics_step_s), "at most 0.001 s"};
  for (int i = 0; i < 3; ++i) {
    const double w = axis(i).natural_frequency_radps;
    if (w * physics_step_s > 0.1)
      return ParameterProblem{std::string(keys[i]) + "natural_frequency_radps", fmt::format("{}", w),
                              fmt::format("omega_n * physics_step_s <= 0.1 (omega_n <= {})", 0.1 / physics_step_s)};
  }
  if (auto e = emulation.validate("emulation.")) return e;
  for (int i = 0; i < 3; ++i) {
    const double s = emulation.start_R[i];
    if (!std::isfinite(s) || s < 0.0 || s > axis(i).stroke_m)
      return ParameterProblem{"emulation.start_m", fmt::format("{}", s),
                              fmt::format("a position inside the {} stroke [0, {}] m", axis(i).name, axis(i).stroke_m)};
  }
  return std::nullopt;
}

}  // namespace seahold::rig
