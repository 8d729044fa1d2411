#include "seahold/sim/outcome.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seahold::sim {
namespace {

Trajectory synthetic(double duration, auto position) {
  Trajectory tr;
  tr.min_features = 5;
  for (double t = 0; t <= duration + 1e-9; t += 0.2) {
    Vec6 eta = Vec6::Zero();
    eta.head<3>() = position(t);
    tr.add(t, eta);
  }
  return tr;
}

TEST(Outcome, ConvergedRunIsHeldAndSettles) {
  const auto tr = synthetic(600, [](double t) { return Vec3(0.2 * std::exp(-t / 20), 0, 0); });
  const Outcome o = assessOutcome(tr, Vec6::Zero(), std::nullopt, {});
  EXPECT_EQ(o.status, Status::Held);
  EXPECT_TRUE(o.on_station);
  ASSERT_TRUE(o.settling_time_s);
  EXPECT_NEAR(*o.settling_time_s, 20 * std::log(0.2 / 0.01), 0.3);  // 0.2 e^{-t/20} = 1 cm
  EXPECT_NEAR(o.max_excursion_m, 0.2, 1e-12);
}

TEST(Outcome, LimitCycleIsAllowedAndMeasured) {
  const auto tr = synthetic(600, [](double t) { return Vec3(0.004 * std::sin(t), 0.05, 0); });
  const Outcome o = assessOutcome(tr, Vec6::Zero(), std::nullopt, {});
  EXPECT_EQ(o.status, Status::Held);
  EXPECT_NEAR(o.limit_cycle_m, 0.008, 2 * 0.004 * (1 - std::cos(0.1)));  // samples 0.2 s apart miss each peak by <= 0.1 rad
  EXPECT_NEAR(o.final_position_error_m.y(), 0.05, 1e-12);
  EXPECT_FALSE(o.on_station);  // 5 cm residual
}

TEST(Outcome, SlowDriftIsNotHeld) {
  const auto tr = synthetic(600, [](double t) { return Vec3(0.002 * t / 1.0 * 1e-0, 0, 0); });  // 2 mm/s
  const Outcome o = assessOutcome(tr, Vec6::Zero(), std::nullopt, {});
  EXPECT_EQ(o.status, Status::Lost);
  EXPECT_NEAR(o.drift_mps, 0.002, 1e-9);
  EXPECT_FALSE(o.settling_time_s);
}

TEST(Outcome, NonFiniteStateIsDiverged) {
  auto tr = synthetic(200, [](double) { return Vec3::Zero(); });
  tr.position.back() = Vec3(NAN, 0, 0);
  const Outcome o = assessOutcome(tr, Vec6::Zero(), std::nullopt, {});
  EXPECT_EQ(o.status, Status::Diverged);
  EXPECT_TRUE(o.final_position_error_m.allFinite());
}

TEST(Outcome, StopEventDecidesTheStatus) {
  const auto tr = synthetic(50, [](double t) { return Vec3(0.05 * t, 0, 0); });
  const Outcome o = assessOutcome(tr, Vec6::Zero(), StopEvent{Status::Lost, "beyond the hold radius"}, {});
  EXPECT_EQ(o.status, Status::Lost);
  EXPECT_EQ(o.stop_reason, "beyond the hold radius");
  EXPECT_FALSE(o.on_station);
  EXPECT_NE(summaryJson(o, "x").find("\"status\": \"lost\""), std::string::npos);
}

}  // namespace
}  // namespace seahold::sim
