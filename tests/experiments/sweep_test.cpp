#include "seahold/experiments/sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "seahold/core/error.hpp"

namespace seahold::experiments {
namespace {

TEST(Sweep, GridAxisIncludesItsStop) {
  const GridAxis a = parseGridAxis("current.0=0:-1.0:-0.1");
  EXPECT_EQ(a.key, "current.0");
  ASSERT_EQ(a.values.size(), 11u);
  EXPECT_NEAR(a.values.back(), -1.0, 1e-12);
  EXPECT_EQ(parseGridAxis("noise.sigma_pix=0,2.5,5").values.size(), 3u);
}

TEST(Sweep, MalformedAxesAreRefused) {
  EXPECT_THROW(parseGridAxis("current.0"), InputError);
  EXPECT_THROW(parseGridAxis("current.0=0:1:-0.1"), InputError);  // step away from stop
  EXPECT_THROW(parseGridAxis("current.0=0:1:0"), InputError);
  EXPECT_THROW(parseGridAxis("current.0=a:b:c"), InputError);
  EXPECT_THROW(parseGridAxis("current.0=0:1e9:1e-3"), InputError);
}

TEST(Sweep, TotalGridSizeIsCapped) {
  // 1001 values per axis are allowed; 1001 x 1001 points are not.
  const GridAxis a = parseGridAxis("current.0=0:-1:-0.001");
  const GridAxis b = parseGridAxis("current.1=0:-1:-0.001");
  ASSERT_EQ(a.values.size(), 1001u);
  EXPECT_THROW(gridPoints({a, b}), InputError);
  EXPECT_EQ(gridPoints({a, {"x", std::vector<double>(99, 0.0)}}).size(), 1001u * 99u);
}

TEST(Sweep, CartesianProductFirstAxisSlowest) {
  const auto pts = gridPoints({{"a", {1, 2}}, {"b", {10, 20, 30}}});
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_EQ(pts[1], (std::vector<double>{1, 20}));
  EXPECT_EQ(pts[3], (std::vector<double>{2, 10}));
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfThreads) {
  SweepSpec spec;
  spec.base.preset = "ch6-run1";
  spec.base.sets = {"duration=40"};
  spec.axes = {parseGridAxis("current.0=0:-0.6:-0.3"), parseGridAxis("noise.sigma_pix=0,3")};
  spec.jobs = 1;
  const auto one = runSweep(spec, {});
  spec.jobs = 2;
  const auto two = runSweep(spec, {});
  ASSERT_EQ(one.runs.size(), 6u);
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].outcome.final_position_error_m, two.runs[i].outcome.final_position_error_m);
    EXPECT_EQ(one.runs[i].outcome.max_excursion_m, two.runs[i].outcome.max_excursion_m);
  }
}

TEST(Sweep, InvalidVariantIsRefusedBeforeAnyRun) {
  SweepSpec spec;
  spec.base.preset = "ch6-run1";
  spec.axes = {parseGridAxis("control.Ts=0.2,-0.1")};
  EXPECT_THROW(runSweep(spec, {}), InputError);
}

std::size_t lineCount(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

TEST(Sweep, RowsAppearAsRunsFinishAndAnInterruptedSweepKeepsTheCompleteResults) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("seahold-sweep-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  SweepSpec spec;
  spec.base.preset = "ch6-run1";
  spec.base.sets = {"duration=3000"};
  spec.axes = {parseGridAxis("current.0=0:-0.5:-0.1")};
  spec.jobs = 1;
  const auto complete = runSweep(spec, out);
  ASSERT_FALSE(complete.interrupted);
  ASSERT_EQ(lineCount(out / "results.csv"), 7u);
  EXPECT_FALSE(fs::exists(out / "results.partial.csv"));
  const auto mtime = fs::last_write_time(out / "results.csv");

  // The same folder, a longer sweep, stopped once two of its rows are in results.partial.csv.
  std::atomic<bool> stop{false}, done{false};
  spec.base.sets = {"duration=6000"};
  spec.stop = &stop;
  std::thread watcher([&] {
    while (!done && !(fs::exists(out / "results.partial.csv") && lineCount(out / "results.partial.csv") >= 3))
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    stop = true;
  });
  const auto cut = runSweep(spec, out);
  done = true;
  watcher.join();
  EXPECT_TRUE(cut.interrupted);
  EXPECT_EQ(fs::last_write_time(out / "results.csv"), mtime) << "an interrupted sweep replaced results.csv";
  EXPECT_EQ(lineCount(out / "results.csv"), 7u);
  EXPECT_GE(lineCount(out / "results.partial.csv"), 3u) << "the finished runs' rows are kept";

  // Resuming the first sweep in the folder that now belongs to the second is refused.
  spec.base.sets = {"duration=3000"};
  spec.resume = true;
  stop = false;
  EXPECT_THROW(runSweep(spec, out), InputError);
  fs::remove_all(out);
}

}  // namespace
}  // namespace seahold::experiments
