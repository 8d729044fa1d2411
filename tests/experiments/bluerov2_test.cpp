#include "seahold/experiments/bluerov2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace seahold::experiments {
namespace {

// The quick report: the capacity table and both vehicles at each current level; the BlueROV2
// holds within its capacity and is not held beyond it, where the drag exceeds its thrust.
TEST(Bluerov2Report, QuickReportHoldsWithinCapacityAndNotBeyond) {
  const auto dir = std::filesystem::temp_directory_path() / "seahold-bluerov2-report";
  std::filesystem::create_directories(dir);
  const Bluerov2Report r = reproduceBluerov2({.out_dir = dir, .quick = true});
  EXPECT_EQ(r.capacity.size(), 6u);
  ASSERT_EQ(r.points.size(), 10u);
  for (const Bluerov2Run& run : r.points) {
    if (run.vehicle != "BlueROV2 Heavy") continue;
    if (run.capacity_fraction <= 0.5) EXPECT_EQ(run.outcome.status, sim::Status::Held) << run.current_mps;
    if (run.capacity_fraction > 1.0) EXPECT_NE(run.outcome.status, sim::Status::Held) << run.current_mps;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "reproduction-bluerov2.md"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seahold::experiments
