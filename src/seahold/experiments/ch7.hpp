#pragma once
// Chapter 7 reproduced (SPEC R6.4, targets T11-T13): the ground-truth PID on the surge/sway
// model with and without thruster saturation (A5), the 2-D centre-of-gravity visual servoing
// on the emulated rig over rendered gravel for the four currents, and the failure case.
// Writes <out>/runs/ch7-*/ and <out>/reproduction-ch7.md.
#include <atomic>
#include <filesystem>
#include <string>

namespace seahold::experiments {

struct Ch7Options {
  std::filesystem::path out_dir = "docs";
  int jobs = 2;
  bool quick = false;  ///< 60 s runs: a smoke test of the pipeline
  const std::atomic<bool>* stop = nullptr;
};

struct Ch7Report {
  std::string markdown;
  std::string brief;
};

Ch7Report reproduceCh7(const Ch7Options& options);

}  // namespace seahold::experiments
