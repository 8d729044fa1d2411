#include "seahold/sim/point_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seahold::sim {
namespace {

std::vector<Vec3> square() { return {{0.25, 0.25, 3}, {0.25, -0.25, 3}, {-0.25, -0.25, 3}, {-0.25, 0.25, 3}}; }

TEST(PointSensor, IdealProjectionIsThePinholeImage) {
  PointSensor s({}, square(), {});
  Rng rng(1);
  const auto& obs = s.observe(Pose::identity(), rng);
  EXPECT_EQ(obs.num_visible, 4);
  EXPECT_NEAR(obs.m[0].x(), 0.25 / 3, 1e-15);
  EXPECT_NEAR(obs.pixel[0].x(), 801.6 * 0.25 / 3 + 292.1, 1e-12);
}

TEST(PointSensor, CameraMovingForwardMovesPointsBackInTheImage) {
  PointSensor s({}, square(), {});
  Rng rng(1);
  const Pose wMc{Mat3::Identity(), Vec3(0.1, 0, 0)};
  const auto& obs = s.observe(wMc, rng);
  EXPECT_NEAR(obs.m[0].x(), (0.25 - 0.1) / 3, 1e-15);
}

TEST(PointSensor, BoundedImageLosesPointsOutsideIt) {
  PointSensor s({}, square(), {.bounded = true});
  Rng rng(1);
  const Pose far{Mat3::Identity(), Vec3(1.5, 0, 0)};  // 1.5 m forward: points move ~400 px
  EXPECT_EQ(s.observe(far, rng).num_visible, 0);
  PointSensor unbounded({}, square(), {.bounded = false});
  EXPECT_EQ(unbounded.observe(far, rng).num_visible, 4);
}

TEST(PointSensor, PointsStartingOutsideABoundedImageHaveTheirProjectionNotGarbage) {
  // One point 2 m to the side at 3 m: u = x0 + 801.6 * 2/3 ~ 826 px, outside the 512 px image.
  std::vector<Vec3> pts = square();
  pts.push_back({2.0, 0.0, 3.0});
  const camera::Intrinsics K{.alpha_x = 801.6, .alpha_y = 787.0, .skew = 0, .x0 = 292.1, .y0 = 242.6,
                             .width = 512, .height = 512};
  for (int run = 0; run < 2; ++run) {
    PointSensor s(K, pts, {.bounded = true});
    Rng rng(1);
    const auto& obs = s.observe(Pose{}, rng);
    ASSERT_EQ(obs.size(), 5u);
    EXPECT_EQ(obs.num_visible, 4);
    EXPECT_FALSE(obs.visible[4]);
    EXPECT_NEAR(obs.pixel_star[4].x(), 292.1 + 801.6 * 2.0 / 3.0, 1e-9);
    EXPECT_NEAR(obs.pixel_star[4].y(), 242.6, 1e-9);
    EXPECT_EQ(obs.pixel[4], obs.pixel_star[4]);  // not seen: the desired pixel, as documented
    const auto& later = s.observe(Pose{Mat3::Identity(), Vec3(0.01, 0, 0)}, rng);
    EXPECT_FALSE(later.visible[4]);
    EXPECT_NEAR(later.pixel[4].x(), 292.1 + 801.6 * 2.0 / 3.0, 1e-9);
  }
  // Behind the camera: never projected, documented NaN.
  PointSensor behind(K, {{0, 0, -3.0}, {0, 0, 3}, {0.1, 0, 3}, {0, 0.1, 3}}, {.bounded = true});
  Rng rng(1);
  const auto& obs = behind.observe(Pose{}, rng);
  EXPECT_TRUE(std::isnan(obs.pixel_star[0].x()));
  EXPECT_FALSE(obs.visible[0]);
}

TEST(PointSensor, NoiseHasThePixelStandardDeviationOf631) {
  // sigma_pix = 800 sigma_m / d*: the shared draw moves every point by n(k) (cos th, sin th, 1).
  const double sigma_pix = 4.0;
  PointSensor s({}, {{0, 0, 3}, {0.1, 0, 3}, {0, 0.1, 3}, {0.1, 0.1, 3}}, {.sigma_pix = sigma_pix, .noise_depth_m = 3});
  Rng rng(7);
  double sum2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const auto& obs = s.observe(Pose::identity(), rng);
    const double dx = obs.m[0].x() * 800.0;  // the point on the axis: x = n cos th / (3 + n)
    sum2 += dx * dx;
  }
  // E[(n cos th)^2] = sigma_m^2 E[cos^2 th] ~ sigma_m^2 / 2 for th ~ N(0, 2 pi).
  const double rms = std::sqrt(sum2 / n);
  EXPECT_NEAR(rms, sigma_pix / std::sqrt(2.0), 0.1);
}

}  // namespace
}  // namespace seahold::sim
