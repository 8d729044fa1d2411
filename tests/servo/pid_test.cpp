#include "seahold/servo/pid.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "seahold/core/types.hpp"

namespace seahold::servo {
namespace {

PidOptions<2> unitOptions() {
  PidOptions<2> o;
  o.K_P << 1.0, 2.0;
  o.K_D << 0.5, 0.0;
  o.K_I << 2.0, 1.0;
  o.T_s = 0.2;
  return o;
}

TEST(Pid, DiscretisationOnAKnownSequence) {
  // A13: integral_k = sum e_j T_s, e_dot_k = (e_k - e_{k-1}) / T_s, e_dot_0 = 0.
  Pid2 pid(unitOptions());
  const double e[] = {1.0, 2.0, 4.0, 3.0};
  const double integral[] = {0.2, 0.6, 1.4, 2.0};
  const double e_dot[] = {0.0, 5.0, 10.0, -5.0};
  for (int k = 0; k < 4; ++k) {
    const PidOutput<2> out = pid.update(Vec2(e[k], -e[k]));
    EXPECT_NEAR(out.integral[0], integral[k], 1e-15);
    EXPECT_NEAR(out.integral[1], -integral[k], 1e-15);
    EXPECT_NEAR(out.e_dot[0], e_dot[k], 1e-13);
    EXPECT_NEAR(out.e_dot[1], -e_dot[k], 1e-13);
    EXPECT_NEAR(out.term[0], 1.0 * e[k] + 0.5 * e_dot[k] + 2.0 * integral[k], 1e-13);
    EXPECT_NEAR(out.term[1], -(2.0 * e[k] + 1.0 * integral[k]), 1e-13);
  }
}

TEST(Pid, SixDimensionalIsComponentwise) {
  PidOptions<6> o;
  o.K_P = Vec6::Constant(1.0);
  o.K_I = Vec6::LinSpaced(6, 0.0, 5.0);
  o.T_s = 0.5;
  Pid6 pid(o);
  pid.update(Vec6::Ones());
  const PidOutput<6> out = pid.update(Vec6::Ones());
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(out.term[i], 1.0 + i * 1.0, 1e-14);  // K_I_i * 2 * 0.5
  EXPECT_LT(out.e_dot.norm(), 1e-15);
}

TEST(Pid, MeasuredDerivativeIsUsedAsGiven) {
  Pid2 pid(unitOptions());
  const PidOutput<2> out = pid.update(Vec2(1.0, 0.0), Vec2(3.0, 7.0));
  EXPECT_EQ(out.e_dot, Vec2(3.0, 7.0));
  EXPECT_NEAR(out.term[0], 1.0 + 0.5 * 3.0 + 2.0 * 0.2, 1e-15);
}

TEST(Pid, ResetForgetsIntegralAndPreviousSample) {
  Pid2 pid(unitOptions());
  pid.update(Vec2(1.0, 1.0));
  pid.update(Vec2(5.0, 1.0));
  pid.reset();
  EXPECT_FALSE(pid.started());
  const PidOutput<2> out = pid.update(Vec2(2.0, 0.0));
  EXPECT_EQ(out.e_dot, Vec2::Zero());
  EXPECT_NEAR(out.integral[0], 0.4, 1e-15);
}

TEST(Pid, AntiWindupClampsTheIntegralOnlyWhenAsked) {
  PidOptions<2> o = unitOptions();
  Pid2 free(o);
  o.integral_limit = Vec2(0.5, 0.1);
  Pid2 clamped(o);
  PidOutput<2> a, b;
  for (int k = 0; k < 10; ++k) {
    a = free.update(Vec2(1.0, -1.0));
    b = clamped.update(Vec2(1.0, -1.0));
  }
  EXPECT_NEAR(a.integral[0], 2.0, 1e-14);
  EXPECT_NEAR(b.integral[0], 0.5, 1e-15);
  EXPECT_NEAR(b.integral[1], -0.1, 1e-15);
  // Unwinds at once when the error changes sign.
  b = clamped.update(Vec2(-1.0, 1.0));
  EXPECT_NEAR(b.integral[0], 0.3, 1e-15);
}

TEST(Pid, InvalidOptionsAreRefused) {
  PidOptions<2> o = unitOptions();
  EXPECT_FALSE(o.validate());
  o.T_s = 0.0;
  EXPECT_TRUE(o.validate());
  EXPECT_THROW(Pid2{o}, std::logic_error);
  o = unitOptions();
  o.K_P[1] = -1.0;
  EXPECT_TRUE(o.validate());
  o = unitOptions();
  o.integral_limit = Vec2(1.0, 0.0);
  EXPECT_TRUE(o.validate());
}

}  // namespace
}  // namespace seahold::servo
