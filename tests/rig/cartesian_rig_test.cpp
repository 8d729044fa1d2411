#include "seahold/rig/cartesian_rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace seahold::rig {
namespace {

// A rig built in code (not from a rig file): strokes 2 m, no slack, no missed steps, so the
// profile and the carriage have closed forms.
RigParams testRig() {
  RigParams p;
  for (AxisParams* a : {&p.x, &p.y, &p.z}) {
    a->stroke_m = 2.0;
    a->step_m = 1e-4;
    a->max_speed_mps = 0.5;
    a->acceleration_mps2 = 1.0;
    a->deceleration_mps2 = 2.0;
    a->natural_frequency_radps = 60.0;
    a->damping_ratio = 0.7;
    a->slack_m = 0.0;
  }
  p.x.name = "X";
  p.y.name = "Y";
  p.z.name = "Z";
  p.physics_step_s = 2.5e-4;
  p.emulation.start_R = Vec3(1.0, 1.0, 0.5);
  return p;
}

void runFor(CartesianRig& rig, double seconds, double dt = 0.01) {
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < n; ++k) rig.advance(dt);
}

// Profile position after jogging from rest for t at speed v (|v| <= v_max), acceleration a:
// v^2 / (2a) + v (t - v / a) once the ramp is over.
double jogDistance(double v, double a, double t) {
  const double t_ramp = std::abs(v) / a;
  return std::copysign(v * v / (2 * a), v) + v * (t - t_ramp);
}

TEST(CartesianRig, StartsAtRestAtTheStartPointWithTheEncoderBelowIt) {
  const RigParams p = testRig();
  const CartesianRig rig(p);
  const double q = p.x.encoderResolution();  // 0.1 m / 2000 counts = 50 um
  EXPECT_DOUBLE_EQ(q, 5e-5);
  const RigState start = rig.state();
  for (int i = 0; i < 3; ++i) {
    const AxisState& s = start.axes[i];
    EXPECT_EQ(s.true_position_m, p.emulation.start_R[i]);
    EXPECT_EQ(s.true_velocity_mps, 0.0);
    EXPECT_EQ(s.measured_m, std::floor(p.emulation.start_R[i] / q + 1e-9) * q);
  }
  EXPECT_FALSE(rig.state().anyLimit());
  EXPECT_EQ(rig.time(), 0.0);
}

TEST(CartesianRig, JogFollowsTheTrapezoidalProfileOnEachAxisIndependently) {
  const RigParams p = testRig();
  CartesianRig rig(p);
  rig.jog(Vec3(3.0, -0.2, 0.0));  // X beyond the limit: clamped to 0.5 m/s
  runFor(rig, 2.0);
  const RigState s = rig.state();
  EXPECT_NEAR(s.time_s, 2.0, 1e-12);
  EXPECT_EQ(s.axes[0].jog_speed_mps, 0.5);
  EXPECT_EQ(s.axes[0].v_ref_mps, 0.5);
  EXPECT_NEAR(s.axes[1].v_ref_mps, -0.2, 1e-12);
  // The ramp ends on a physics step (0.5 s, 0.2 s), so the trapezoidal integration of the
  // piecewise-linear speed is exact to rounding.
  EXPECT_NEAR(s.axes[0].p_ref_m - 1.0, jogDistance(0.5, 1.0, 2.0), 1e-9);
  EXPECT_NEAR(s.axes[1].p_ref_m - 1.0, jogDistance(-0.2, 1.0, 2.0), 1e-9);
  // At constant speed the coupling error obeys e'' + 2 zeta w e' + w^2 e = 0, driven by the
  // step field: x_s = whole steps of p_ref (|x_s - p_ref| <= step / 2), its velocity a train of
  // step / h pulses, and the semi-implicit update lags one sub-step. So the carriage is within
  // one step plus one sub-step of travel of the profile, and each pulse kicks its velocity by at
  // most 2 zeta w step (the damping term times h).
  for (int i = 0; i < 2; ++i) {
    const double v = std::abs(s.axes[i].v_ref_mps);
    EXPECT_NEAR(s.axes[i].true_position_m, s.axes[i].p_ref_m, p.x.step_m + v * p.physics_step_s) << i;
    EXPECT_NEAR(s.axes[i].true_velocity_mps, s.axes[i].v_ref_mps, 2 * 0.7 * 60.0 * p.x.step_m) << i;
  }
  // Z was not jogged: it has not moved at all.
  EXPECT_EQ(s.axes[2].true_position_m, 0.5);
  EXPECT_EQ(s.axes[2].true_velocity_mps, 0.0);
  // The encoder reads the carriage to within one count below it.
  const Vec3 measured = rig.measuredPosition_R(), truth = s.true_R();
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(measured[i], truth[i] + 1e-12);
    EXPECT_GT(measured[i], truth[i] - p.x.encoderResolution() - 1e-12);
  }
}

