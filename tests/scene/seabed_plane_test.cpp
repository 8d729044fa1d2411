#include "seahold/scene/seabed_plane.hpp"

#include <gtest/gtest.h>

#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::scene {
namespace {

Pose randomCameraAbove(Rng& rng) {
  Pose wMc;
  wMc.R = rotationFromRpy(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-3.1, 3.1)));
  wMc.t = Vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.3));
  return wMc;
}

Vec2 applyH(const Mat3& H, const Vec2& p) {
  const Vec3 q = H * Vec3(p.x(), p.y(), 1.0);
  return q.head<2>() / q.z();
}

TEST(SeabedPlane, LevelPlaneHasWorldCoordinates) {
  const auto plane = SeabedPlane::fromSlope(1.1, 0.0, 0.3);
  EXPECT_TRUE(plane.wMs.R.isApprox(Mat3::Identity(), 1e-15));
  EXPECT_TRUE(plane.pointWorld({0.2, -0.1}).isApprox(Vec3(0.2, -0.1, 1.1)));
  EXPECT_NEAR(plane.heightAbove(Vec3::Zero()), 1.1, 1e-15);
  // A level camera at the origin sees the seabed point below it at the principal point.
  const camera::Intrinsics K;
  const auto p = plane.pointAtPixel(K, Pose{}, {K.x0, K.y0});
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->isApprox(Vec3(0, 0, 1.1), 1e-12));
}

TEST(SeabedPlane, SlopeDeepensAlongAzimuth) {
  const double slope = 0.4, az = 0.7;
  const auto plane = SeabedPlane::fromSlope(2.0, slope, az);
  const Vec3 p = plane.pointWorld({std::cos(az), std::sin(az)});  // 1 m along the azimuth
  EXPECT_NEAR(p.z(), 2.0 + std::sin(slope), 1e-12);
  EXPECT_NEAR(plane.upNormalWorld().z(), -std::cos(slope), 1e-12);
}

TEST(SeabedPlane, HomographyMapsProjectionsOfSeabedPoints) {
  Rng rng(3);
  const camera::Intrinsics K;
  for (int trial = 0; trial < 50; ++trial) {
    const auto plane = SeabedPlane::fromSlope(rng.uniform(0.8, 3.0), rng.uniform(0.0, 0.8), rng.uniform(-3, 3));
    const Pose wMc0 = randomCameraAbove(rng), wMc1 = randomCameraAbove(rng);
    const Mat3 H = plane.homography(K, wMc0, wMc1);
    EXPECT_NEAR(H(2, 2), 1.0, 1e-15);
    for (int k = 0; k < 5; ++k) {
      const Vec2 p0(rng.uniform(0, 511), rng.uniform(0, 511));
      const auto X = plane.pointAtPixel(K, wMc0, p0);
      ASSERT_TRUE(X);
      EXPECT_NEAR(plane.heightAbove(*X), 0.0, 1e-12);
      const auto m1 = camera::projectNormalised(wMc1.inverse() * *X);
      if (!m1) continue;
      const Vec2 p1 = camera::pixelFromNormalised(K, *m1);
      EXPECT_LT((applyH(H, p0) - p1).norm(), 1e-7);
    }
  }
}

TEST(SeabedPlane, HomographyMatchesClosedForm) {
  // 1H0 = A (1R0 + 1t0 n0^T / d0) A^-1 with n0 the plane normal (pointing down) in camera 0 and
  // d0 the camera's distance to the plane, so that n0^T X0 = d0 on the plane (4.3.1).
  Rng rng(5);
  const camera::Intrinsics K;
  const auto plane = SeabedPlane::fromSlope(1.5, 0.3, 1.0);
  const Pose wMc0 = randomCameraAbove(rng), wMc1 = randomCameraAbove(rng);
  const Pose c1Mc0 = wMc1.inverse() * wMc0;
  const Vec3 n0 = -(wMc0.R.transpose() * plane.upNormalWorld());
  const double d0 = plane.heightAbove(wMc0.t);
  Mat3 H = K.A() * (c1Mc0.R + c1Mc0.t * n0.transpose() / d0) * K.Ainv();
  H /= H(2, 2);
  EXPECT_LT((H - plane.homography(K, wMc0, wMc1)).norm(), 1e-9);
}

TEST(SeabedPlane, NoPointWhenCameraBelowSeabed) {
  const auto plane = SeabedPlane::fromSlope(1.0, 0.0, 0.0);
  Pose wMc;
  wMc.t = Vec3(0, 0, 1.5);
  EXPECT_FALSE(plane.pointAtPixel(camera::Intrinsics{}, wMc, {256, 256}));
}

}  // namespace
}  // namespace seahold::scene
