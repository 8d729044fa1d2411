// The chapter 7 loop through rendered images, the tracker and the rig (R6.4, T11-T13).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "seahold/io/scenario.hpp"
#include "seahold/sim/run.hpp"

namespace seahold {
namespace {

sim::Outcome run(const std::string& preset, std::vector<std::string> sets = {}) {
  return sim::runScenario(io::loadScenario({.preset = preset, .sets = std::move(sets)}));
}

TEST(Chapter7, VisualServoingOnImagesHoldsStationForTheWeakestCurrent) {
  const sim::Outcome o = run("ch7-vs-1");
  EXPECT_EQ(o.status, sim::Status::Held) << o.stop_reason;
  EXPECT_LT(o.final_position_error_m.value().norm(), 0.05);
  EXPECT_LT(o.max_excursion_m, 0.3);
  EXPECT_GE(o.min_features, 4);
}

TEST(Chapter7, FailureCaseStopsCleanlyWhenFewerThanFourFeaturesRemain) {
  const sim::Outcome o = run("ch7-fail");
  EXPECT_EQ(o.status, sim::Status::Lost);
  EXPECT_LT(o.min_features, 4);
  EXPECT_NE(o.stop_reason.find("fewer than 4 features"), std::string::npos) << o.stop_reason;
  EXPECT_NE(o.stop_reason.find("left_image"), std::string::npos) << o.stop_reason;
}

TEST(Chapter7, FailureCaseLosesItsFeaturesOneAfterAnother) {
  // T13: the features leave the view gradually (as the thesis's did), not all in a few periods.
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("seahold-ch7-fail-{}", ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const sim::Outcome o = sim::runScenario(io::loadScenario({.preset = "ch7-fail"}), {.out_dir = dir});
  ASSERT_EQ(o.status, sim::Status::Lost) << o.stop_reason;
  std::ifstream in(dir / "timeseries.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) header.push_back(c);
  }
  const auto col = std::find(header.begin(), header.end(), "n_features") - header.begin();
  ASSERT_LT(col, static_cast<long>(header.size()));
  int prev = -1, losses = 0, largest_drop = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c;
    for (long k = 0; k <= col; ++k) std::getline(ss, c, ',');
    const int n = std::stoi(c);
    if (prev >= 0 && n < prev) ++losses, largest_drop = std::max(largest_drop, prev - n);
    prev = n;
  }
  std::filesystem::remove_all(dir);
  EXPECT_LT(prev, 4);
  EXPECT_GE(losses, 8);        // many separate losses ...
  EXPECT_LE(largest_drop, 3);  // ... none of more than 3 features in one period
}

TEST(Chapter7, VisualRunResidualIsTheSwayIntegralStillConverging) {
  // T12: ideal points 1.1 m below (the gravel's depth) leave ch7-vs-1's sway residual at 300 s; with
  // Ki_y = 0.01 (integral time Kp_y / Ki_y = 200 s) it is gone after a few time constants.
  const std::string points =
      "target.points=[[0.1,0.1,1.1],[0.1,-0.1,1.1],[-0.1,-0.1,1.1],[-0.1,0.1,1.1],[0.05,0.02,1.1]]";
  const sim::Outcome at300 = run("ch7-vs-1", {"sensor=points", points, "duration=300"});
  const sim::Outcome at1500 = run("ch7-vs-1", {"sensor=points", points, "duration=1500"});
  ASSERT_EQ(at300.status, sim::Status::Held) << at300.stop_reason;
  ASSERT_EQ(at1500.status, sim::Status::Held) << at1500.stop_reason;
  EXPECT_GT(std::abs(at300.final_position_error_m->y()), 0.02);
  EXPECT_LT(std::abs(at1500.final_position_error_m->y()), 0.001);
}

TEST(Chapter7, GroundTruthPidNeedsMoreSwayThrustThanTheModelHas) {
  // A5: 374 N of sway drag at v_c = -0.5 m/s against a3 = 250 N of saturated thrust.
  const sim::Outcome saturated = run("ch7-gt-pid");
  EXPECT_EQ(saturated.status, sim::Status::Lost);
  const sim::Outcome free = run("ch7-gt-pid-unsaturated");
  EXPECT_EQ(free.status, sim::Status::Held) << free.stop_reason;
  EXPECT_LT(free.final_position_error_m.value().norm(), 0.1);
}

}  // namespace
}  // namespace seahold
