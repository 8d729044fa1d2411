#pragma once
// Chapter 6 reproduced (SPEC R6.3, targets T6-T10): the 176-run current sweep, runs 1-3, the
// slow PID, the target slope and the tracking noise studies, each beside the thesis's figure.
// Writes <out>/runs/<preset>/ (run folders for the figures), <out>/sweep-ch6/results.csv and
// the chapter 6 section of <out>/reproduction.md.
#include <atomic>
#include <filesystem>
#include <string>

namespace seahold::experiments {

struct Ch6Options {
  std::filesystem::path out_dir = "docs";
  int jobs = 2;
  bool quick = false;  ///< coarse grids and short runs: a smoke test of the pipeline
  const std::atomic<bool>* stop = nullptr;
};

struct Ch6Report {
  std::string markdown;  ///< the chapter 6 section
  std::string brief;     ///< a few lines for the terminal
};

Ch6Report reproduceCh6(const Ch6Options& options);

}  // namespace seahold::experiments