TEST(CartesianRig, AdvanceSplitsAPeriodIntoEqualSubStepsAndKeepsExactTime) {
  const RigParams p = testRig();
  CartesianRig one(p), many(p);
  one.jog(Axis::X, 0.4);
  many.jog(Axis::X, 0.4);
  one.advance(0.2);                               // 800 sub-steps of 0.25 ms
  for (int k = 0; k < 800; ++k) many.advance(2.5e-4);
  EXPECT_NEAR(one.axis(Axis::X).p_ref_m, many.axis(Axis::X).p_ref_m, 1e-12);
  EXPECT_NEAR(one.axis(Axis::X).true_position_m, many.axis(Axis::X).true_position_m, 1e-12);
  // A period that is not a whole number of physics steps: 0.0101 s = 41 sub-steps of 0.246 ms;
  // still in the ramp, v_ref = a t exactly whatever the sub-steps.
  CartesianRig odd(p);
  odd.jog(Axis::Y, 0.4);
  odd.advance(0.0101);
  EXPECT_DOUBLE_EQ(odd.time(), 0.0101);
  EXPECT_NEAR(odd.axis(Axis::Y).v_ref_mps, 1.0 * 0.0101, 1e-15);
  EXPECT_NEAR(odd.axis(Axis::Y).p_ref_m - 1.0, 0.5 * 1.0 * 0.0101 * 0.0101, 1e-15);
}

TEST(CartesianRig, MoveToStopsOnEachTargetInTheTrapezoidalTime) {
  // Long moves cruise at v_max: t = D / v_max + v_max / (2 a) + v_max / (2 d); a short one is a
  // triangle with peak v = sqrt(2 D a d / (a + d)), t = v / a + v / d.
  const RigParams p = testRig();
  CartesianRig rig(p);
  const Vec3 target(1.8, 0.4, 0.55);  // D = 0.8, 0.6 (cruise) and 0.05 (triangle)
  rig.moveTo(target);
  Vec3 arrival = Vec3::Constant(-1.0);
  const double dt = 1e-3;
  for (int k = 0; k < 4000; ++k) {
    rig.advance(dt);
    for (int i = 0; i < 3; ++i)
      if (arrival[i] < 0 && rig.state().axes[i].in_position) arrival[i] = rig.time();
  }
  const double a = 1.0, d = 2.0, vm = 0.5;
  const auto cruise = [&](double D) { return D / vm + vm / (2 * a) + vm / (2 * d); };
  const double v_peak = std::sqrt(2 * 0.05 * a * d / (a + d));
  const Vec3 expected(cruise(0.8), cruise(0.6), v_peak / a + v_peak / d);
  const RigState end = rig.state();
  for (int i = 0; i < 3; ++i) {
    const AxisState& s = end.axes[i];
    ASSERT_TRUE(s.in_position) << i;
    EXPECT_EQ(s.p_ref_m, target[i]);
    EXPECT_EQ(s.v_ref_mps, 0.0);
    EXPECT_NEAR(s.true_position_m, target[i], p.x.step_m) << i;  // step quantisation only
    // The profile stops on the target from the braking speed sqrt(2 d e) of its last sub-step,
    // e ~ one sub-step's travel: it arrives early by up to sqrt(2 h / d) (measured 0.68 of it,
    // scaling with sqrt(h)), seen at the end of a 1 ms period.
    const double early = std::sqrt(2 * p.physics_step_s / d);
    EXPECT_LE(arrival[i], expected[i] + dt) << i;
    EXPECT_GE(arrival[i], expected[i] - early) << i;
  }
}

