#pragma once
// Monte-Carlo studies: N seeded variants of one scenario (the sweep engine over seed = 1..N,
// sweep.hpp), and the distribution of their figures of merit. In out_dir, beside the sweep's
// files (results.csv: one row per run):
//   study.md   status counts; the 5 / 50 / 95 % quantiles of the final position error (norm of
//              the final-window mean, runs with a steady state), the maximum excursion, the limit
//              cycle and the fraction of periods with a saturated thruster; it refers to the
//              histograms figures/study_*.png drawn by scripts/plot_study.py.
// What varies between the runs is what the scenario draws from its seed: sensor noise, RANSAC,
// a Gauss-Markov current, the seabed's marine snow. A scenario that draws nothing gives N equal
// runs, which study.md says.
#include <atomic>
#include <filesystem>
#include <string>

#include "seahold/experiments/sweep.hpp"

namespace seahold::experiments {

struct StudySpec {
  io::ScenarioRequest base;
  int runs = 100;  ///< 1..100000
  int jobs = 2;
  const std::atomic<bool>* stop = nullptr;
  bool resume = false;
};

/// Quantiles of one figure of merit over the runs that have it.
struct Distribution {
  std::string name;
  int count = 0;
  double q05 = 0, q50 = 0, q95 = 0, min = 0, max = 0;
};

struct StudyResult {
  SweepResult sweep;
  std::vector<std::pair<std::string, int>> status_counts;
  std::vector<Distribution> distributions;
  std::string markdown;
  std::string brief;
};

/// The q-quantile (0..1) of values by linear interpolation between order statistics (Hyndman
/// and Fan's type 7, numpy's default). Precondition: values is not empty.
double quantile(std::vector<double> values, double q);

/// Runs the study and writes results.csv, summary.json, sweep.json and study.md into out_dir.
/// Throws InputError for a bad scenario or run count; an interrupted study writes no study.md.
StudyResult runStudy(const StudySpec& spec, const std::filesystem::path& out_dir);

}  // namespace seahold::experiments
