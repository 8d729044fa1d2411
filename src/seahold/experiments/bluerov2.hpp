#pragma once
// The BlueROV2 report (`seahold reproduce bluerov2`), written to <out>/reproduction-bluerov2.md:
//  (a) the BlueROV2 Heavy's static current capacity per axis and the surge flow above which it
//      diverges in pitch (vehicle/fossen_capacity.hpp);
//  (b) station keeping on ideal points, the BlueROV2 (bluerov2-points, the fully actuated law
//      2.5d-6dof; and bluerov2-points-attitude-hold, with a 50 Hz roll/pitch hold) beside
//      ANGUS 003 (ch6-run1, the thesis's 2.5d law), under a surge current against the nose at
//      fractions of the BlueROV2's surge capacity, up to and past it;
//  (c) both on rendered images under their presets' current (-0.2, -0.1, -0.1) m/s
//      (bluerov2-2.5d-images, angus-2.5d-images).
// Residual: the mean position over the final window minus the station (outcome.hpp, A4);
// thruster use: the fraction of control periods with a thruster at the end of its range.
#include <filesystem>
#include <string>
#include <vector>

#include "seahold/sim/outcome.hpp"
#include "seahold/vehicle/fossen_capacity.hpp"

namespace seahold::experiments {

struct Bluerov2Options {
  std::filesystem::path out_dir = "docs";
  bool quick = false;  ///< 150 s runs judged over their last 50 s, no image runs: a smoke test
};

struct Bluerov2Run {
  std::string vehicle;  ///< "BlueROV2 Heavy", "BlueROV2 Heavy + attitude hold" or "ANGUS 003"
  std::string preset;
  double current_mps = 0.0;  ///< the surge current's speed against the nose (b); 0 for (c)
  double capacity_fraction = 0.0;  ///< of the BlueROV2's surge capacity (b)
  sim::Outcome outcome;
};

struct Bluerov2Report {
  std::vector<vehicle::AxisCurrentCapacity> capacity;  ///< (a)
  double pitch_divergence_mps = 0.0;           ///< (a) the free vehicle's Munk divergence speed in surge
  double pitch_divergence_with_law_mps = 0.0;  ///< (a) the same with the preset's pitch K_P
  std::vector<Bluerov2Run> points;                     ///< (b): per current, BlueROV2 (both) then ANGUS
  std::vector<Bluerov2Run> images;                     ///< (c)
  std::string markdown;
  std::string brief;
};

/// Runs (a)-(c) and writes <out>/reproduction-bluerov2.md.
Bluerov2Report reproduceBluerov2(const Bluerov2Options& options);

}  // namespace seahold::experiments
