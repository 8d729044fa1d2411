#include "seahold/sim/sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seahold/io/scenario.hpp"

namespace seahold::sim {
namespace {

TEST(Sensor, IdealPointsAtTheStationSeeTheDesiredImage) {
  const auto sc = io::loadScenario({.preset = "ch6-run1"});
  Sensor sensor(sc);
  EXPECT_EQ(sensor.images(), nullptr);
  Rng rng(1);
  const Correspondences& c = sensor.observe(poseFromEta(sc.eta0), 0.0, rng, ActiveFaults{});
  ASSERT_EQ(c.size(), sc.target_points.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_TRUE(c.visible[i]);
    EXPECT_LT((c.m[i] - c.m_star[i]).norm(), 1e-12);
    // The desired image of a point of the desired frame: its perspective projection.
    EXPECT_LT((c.m_star[i] - sc.target_points[i].hnormalized()).norm(), 1e-12);
  }
  EXPECT_TRUE(sensor.lossDetail().empty());
}

TEST(Sensor, TargetPointsLieOnTheSlopedPlane) {
  // (6.30): the points rotated about y by the slope and centred at slope_centre_z lie on the
  // plane through that centre with the normal R_y(slope) z = (sin, 0, cos).
  auto sc = io::loadScenario({.preset = "ch6-run1", .sets = {"target.slope_deg=30"}});
  const auto pts = targetPointsDesired(sc);
  ASSERT_EQ(pts.size(), sc.target_points.size());
  const double s = 30.0 * M_PI / 180.0;
  const Vec3 n(std::sin(s), 0.0, std::cos(s));
  for (const Vec3& p : pts) EXPECT_NEAR(n.dot(p - Vec3(0, 0, sc.slope_centre_z)), 0.0, 1e-12);
}

TEST(Sensor, RecalibrationRenormalisesWithTheBelievedIntrinsics) {
  camera::Intrinsics K;
  Correspondences c;
  c.pixel = {Vec2(100, 200), Vec2(300, 50)};
  c.pixel_star = {Vec2(110, 190), Vec2(290, 60)};
  c.m = {Vec2::Zero(), Vec2::Zero()};
  c.m_star = {Vec2::Zero(), Vec2::Zero()};
  c.visible = {1, 0};
  c.num_visible = 1;
  camera::Intrinsics K_est = K;
  K_est.alpha_x *= 1.1;
  recalibrate(c, K_est);
  EXPECT_NEAR(c.m[0].x(), (100 - K.x0) / (1.1 * K.alpha_x), 1e-12);
  EXPECT_NEAR(c.m_star[1].y(), (60 - K.y0) / K.alpha_y, 1e-12);
  EXPECT_EQ(c.m[1], Vec2::Zero());  // not visible: left alone
}

TEST(Sensor, RepeatedCorrespondencesAreDetectedToAMicroPixel) {
  Correspondences a;
  a.pixel = {Vec2(1, 2), Vec2(3, 4)};
  a.visible = {1, 1};
  a.m.resize(2);
  a.num_visible = 2;
  Correspondences b = a;
  EXPECT_TRUE(sameCorrespondences(a, b));
  b.pixel[1].x() += 5e-7;
  EXPECT_TRUE(sameCorrespondences(a, b));
  b.pixel[1].x() += 1e-5;
  EXPECT_FALSE(sameCorrespondences(a, b));
  b = a;
  b.visible[0] = 0;
  b.num_visible = 1;
  EXPECT_FALSE(sameCorrespondences(a, b));
}

}  // namespace
}  // namespace seahold::sim
