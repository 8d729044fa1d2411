#pragma once
// Parameter sweeps: the Cartesian product of grid axes over a base scenario, run in parallel
// with oneTBB. Each run is independent and seeded by its scenario, so results do not depend on
// the number of threads. In out_dir:
//   sweep.json           what the sweep is (resolved base scenario, --set values, grid) and
//                        whether it is complete
//   results.partial.csv  each finished run's row, appended and flushed as it finishes (kill -9
//                        loses only the runs in flight); removed once results.csv is written
//   results.csv          one row per run in grid order (the varied values, then the figures of
//                        merit), written only when every run has finished
//   summary.json         counts by status, also only for a complete sweep
// An interrupted sweep (spec.stop, checked while loading, between and inside runs and while
// writing) leaves results.partial.csv and never replaces an earlier complete results.csv. A
// sweep resumed over the same out_dir (spec.resume) refuses a folder whose sweep.json differs,
// skips the runs already in its rows, matched on the varied values, and completes the sweep.
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "seahold/io/scenario.hpp"
#include "seahold/sim/outcome.hpp"

namespace seahold::experiments {

/// One axis of a grid: a scenario key (as for --set) and its values.
struct GridAxis {
  std::string key;
  std::vector<double> values;
};

/// Parses "key=start:stop:step" (stop included, to within step/1000) or "key=v1,v2,...".
/// Throws InputError for a malformed axis, a zero or wrongly signed step, or > 100000 values.
GridAxis parseGridAxis(const std::string& text);

struct SweepSpec {
  io::ScenarioRequest base;
  std::vector<GridAxis> axes;
  int jobs = 2;
  const std::atomic<bool>* stop = nullptr;
  /// Continue the sweep of out_dir: InputError unless its sweep.json names the same base
  /// scenario, --set values and grid (or the folder holds no results at all); the points in its
  /// results.partial.csv (and results.csv of a complete sweep) are not run again.
  bool resume = false;
};

struct SweepRun {
  std::vector<double> values;  ///< one per axis
  sim::Outcome outcome;   ///< not filled for a resumed run (its row came from results.csv)
  bool finished = false;
  bool resumed = false;   ///< taken from an earlier results.csv, not run again
  std::vector<std::string> cells;  ///< the results.csv row, for every finished run
};

struct SweepResult {
  std::vector<SweepRun> runs;  ///< in grid order
  int resumed = 0;             ///< runs taken from the folder's earlier rows
  bool interrupted = false;    ///< stopped before every run finished: no results.csv was written
  std::string brief;           ///< a few lines for the terminal
  double wall_time_s = 0.0;
};

/// The columns of results.csv: the axes' keys, then status, on_station, settling_time_s, the final
/// position and attitude errors, max_excursion_m, limit_cycle_m, drift_mps, min_features,
/// saturated_fraction, sim_time_s and stop_reason.
std::vector<std::string> resultColumns(const std::vector<GridAxis>& axes);

/// All combinations, first axis slowest. Throws InputError for more than 100000 in all.
std::vector<std::vector<double>> gridPoints(const std::vector<GridAxis>& axes);

/// Runs the sweep; writes its files into out_dir when it is not empty. Every variant is
/// validated (InputError) before any runs.
SweepResult runSweep(const SweepSpec& spec, const std::filesystem::path& out_dir);

}  // namespace seahold::experiments
