#include "seahold/experiments/sweep.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace seahold::experiments
