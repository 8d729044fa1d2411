#include "seahold/rig/stepper_axis.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace seahold::rig {
namespace {

constexpr double kDt = 2.5e-4;

void run(StepperAxis& a, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / kDt));
  for (int k = 0; k < n; ++k) a.advance(kDt);
}

TEST(StepperAxis, JogSpeedAndAccelerationLimitsAreRespected) {
  const AxisParams p = test::portal().x;
  StepperAxis a(p, 0.05, 1);
  a.jog(10.0);  // beyond max_speed: clamped
  EXPECT_DOUBLE_EQ(a.state().jog_speed_mps, p.max_speed_mps);
  double t = 0.0;
  for (int k = 0; k < 8000; ++k) {
    a.advance(kDt);
    t += kDt;
    const auto& s = a.state();
    ASSERT_LE(std::abs(s.v_ref_mps), p.max_speed_mps + 1e-12);
    ASSERT_LE(std::abs(s.a_ref_mps2), p.acceleration_mps2 + 1e-9);
    // Closed form of the ramp: v = min(a t, v_max).
    ASSERT_NEAR(s.v_ref_mps, std::min(p.acceleration_mps2 * t, p.max_speed_mps), 1e-9);
  }
  // Reversal: decelerate to zero at the deceleration rate, then accelerate the other way.
  a.jog(-0.5);
  double v_prev = a.state().v_ref_mps;
  bool crossed = false;
  for (int k = 0; k < 20000; ++k) {
    a.advance(kDt);
    const double v = a.state().v_ref_mps;
    const double rate = std::abs(v - v_prev) / kDt;
    ASSERT_LE(rate, (v_prev > 0.0 ? p.deceleration_mps2 : p.acceleration_mps2) + 1e-9);
    if (v < 0.0) crossed = true;
    v_prev = v;
  }
  EXPECT_TRUE(crossed);
  EXPECT_NEAR(a.state().v_ref_mps, -0.5, 1e-12);
  // The carriage has settled on the jog speed.
  EXPECT_NEAR(a.state().true_velocity_mps, -0.5, 1e-3);
}

TEST(StepperAxis, EncoderQuantisesTheCarriagePosition) {
  const AxisParams p = test::portal().y;
  const double q = p.encoderResolution();
  EXPECT_DOUBLE_EQ(q, 0.1 / 2000);  // 500 lines, two channels in quadrature, 100 mm/rev
  StepperAxis a(p, 1.0, 2);
  a.jog(0.123);
  for (int k = 0; k < 8000; ++k) {
    a.advance(kDt);
    const auto& s = a.state();
    const double counts = s.measured_m / q;
    ASSERT_NEAR(counts, std::round(counts), 1e-6);
    ASSERT_EQ(static_cast<double>(s.encoder_counts) * q, s.measured_m);
    ASSERT_LE(s.measured_m, s.true_position_m + 1e-12);
    ASSERT_GT(s.measured_m, s.true_position_m - q - 1e-12);
  }
}

TEST(StepperAxis, StrokeEndStopsTheAxisAndIsReported) {
  const AxisParams p = test::portal().x;
  StepperAxis a(p, p.stroke_m - 0.05, 3);
  a.jog(0.3);
  run(a, 2.0);
  EXPECT_TRUE(a.state().at_upper_limit);
  EXPECT_FALSE(a.state().at_lower_limit);
  EXPECT_DOUBLE_EQ(a.state().true_position_m, p.stroke_m);
  EXPECT_EQ(a.state().true_velocity_mps, 0.0);
  EXPECT_EQ(a.state().v_ref_mps, 0.0);
  a.jog(0.3);  // further into the limit: refused
  run(a, 0.5);
  EXPECT_DOUBLE_EQ(a.state().true_position_m, p.stroke_m);
  a.jog(-0.1);  // away from it: allowed
  run(a, 1.0);
  EXPECT_FALSE(a.state().at_upper_limit);
  EXPECT_LT(a.state().true_position_m, p.stroke_m - 0.05);
  // The lower end likewise.
  StepperAxis b(p, 0.02, 3);
  b.jog(-0.2);
  run(b, 1.0);
  EXPECT_TRUE(b.state().at_lower_limit);
  EXPECT_DOUBLE_EQ(b.state().true_position_m, 0.0);
}

TEST(StepperAxis, MissedStepsStayWithinEight) {
  AxisParams p = test::portal().x;
  p.miss_probability = 0.02;  // far more than the rig's, to saturate the bound
  StepperAxis a(p, 1.5, 4);
  int max_abs = 0;
  for (int cycle = 0; cycle < 20; ++cycle) {
    a.jog(cycle % 2 == 0 ? 0.4 : -0.4);
    for (int k = 0; k < 4000; ++k) {
      a.advance(kDt);
      max_abs = std::max(max_abs, std::abs(a.state().missed_steps));
      ASSERT_LE(std::abs(a.state().missed_steps), p.max_missed_steps);
    }
  }
  EXPECT_GT(max_abs, 0);
  // At rest the carriage sits where the steps put it, less the missed ones: the step counter's
  // position is off by missed * step (the 0.8 mm accuracy of table 3.1), within slack and encoder.
  a.jog(0.0);
  run(a, 8.0);
  const auto& s = a.state();
  const double reported = s.steps_issued * p.step_m;
  EXPECT_LE(std::abs(reported - s.true_position_m), p.max_missed_steps * p.step_m + 0.5 * p.slack_m + p.step_m);
  EXPECT_NEAR(reported - s.true_position_m, s.missed_steps * p.step_m, 0.5 * p.slack_m + p.step_m);
}

TEST(StepperAxis, ContouringModeStopsAtTheTarget) {
  const AxisParams p = test::portal().y;
  StepperAxis a(p, 0.5, 5);
  const double target = 1.2345;
  a.moveTo(target);
  bool reached = false;
  for (int k = 0; k < 40000 && !reached; ++k) {
    a.advance(kDt);
    ASSERT_LE(a.state().p_ref_m, target + 1e-12);  // the profile never passes the target
    ASSERT_LE(std::abs(a.state().v_ref_mps), p.max_speed_mps + 1e-12);
    reached = a.state().in_position;
  }
  ASSERT_TRUE(reached);
  EXPECT_EQ(a.state().v_ref_mps, 0.0);
  EXPECT_DOUBLE_EQ(a.state().p_ref_m, target);
  run(a, 2.0);  // it stays stopped
  EXPECT_EQ(a.state().v_ref_mps, 0.0);
  EXPECT_NEAR(a.state().true_velocity_mps, 0.0, 1e-4);
  EXPECT_NEAR(a.state().measured_m, target, p.encoderResolution() + 0.5 * p.slack_m + p.step_m);
}

}  // namespace
}  // namespace seahold::rig
