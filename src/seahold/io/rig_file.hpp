#pragma once
// Rig files: the emulated portal robot's parameters as YAML (data/rigs/portal.yaml ships).
//
// Schema (every key is checked; unknown keys are refused):
//   name: <text>                                  required
//   description: <text>                           optional
//   physics_step_s: <number>                      optional (2.5e-4)
//   axes: {x: AXIS, y: AXIS, z: AXIS}             all three required
//     AXIS: stroke_m, step_m, travel_per_rev_m, encoder_counts_per_rev, max_speed_mps,
//           acceleration_mps2, deceleration_mps2, natural_frequency_radps, damping_ratio,
//           slack_m, free_damping_per_s, miss_probability, max_missed_steps  (all required)
//   emulation:                                    required
//     T_vs_s, inner_steps, inner_step (divide | fixed), inner_step_s, K_ix, K_iy,
//     start_m: [X, Y, Z]                          required
//     jitter: {enabled: bool, mean_s, sd_s}       optional (off)
// Meanings and units: AxisParams and EmulationParams (rig_params.hpp).
#include <filesystem>

#include "seahold/rig/rig_params.hpp"

namespace seahold::io {

/// Parses and validates a rig file (read through io::loadYamlFile). Throws seahold::InputError(file, key, value, expected) for
/// a missing or unreadable file, invalid YAML, a missing, unknown or mistyped key, or a value
/// that fails RigParams::validate().
rig::RigParams loadRigFile(const std::filesystem::path& path);

}  // namespace seahold::io
