// The chapter 7 loop through rendered images, the tracker and the rig (R6.4, T11-T13).
#include <gtest/gtest.h>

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
