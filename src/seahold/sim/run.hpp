#pragma once
// One closed-loop run of a scenario, optionally streamed into a run folder:
//   scenario.yaml   the fully resolved scenario (repeatable exactly)
//   timeseries.csv  one row per control period, units in the header
//   features.csv    per period and target point: pixel position now and at the start
//   summary.json    outcome and figures of merit (outcome.hpp)
// Each file is written under "<name>.partial" and renamed when complete; timeseries.csv is
// flushed every simulated second, so a killed run keeps its rows in timeseries.csv.partial.
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>

#include "seahold/io/scenario.hpp"
#include "seahold/sim/outcome.hpp"

namespace seahold::sim {

struct RunOptions {
  std::optional<std::filesystem::path> out_dir;  ///< no folder: figures of merit only
  const std::atomic<bool>* stop = nullptr;       ///< set by a signal handler: stop cleanly
  std::function<void(double t, double duration)> progress;  ///< called about once a simulated second
  Trajectory* trajectory_out = nullptr;          ///< receives the per-period pose history
};

/// Runs the scenario to its duration or to its first stop event. Throws io::IoError when the run
/// folder cannot be written; never returns NaN figures.
Outcome runScenario(const io::Scenario& scenario, const RunOptions& options = {});

}  // namespace seahold::sim
