#include "seahold/vehicle/surge_sway_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "angus_fixture.hpp"
#include "seahold/vehicle/propagator.hpp"

namespace seahold::vehicle {
namespace {

using test::angusReducedParams;

double terminalSpeed(double D, double c) { return 0.5 * (-D + std::sqrt(D * D + 4.0 * c)); }

TEST(SurgeSwayModel, TableSevenOneFileIsValid) {
  const SurgeSwayParams p = angusReducedParams();
  EXPECT_FALSE(p.validate().has_value());
  EXPECT_DOUBLE_EQ(p.M11, 1800.0);
  EXPECT_DOUBLE_EQ(p.a3, 250.0);
}

// Steady state: -B11 u (u + D_u) = a1 beta + a2 |beta|, -B22 v (v + D_v) = a3 gamma.
TEST(SurgeSwayModel, TerminalSpeedsMatchTheClosedForm) {
  const SurgeSwayParams p = angusReducedParams();
  const SurgeSwayModel model(p);
  const struct {
    Vec4 U;
    double u, v;
  } cases[] = {
      {{1, 1, 0, 0}, terminalSpeed(p.D_u, (p.a1 + p.a2) / -p.B11), 0.0},     // 700 N: 1.146 m/s
      {{-1, -1, 0, 0}, -terminalSpeed(p.D_u, (p.a1 - p.a2) / -p.B11), 0.0},  // 300 N: weaker astern
      {{0, 0, 1, 0}, 0.0, terminalSpeed(p.D_v, p.a3 / -p.B22)},              // 250 N: 0.376 m/s
      {{0, 0, -1, 0}, 0.0, -terminalSpeed(p.D_v, p.a3 / -p.B22)},
  };
  EXPECT_NEAR(cases[0].u, 1.1456, 1e-4);
  EXPECT_NEAR(cases[1].u, -0.6733, 1e-4);
  EXPECT_NEAR(cases[2].v, 0.3765, 1e-4);
  for (const auto& c : cases) {
    VehicleState s;
    ASSERT_TRUE(propagate(model, s, Vec3::Zero(), c.U, 60.0).has_value());
    EXPECT_NEAR(s.nu[0], c.u, 1e-8) << c.U.transpose();
    EXPECT_NEAR(s.nu[1], c.v, 1e-8) << c.U.transpose();
    // Only x, y, u, v move.
    EXPECT_EQ(s.eta.tail<4>(), Vec4::Zero());
    EXPECT_EQ(s.nu.tail<4>(), Vec4::Zero());
  }
}

TEST(SurgeSwayModel, BetaIsTheMeanOfTheBackThrustersAndAlphaIsIgnored) {
  const SurgeSwayModel model(angusReducedParams());
  const Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  const Vec6 a = model.nuDot(eta, nu, Vec3::Zero(), Vec4(1.0, 0.0, 0.0, 0.7));
  const Vec6 b = model.nuDot(eta, nu, Vec3::Zero(), Vec4(0.5, 0.5, 0.0, 0.0));
  EXPECT_LT((a - b).norm(), 1e-15);
  EXPECT_NEAR(b[0], (500 * 0.5 + 200 * 0.5) / 1800.0, 1e-15);
}

// Drifting with the current: zero relative velocity, zero force.
TEST(SurgeSwayModel, DriftingWithTheCurrentFeelsNoDrag) {
  const SurgeSwayModel model(angusReducedParams());
  Vec6 nu = Vec6::Zero();
  nu[0] = -0.2;
  nu[1] = -0.5;
  EXPECT_TRUE(model.nuDot(Vec6::Zero(), nu, Vec3(-0.2, -0.5, 0), Vec4::Zero()).isZero());
  // Held at rest in that current the vehicle is pushed with it.
  const Vec6 a = model.nuDot(Vec6::Zero(), Vec6::Zero(), Vec3(-0.2, -0.5, 0), Vec4::Zero());
  EXPECT_LT(a[0], 0.0);
  EXPECT_LT(a[1], 0.0);
}

TEST(SurgeSwayModel, ValidateNamesTheBadParameter) {
  SurgeSwayParams p = angusReducedParams();
  p.M22 = 0.0;
  ASSERT_TRUE(p.validate());
  EXPECT_EQ(p.validate()->key, "M22");
  p = angusReducedParams();
  p.B11 = 350.0;
  EXPECT_EQ(p.validate()->key, "B11");
  EXPECT_THROW(SurgeSwayModel{SurgeSwayParams{}}, std::logic_error);
}

}  // namespace
}  // namespace seahold::vehicle
