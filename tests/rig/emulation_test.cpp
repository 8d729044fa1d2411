#include "seahold/rig/emulation.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace seahold::rig {
namespace {

// Steady state of M11 u_dot = B11 u (|u| + D_u) + a1 beta + a2 |beta| at u: the beta that holds it.
double surgeHold(double u) { return 350.0 * u * (u + 0.6) / 700.0; }
double swayHold(double v) { return 680.0 * v * (v + 0.6) / 250.0; }

struct LoopRun {
  Vec2 max_abs_error = Vec2::Zero();  ///< over the last 5 s
  Vec2 mean_velocity_error = Vec2::Zero();  ///< encoder velocity over the last 5 s
  double final_abs_error_x = 0.0;
};

LoopRun constantVelocity(double K_ix, double K_iy) {
  const auto model = test::reducedAngus();
  RigParams p = test::portal();
  p.x.miss_probability = 0.0;
  p.y.miss_probability = 0.0;
  p.emulation.K_ix = K_ix;
  p.emulation.K_iy = K_iy;
  p.emulation.start_R = Vec3(0.3, 0.3, 0.15);
  const double u = 0.2, v = 0.1;
  vehicle::VehicleState s0;
  s0.nu[0] = u;
  s0.nu[1] = v;
  RigEmulation emu(model, p, 7, s0);
  const Vec4 U(surgeHold(u), surgeHold(u), swayHold(v), 0.0);
  LoopRun r;
  Vec2 robot_at_5s = Vec2::Zero();
  for (int k = 0; k < 50; ++k) {
    EXPECT_TRUE(emu.period(U, Vec3::Zero()).ok());
    const Vec2 e = emu.robotPosition() - emu.model().eta.head<2>();
    if (k == 24) robot_at_5s = emu.robotPosition();
    if (k >= 25) r.max_abs_error = r.max_abs_error.cwiseMax(e.cwiseAbs());
    r.final_abs_error_x = std::abs(e.x());
  }
  r.mean_velocity_error = (emu.robotPosition() - robot_at_5s) / 5.0 - Vec2(u, v);
  EXPECT_NEAR(emu.model().nu[0], u, 1e-9);  // the demand really is constant
  EXPECT_NEAR(emu.model().nu[1], v, 1e-9);
  return r;
}

TEST(RigEmulation, PiLoopConvergesOnAConstantVelocityDemand) {
  const RigParams p = test::portal();
  const LoopRun r = constantVelocity(1.0, 10.0);
  // The start-up lag has decayed (exp(-K t)); what is left is the carriage working through its
  // slack, a limit cycle of about the slack's width, plus step and encoder quantisation.
  const Vec2 bound(p.x.slack_m + 2 * p.x.step_m, p.y.slack_m + 2 * p.y.step_m);
  EXPECT_LT(r.max_abs_error.x(), bound.x());
  EXPECT_LT(r.max_abs_error.y(), bound.y());
  // So the mean encoder velocity over 5 s equals the demand to within 2 bound / 5 s.
  EXPECT_LT(std::abs(r.mean_velocity_error.x()), 2 * bound.x() / 5.0);
  EXPECT_LT(std::abs(r.mean_velocity_error.y()), 2 * bound.y() / 5.0);
  // Without the integral action the start-up lag stays as a position error.
  const LoopRun open = constantVelocity(0.0, 0.0);
  EXPECT_GT(open.final_abs_error_x, 2e-3);
  EXPECT_GT(open.final_abs_error_x, 2.0 * r.max_abs_error.x());
}

TEST(RigEmulation, InnerStepModes) {
  const auto model = test::reducedAngus();
  RigParams p = test::portal();
  {
    RigEmulation emu(model, p);
    const auto r = emu.period(Vec4(1, 1, 0, 0), Vec3::Zero(), 0.2);
    EXPECT_EQ(r.inner_steps, 30);
    EXPECT_NEAR(r.inner_step_s, 0.2 / 30, 1e-15);
    EXPECT_NEAR(r.model_time_s, 0.2, 1e-12);
    EXPECT_NEAR(emu.time(), 0.2, 1e-12);
  }
  p.emulation.inner_step_mode = InnerStepMode::fixed;
  {
    RigEmulation emu(model, p);
    const auto r = emu.period(Vec4(1, 1, 0, 0), Vec3::Zero(), 0.2);
    EXPECT_EQ(r.inner_steps, 30);
    EXPECT_NEAR(r.model_time_s, 30 * 0.0065, 1e-12);  // 195 ms of model time per 200 ms period
    EXPECT_NEAR(emu.time(), 0.2, 1e-12);
    const auto short_period = emu.period(Vec4(1, 1, 0, 0), Vec3::Zero(), 0.05);
    EXPECT_EQ(short_period.inner_steps, 7);
  }
}

TEST(RigEmulation, JitteredPeriodsAreSeededAndNeverShorterThanOneInnerStep) {
  const auto model = test::reducedAngus();
  RigParams p = test::portal();
  p.emulation.jitter.enabled = true;
  p.emulation.inner_step_mode = InnerStepMode::fixed;
  RigEmulation a(model, p, 11), b(model, p, 11);
  double sum = 0.0, min = 1e9;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = a.nextPeriod();
    ASSERT_EQ(t, b.nextPeriod());
    sum += t;
    min = std::min(min, t);
  }
  EXPECT_GE(min, p.emulation.inner_step_s);
  // E[max(h, X)], X ~ N(mu, sigma^2), z = (h - mu) / sigma: h Phi(z) + mu (1 - Phi(z)) + sigma phi(z).
  // For h = 6.5 ms the clip lifts the mean by 1.6 ms, to 0.2147 s; 5 s.d. of the sample mean.
  const double mu = p.emulation.jitter.mean_s, sigma = p.emulation.jitter.sd_s, h = p.emulation.inner_step_s;
  const double z = (h - mu) / sigma, Phi = 0.5 * std::erfc(-z / std::sqrt(2.0)),
               phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
  EXPECT_NEAR(sum / n, h * Phi + mu * (1.0 - Phi) + sigma * phi, 5.0 * sigma / std::sqrt(n));
}

TEST(RigEmulation, ReportsAnEndLimit) {
  const auto model = test::reducedAngus();
  RigParams p = test::portal();
  p.emulation.start_R = Vec3(p.x.stroke_m - 0.2, 1.0, 0.15);
  RigEmulation emu(model, p);
  StepResult r;
  for (int k = 0; k < 30 && r.ok(); ++k) r = emu.period(Vec4(1, 1, 0, 0), Vec3::Zero());
  EXPECT_EQ(r.status, EmulationStatus::limit_reached);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(emu.rig().axis(Axis::X).at_upper_limit);
}

}  // namespace
}  // namespace seahold::rig
