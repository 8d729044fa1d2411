#pragma once
// Parameter sweeps: the Cartesian product of grid axes over a base scenario, run in parallel
// with oneTBB. Each run is independent and seeded by its scenario, so results do not depend on
// the number of threads. Writes results.csv (one row per run: the varied values, then the
// figures of merit) and summary.json (counts by status). An interrupted sweep (spec.stop) still
// writes every finished run; a sweep resumed over the same out_dir (spec.resume) skips the runs
// already in its results.csv, matched on the varied values, and writes the union.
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
  /// Read out_dir/results.csv first and skip the grid points it already holds. Its columns must
  /// be this sweep's (the same axis keys, in order), else InputError; its rows for points that
  /// are not in this grid are kept, after the grid's rows.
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
  int resumed = 0;             ///< runs taken from an earlier results.csv
  std::string brief;           ///< a few lines for the terminal
  double wall_time_s = 0.0;
};

/// All combinations, first axis slowest. Every variant is validated before any runs.
std::vector<std::vector<double>> gridPoints(const std::vector<GridAxis>& axes);

/// Runs the sweep; writes results.csv and summary.json into out_dir when it is not empty.
SweepResult runSweep(const SweepSpec& spec, const std::filesystem::path& out_dir);

}  // namespace seahold::experiments
