#include "seahold/sim/hold_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace seahold::sim {
namespace {

ControlOutput demand(double u) {
  ControlOutput o;
  o.demand = Vec4(u, -u, 0.5 * u, 0.0);
  o.e[0] = u;
  o.integral[1] = 2 * u;
  return o;
}

TEST(HoldPolicy, ZeroThrustBeforeTheFirstFreshPeriod) {
  const HoldPolicy h(0.2);
  EXPECT_EQ(h.held().demand, Vec4::Zero());
}

TEST(HoldPolicy, TheHeldDemandIsTheFirstOrderLowPassOfTheFreshOnes) {
  // d_0 = u_0 = 0, then a unit step: d_k = 1 - (1 - a)^k with a = 1 - exp(-T_s / 5 s), so
  // after 5 s (25 periods of 0.2 s) d = 1 - exp(-1).
  HoldPolicy h(0.2);
  h.fresh(demand(0.0));
  for (int k = 0; k < 25; ++k) h.fresh(demand(1.0));
  EXPECT_NEAR(h.held().demand[0], 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(h.held().demand[1], -(1.0 - std::exp(-1.0)), 1e-12);
  // The task function and integral recorded are the last fresh ones, not filtered.
  EXPECT_EQ(h.held().e[0], 1.0);
  EXPECT_EQ(h.held().integral[1], 2.0);
}

TEST(HoldPolicy, TheFirstFreshDemandIsHeldAsIs) {
  HoldPolicy h(0.2);
  h.fresh(demand(0.7));
  EXPECT_EQ(h.held().demand, demand(0.7).demand);
}

TEST(HoldPolicy, AnAlternatingLimitCycleIsHeldNearItsMean) {
  // A command swinging +-1 about 0.3 every period: the held demand stays within the swing's
  // attenuation a / (2 - a) of the mean.
  HoldPolicy h(0.2);
  for (int k = 0; k < 2000; ++k) h.fresh(demand(0.3 + (k % 2 ? 1.0 : -1.0)));
  const double a = 1.0 - std::exp(-0.2 / 5.0);
  EXPECT_NEAR(h.held().demand[0], 0.3, a / (2 - a) + 1e-9);
  EXPECT_THROW(HoldPolicy(0.0), std::logic_error);
}

}  // namespace
}  // namespace seahold::sim