TEST(CartesianRig, AnEndLimitStopsOnlyItsAxis) {
  const RigParams p = testRig();
  CartesianRig rig(p);
  rig.jog(Vec3(0.5, 0.1, -0.3));
  runFor(rig, 4.0);  // X reaches 2 m after ~2.5 s, Z reaches 0 after ~1.8 s
  const RigState s = rig.state();
  EXPECT_TRUE(s.anyLimit());
  EXPECT_TRUE(s.axes[0].at_upper_limit);
  EXPECT_EQ(s.axes[0].true_position_m, p.x.stroke_m);
  EXPECT_EQ(s.axes[0].true_velocity_mps, 0.0);
  EXPECT_TRUE(s.axes[2].at_lower_limit);
  EXPECT_EQ(s.axes[2].true_position_m, 0.0);
  EXPECT_FALSE(s.axes[1].at_lower_limit || s.axes[1].at_upper_limit);
  EXPECT_NEAR(s.axes[1].p_ref_m - 1.0, jogDistance(0.1, 1.0, 4.0), 1e-9);  // Y unaffected
}

TEST(CartesianRig, ResetHomesEveryAxisAtRest) {
  const RigParams p = testRig();
  CartesianRig rig(p);
  rig.jog(Vec3(0.3, -0.3, 0.3));
  runFor(rig, 1.0);
  rig.reset(Vec3(0.25, 1.5, 0.0));
  const RigState s = rig.state();
  EXPECT_EQ(s.true_R(), Vec3(0.25, 1.5, 0.0));
  EXPECT_EQ(s.trueVelocity_R(), Vec3::Zero());
  EXPECT_TRUE(s.axes[2].at_lower_limit);  // homed onto the lower switch
  runFor(rig, 0.5);                       // and stays there
  EXPECT_EQ(rig.state().true_R(), Vec3(0.25, 1.5, 0.0));
}

TEST(CartesianRig, MissedStepsAreReproducibleFromTheSeed) {
  RigParams p = testRig();
  p.x.miss_probability = 1e-3;  // ~1 of the 1250 steps of each 0.5 s ramp: far from the bound of 8
  auto missed = [&](std::uint64_t seed) {
    CartesianRig rig(p, seed);
    std::vector<int> history;
    for (int cycle = 0; cycle < 6; ++cycle) {
      rig.jog(Axis::X, cycle % 2 ? -0.5 : 0.5);
      runFor(rig, 0.6);
      history.push_back(rig.axis(Axis::X).missed_steps);
    }
    return history;
  };
  EXPECT_EQ(missed(3), missed(3));
  int differ = 0;
  for (std::uint64_t seed = 4; seed < 12; ++seed) differ += missed(seed) != missed(3);
  EXPECT_GT(differ, 0);
}

TEST(CartesianRig, ContractViolationsThrow) {
  RigParams bad = testRig();
  bad.y.stroke_m = -1.0;
  EXPECT_THROW(CartesianRig{bad}, std::logic_error);
  CartesianRig rig(testRig());
  EXPECT_THROW(rig.advance(0.0), std::logic_error);
  EXPECT_THROW(rig.advance(std::nan("")), std::logic_error);
  EXPECT_THROW(rig.reset(Vec3(0, 3.0, 0)), std::logic_error);  // outside the Y stroke
}

}  // namespace
}  // namespace seahold::rig
