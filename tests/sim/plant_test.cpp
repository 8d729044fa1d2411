#include "seahold/sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seahold/io/scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/vehicle/kinematics.hpp"
#include "seahold/vehicle/propagator.hpp"

namespace seahold::sim {
namespace {

TEST(Plant, TheVehiclePlantIsTheModelIntegratedOverThePeriod) {
  // Without the rig the plant is vehicle::propagate over T_s with the scenario's step.
  const auto sc = io::loadScenario({.preset = "ch6-run1"});
  const auto model = io::loadVehicleFile(sc.vehicle_file);
  Plant plant(sc, *model);
  EXPECT_EQ(plant.state().eta, sc.eta0);
  EXPECT_EQ(plant.nextPeriod(), sc.control.Ts);
  vehicle::VehicleState s{sc.eta0, sc.nu0};
  const Vec4 U(0.3, 0.2, -0.1, 0.05);
  const Vec3 current(0.1, 0.05, 0.0);
  for (int k = 0; k < 20; ++k) {
    ASSERT_FALSE(plant.advance(U, current, sc.control.Ts));
    ASSERT_TRUE(vehicle::propagate(*model, s, current, U, sc.control.Ts, sc.integration_step));
  }
  EXPECT_EQ(plant.state().eta, s.eta);
  EXPECT_EQ(plant.state().nu, s.nu);
  EXPECT_LT((plant.velocityW() - vehicle::etaDot(s.eta, s.nu).head<2>()).norm(), 1e-12);
  EXPECT_EQ(plant.cameraPose().t, poseFromEta(s.eta).t);
}

TEST(Plant, ACurrentCarriesTheVehicleDownstream) {
  const auto sc = io::loadScenario({.preset = "ch6-run1"});
  const auto model = io::loadVehicleFile(sc.vehicle_file);
  Plant plant(sc, *model);
  const Vec3 current(0.2, -0.1, 0.0);
  for (int k = 0; k < 100; ++k) ASSERT_FALSE(plant.advance(Vec4::Zero(), current, sc.control.Ts));
  const Vec2 moved = plant.state().eta.head<2>() - sc.eta0.head<2>();
  EXPECT_GT(moved.dot(current.head<2>().normalized()), 0.2);  // 20 s in a 0.22 m/s current
  EXPECT_GT(plant.velocityW().dot(current.head<2>()), 0.0);
}

TEST(Plant, JitterFaultPeriods) {
  // R2.4: severity 0 is the measured mean period; otherwise never below one integration step.
  const auto sc = io::loadScenario({.preset = "ch6-run1"});
  const auto model = io::loadVehicleFile(sc.vehicle_file);
  Plant plant(sc, *model);
  EXPECT_EQ(plant.nextPeriod(0.0), 0.213);
  double sum = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double T = plant.nextPeriod(1.0);
    EXPECT_GE(T, sc.integration_step);
    sum += T;
  }
  EXPECT_NEAR(sum / 2000, 0.213, 0.01);
}

TEST(Plant, ANonFiniteThrustIsReportedNotIntegrated) {
  const auto sc = io::loadScenario({.preset = "ch6-run1"});
  const auto model = io::loadVehicleFile(sc.vehicle_file);
  Plant plant(sc, *model);
  const auto failure = plant.advance(Vec4(std::nan(""), 0, 0, 0), Vec3::Zero(), sc.control.Ts);
  ASSERT_TRUE(failure);
  EXPECT_EQ(plant.state().eta, sc.eta0);
}

}  // namespace
}  // namespace seahold::sim
