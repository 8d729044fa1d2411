#include "seahold/sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "seahold/io/scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/vehicle/fossen_model.hpp"
#include "seahold/vehicle/surge_sway_model.hpp"

namespace seahold::sim {
namespace {

// The reduced ANGUS model of table 7.1.
vehicle::SurgeSwayModel reducedAngus() {
  vehicle::SurgeSwayParams p;
  p.M11 = 1800; p.M22 = 2200; p.B11 = -350; p.B22 = -680; p.D_u = 0.6; p.D_v = 0.6;
  p.a1 = 500; p.a2 = 200; p.a3 = 250;
  return vehicle::SurgeSwayModel(p, "ANGUS 003 (surge/sway)");
}

io::Scenario vehicleScenario() {
  io::Scenario sc;
  sc.plant = io::Plant::Vehicle;
  sc.control.Ts = 0.2;
  sc.integration_step = 0.01;
  sc.seed = 11;
  return sc;
}

// Relative surge velocity w = u_c - u under no thrust: M w' = B w (|w| + D), B < 0. Separable:
// w / (w + D) = w0 / (w0 + D) e^{-k t}, k = -B D / M, so w = D r / (1 - r) with that ratio r.
double relativeSpeed(double w0, double B, double D, double M, double t) {
  const double r = w0 / (w0 + D) * std::exp(B * D / M * t);
  return D * r / (1.0 - r);
}

TEST(Plant, AtRestWithNoThrustAndNoCurrentNothingMoves) {
  const auto model = reducedAngus();
  io::Scenario sc = vehicleScenario();
  sc.eta0 << 1.0, -2.0, 3.0, 0.0, 0.0, 0.4;
  Plant plant(sc, model);
  for (int k = 0; k < 50; ++k) ASSERT_FALSE(plant.advance(Vec4::Zero(), Vec3::Zero(), 0.2));
  EXPECT_EQ(plant.state().eta, sc.eta0);
  EXPECT_EQ(plant.state().nu, Vec6::Zero());
  EXPECT_EQ(plant.velocityW(), Vec2::Zero());
  EXPECT_EQ(plant.cameraPose().t, Vec3(1.0, -2.0, 3.0));
}

TEST(Plant, ACurrentCarriesTheVehicleAtItsSpeed) {
  // From rest in a current (0.3, -0.2) m/s with heading 0: each body axis relaxes to the
  // current by the closed form above (RK4 at 10 ms: error ~ (k h)^4 / 120, far below 1e-9).
  const auto model = reducedAngus();
  const Vec3 Vc(0.3, -0.2, 0.0);
  const io::Scenario sc = vehicleScenario();
  Plant plant(sc, model);
  double t = 0.0;
  for (; t < 10.0 - 1e-9; t += 0.2) ASSERT_FALSE(plant.advance(Vec4::Zero(), Vc, 0.2));
  EXPECT_NEAR(plant.state().nu[0], Vc.x() - relativeSpeed(0.3, -350, 0.6, 1800, t), 1e-9);
  EXPECT_NEAR(plant.state().nu[1], Vc.y() + relativeSpeed(0.2, -680, 0.6, 2200, t), 1e-9);
  // Steady state: after 200 s the slower (surge) lag is w0 e^{-k t} < 0.3 e^{-23} ~ 3e-11 m/s;
  // the vehicle drifts with the water, one period moving it T_s Vc.
  for (; t < 200.0 - 1e-9; t += 0.2) ASSERT_FALSE(plant.advance(Vec4::Zero(), Vc, 0.2));
  EXPECT_LT((plant.velocityW() - Vc.head<2>()).norm(), 1e-10);
  const Vec2 before = plant.state().eta.head<2>();
  ASSERT_FALSE(plant.advance(Vec4::Zero(), Vc, 0.2));
  EXPECT_LT((plant.state().eta.head<2>() - before - 0.2 * Vc.head<2>()).norm(), 1e-11);
  EXPECT_EQ(plant.state().eta[2], 0.0);  // the reduced model has no heave
}

TEST(Plant, ANonFiniteThrustIsReportedNotPropagated) {
  const auto model = reducedAngus();
  const io::Scenario sc = vehicleScenario();
  Plant plant(sc, model);
  const auto failure = plant.advance(Vec4(std::nan(""), 0, 0, 0), Vec3::Zero(), 0.2);
  ASSERT_TRUE(failure);
  EXPECT_NE(failure->find("non-finite"), std::string::npos) << *failure;
  EXPECT_TRUE(plant.state().eta.allFinite());
}

TEST(Plant, PeriodIsTsWithoutJitterAndTheMeasuredOnesWithIt) {
  const auto model = reducedAngus();
  io::Scenario sc = vehicleScenario();
  Plant plant(sc, model);
  EXPECT_EQ(plant.nextPeriod(), 0.2);
  EXPECT_EQ(plant.nextPeriod(0.0), 0.213);  // severity 0: the mean period, no draw
  // Severity s: max(h, N(0.213, (0.115 s)^2)). At s = 0.5, P(N < h) = Phi(-3.53) = 2e-4: the
  // clamp is negligible; mean and s.d. within 5 s.d. of their estimators.
  const int n = 20000;
  double sum = 0, sum2 = 0, min = 1;
  for (int k = 0; k < n; ++k) {
    const double T = plant.nextPeriod(0.5);
    sum += T; sum2 += T * T; min = std::min(min, T);
  }
  const double mean = sum / n, sd = std::sqrt((sum2 - sum * sum / n) / (n - 1)), sigma = 0.0575;
  EXPECT_NEAR(mean, 0.213, 5 * sigma / std::sqrt(n));
  EXPECT_NEAR(sd, sigma, 5 * sigma / std::sqrt(2.0 * n));
  EXPECT_GE(min, sc.integration_step);
  // At s = 2 (sigma = 0.23 s) a fraction Phi((0.01 - 0.213) / 0.23) = Phi(-0.8826) = 0.1887 of
  // the periods is clamped to exactly h.
  int clamped = 0;
  for (int k = 0; k < n; ++k) clamped += plant.nextPeriod(2.0) == sc.integration_step;
  const double p = 0.1887;
  EXPECT_NEAR(clamped / double(n), p, 5 * std::sqrt(p * (1 - p) / n));
  // The draws come from the scenario's seed: a second plant repeats them.
  io::Scenario sc12 = sc;
  sc12.seed = 12;
  Plant again(sc, model), other_seed(sc12, model);
  Plant first(sc, model);
  const double a = first.nextPeriod(1.0);
  EXPECT_EQ(again.nextPeriod(1.0), a);
  EXPECT_NE(other_seed.nextPeriod(1.0), a);
}

TEST(Plant, OnTheRigTheCameraRidesLevelOnTheRobotAndStaysPutAtRest) {
  const auto model = reducedAngus();
  io::Scenario sc = vehicleScenario();
  sc.plant = io::Plant::Rig;
  const char* env = std::getenv("SEAHOLD_DATA_DIR");
  sc.rig_file = std::filesystem::path(env && *env ? env : SEAHOLD_DATA_DIR) / "rigs" / "portal.yaml";
  sc.eta0 << 0.0, 0.0, 1.5, 0.02, -0.03, 0.0;
  Plant plant(sc, model);
  EXPECT_EQ(plant.nextPeriod(), 0.2);  // rig jitter off: T_s
  for (int k = 0; k < 25; ++k) ASSERT_FALSE(plant.advance(Vec4::Zero(), Vec3::Zero(), 0.2));
  EXPECT_EQ(plant.state().eta.head<2>(), Vec2::Zero());
  EXPECT_EQ(plant.state().eta[2], 1.5);
  EXPECT_EQ(plant.state().eta.tail<3>(), Vec3::Zero());  // the robot holds the camera level
  EXPECT_EQ(plant.velocityW(), Vec2::Zero());
  // Under full surge thrust the robot follows the vehicle model alone to within the emulation's
  // tracking error (ch. 3: the largest X error of the full-thrust test is 8 mm, the thesis ~1 cm).
  const io::Scenario alone_sc = vehicleScenario();
  Plant alone(alone_sc, model);
  double worst = 0.0;
  for (int k = 0; k < 12; ++k) {  // 2.4 s: ~0.9 m, inside the 1.9 m left of the X stroke
    ASSERT_FALSE(plant.advance(Vec4(1, 1, 0, 0), Vec3::Zero(), 0.2));
    ASSERT_FALSE(alone.advance(Vec4(1, 1, 0, 0), Vec3::Zero(), 0.2));
    worst = std::max(worst, std::abs(plant.state().eta[0] - alone.state().eta[0]));
  }
  EXPECT_GT(alone.state().eta[0], 0.5);
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(plant.state().eta.tail<3>(), Vec3::Zero());
}

// The optional thruster lag (thruster_set.hpp): from rest under a constant command U the
// acting command is U (1 - e^(-t / tau)) at the end of every step, whatever the steps; a
// thruster without a lag takes U at once. The vehicle then gains less speed than without the
// lag, and long after it the same steady speed.
TEST(Plant, LaggingThrustersApproachTheirCommandExponentially) {
  const io::Scenario sc = io::loadScenario({.preset = "bluerov2-points", .sets = {"current=[0,0,0]"}});
  auto params = std::get<vehicle::FossenParams>(io::readVehicleFile(sc.vehicle_file).params);
  const vehicle::FossenModel prompt(params);
  const double tau = 0.15;
  for (int i = 0; i < 4; ++i) params.thrusters.thrusters[i].time_constant_s = tau;  // the horizontal ones
  const vehicle::FossenModel lagging(params);
  EXPECT_EQ(prompt.commandTimeConstants().size(), 0);
  ASSERT_EQ(lagging.commandTimeConstants().size(), 8);

  Eigen::VectorXd U(8);
  U << 0.5, 0.5, -0.5, -0.5, 0.2, 0.2, 0.2, 0.2;  // surge ahead, some heave
  Plant fast(sc, prompt), slow(sc, lagging);
  double t = 0.0;
  for (const double T : {0.2, 0.13, 0.2, 0.05}) {
    ASSERT_FALSE(fast.advance(U, Vec3::Zero(), T).has_value());
    ASSERT_FALSE(slow.advance(U, Vec3::Zero(), T).has_value());
    t += T;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(slow.actingCommands()(i), U(i) * (1.0 - std::exp(-t / tau)), 1e-12);
    for (int i = 4; i < 8; ++i) EXPECT_EQ(slow.actingCommands()(i), U(i));
    EXPECT_EQ(fast.actingCommands(), U);
    EXPECT_LT(slow.state().nu(0), fast.state().nu(0));
  }
  // Long after the lag (60 s = 400 tau) both move at the speed where drag balances the same thrust.
  ASSERT_FALSE(fast.advance(U, Vec3::Zero(), 60.0).has_value());
  ASSERT_FALSE(slow.advance(U, Vec3::Zero(), 60.0).has_value());
  EXPECT_GT(fast.state().nu(0), 0.3);
  EXPECT_NEAR(slow.state().nu.head<3>().norm(), fast.state().nu.head<3>().norm(), 1e-6);
  EXPECT_NEAR(slow.state().nu(0), fast.state().nu(0), 1e-6);
}

}  // namespace
}  // namespace seahold::sim
