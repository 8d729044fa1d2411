// The current models: ramp and step values, determinism by seed, the profile at depth and the tide.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "seahold/environment/current.hpp"

namespace seahold::environment {
namespace {

TEST(Current, RampReachesItsEndValue) {
  CurrentSpec s;
  s.model = CurrentModel::Ramp;
  s.from = Vec3(0, 0, 0);
  s.to = Vec3(-0.6, -0.2, 0.1);
  s.start_s = 10;
  s.duration_s = 20;
  Current c(s, Rng(1));
  EXPECT_EQ(c.at(0.0, 0.0), s.from);
  EXPECT_EQ(c.at(10.0, 0.0), s.from);
  EXPECT_NEAR((c.at(20.0, 0.0) - 0.5 * s.to).norm(), 0.0, 1e-15);
  EXPECT_EQ(c.at(30.0, 0.0), s.to);
  EXPECT_EQ(c.at(1000.0, 0.0), s.to);
}

TEST(Current, StepSwitchesAtItsStart) {
  CurrentSpec s;
  s.model = CurrentModel::Step;
  s.from = Vec3(0.1, 0, 0);
  s.to = Vec3(-0.3, 0, 0);
  s.start_s = 5;
  Current c(s, Rng(1));
  EXPECT_EQ(c.at(4.8, 0.0), s.from);
  EXPECT_EQ(c.at(5.0, 0.0), s.to);
}

CurrentSpec gaussMarkovSpec() {
  CurrentSpec s;
  s.model = CurrentModel::GaussMarkov;
  s.speed = {.mean = 0.66, .tau_s = 120, .sd = 0.05, .min = 0.0};
  s.azimuth_rad = {.mean = -2.82, .tau_s = 300, .sd = 0.17};
  s.elevation_rad = {.mean = -0.31, .tau_s = 300, .sd = 0.05};
  return s;
}

TEST(Current, GaussMarkovIsDeterministicBySeedAndKeepsItsSpeed) {
  Current a(gaussMarkovSpec(), Rng(5)), b(gaussMarkovSpec(), Rng(5)), c(gaussMarkovSpec(), Rng(6));
  bool differs = false;
  for (int k = 0; k < 3000; ++k) {
    const double t = 0.2 * k;
    const Vec3 va = a.at(t, 0.0), vb = b.at(t, 0.0), vc = c.at(t, 0.0);
    EXPECT_EQ(va, vb);
    differs = differs || va != vc;
    EXPECT_GE(va.norm(), 0.0);
    EXPECT_LT(std::abs(va.norm() - 0.66), 0.4);
  }
  EXPECT_TRUE(differs);
  // The nominal current is the one of the mean speed and angles.
  const Vec3 n = gaussMarkovSpec().nominal();
  EXPECT_NEAR(n.norm(), 0.66, 1e-12);
  EXPECT_NEAR(std::atan2(n.y(), n.x()), -2.82, 1e-12);
  EXPECT_NEAR(std::asin(n.z() / n.norm()), -0.31, 1e-12);
}

TEST(Current, ProfileAtTheVehicleDepthPlusTheTide) {
  CurrentSpec s;
  s.model = CurrentModel::Profile;
  s.profile = std::make_shared<const CurrentProfile>(
      std::vector<ProfileRow>{{0.0, Vec3(-0.4, 0, 0)}, {20.0, Vec3(-0.2, 0, 0)}}, "test");
  s.station_depth_m = 10.0;
  Current still(s, Rng(1));
  EXPECT_NEAR((still.at(0.0, 0.0) - Vec3(-0.3, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((still.at(1.0, 5.0) - Vec3(-0.25, 0, 0)).norm(), 0.0, 1e-15);  // 15 m down
  // A tide of 0.1 m/s, flood to the east, ebb to the west, 12 h period: at t = 0 flood, at a
  // quarter period slack, at half a period ebb.
  s.tide = {{.name = "M2", .amplitude_mps = 0.1, .phase_rad = 0.0, .period_s = 12 * 3600.0}};
  s.flood_azimuth_rad = M_PI / 2;
  s.ebb_azimuth_rad = -M_PI / 2;
  Current tidal(s, Rng(1));
  EXPECT_NEAR((tidal.at(0.0, 0.0) - Vec3(-0.3, 0.1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((tidal.at(3 * 3600.0, 0.0) - Vec3(-0.3, 0.0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((tidal.at(6 * 3600.0, 0.0) - Vec3(-0.3, -0.1, 0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace seahold::environment
