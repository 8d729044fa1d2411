#pragma once
// The scenario's `current` (environment/current.hpp): a 3-vector [X_c, Y_c, Z_c] (m/s, Earth
// frame) for the thesis's constant current, or a map with `model:` and the model's keys:
//
//   model: step          from: [..], to: [..], start: s
//   model: ramp          from: [..], to: [..], start: s, duration: s (> 0)
//   model: gauss-markov  speed: GM, azimuth_deg: GM, elevation_deg: GM
//                        (GM = {mean, tau_s (> 0), sd (>= 0), min, max}; min/max optional)
//   model: profile       file: CSV (a path, or a name in data/currents/), station_depth_m,
//                        variation: {tau_s, sd} (optional, every row's components),
//                        tide: {flood_azimuth_deg, ebb_azimuth_deg,
//                               constituents: [{name, amplitude_mps, phase_deg, period_h (> 0)}]}
//
// Every key is checked here (the scenario schema lets `current` be a list or a map); an unknown,
// missing or bad one throws InputError naming `current.<key>`.
#include "seahold/environment/current.hpp"
#include "seahold/io/scenario_reader.hpp"

namespace seahold::io {

environment::CurrentSpec parseCurrent(const ScenarioReader& r);

}  // namespace seahold::io
