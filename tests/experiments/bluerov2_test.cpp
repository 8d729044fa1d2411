#include "seahold/experiments/bluerov2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace seahold::experiments {
namespace {

// The quick report: the capacity table and both vehicles at each current level. The BlueROV2
// holds in surge flows below the speed where the Munk moment overcomes its pitch stiffness with
// the law's K_P (vehicle/fossen_capacity.hpp) and is not held well above it, nor beyond its
// capacity, where the drag exceeds its thrust; with the attitude hold it holds well above it.
TEST(Bluerov2Report, QuickReportHoldsBelowThePitchDivergenceAndNotAbove) {
  const auto dir = std::filesystem::temp_directory_path() / "seahold-bluerov2-report";
  std::filesystem::create_directories(dir);
  const Bluerov2Report r = reproduceBluerov2({.out_dir = dir, .quick = true});
  EXPECT_EQ(r.capacity.size(), 6u);
  EXPECT_GT(r.pitch_divergence_with_law_mps, r.pitch_divergence_mps);
  ASSERT_EQ(r.points.size(), 15u);
  for (const Bluerov2Run& run : r.points) {
    if (run.preset == "bluerov2-points") {
      if (run.current_mps < r.pitch_divergence_with_law_mps) {
        EXPECT_EQ(run.outcome.status, sim::Status::Held) << run.current_mps;
      }
      if (run.current_mps > 1.2 * r.pitch_divergence_with_law_mps || run.capacity_fraction > 1.0) {
        EXPECT_NE(run.outcome.status, sim::Status::Held) << run.current_mps;
      }
    }
    // With the 50 Hz attitude hold the pitch holds: held at every level below the capacity,
    // not beyond it.
    if (run.preset == "bluerov2-points-attitude-hold") {
      EXPECT_EQ(run.outcome.status == sim::Status::Held, run.capacity_fraction < 1.0) << run.current_mps;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "reproduction-bluerov2.md"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seahold::experiments
