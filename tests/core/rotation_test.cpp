#include "seahold/core/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seahold/core/random.hpp"

namespace seahold {
namespace {

Vec3 randomRpy(Rng& rng) {
  return {rng.uniform(-M_PI, M_PI), rng.uniform(-1.4, 1.4), rng.uniform(-M_PI, M_PI)};
}

TEST(Rotation, J1IsARotationAndMatchesElementaryProduct) {
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const Vec3 rpy = randomRpy(rng);
    const Mat3 R = rotationFromRpy(rpy);
    EXPECT_TRUE(isRotation(R, 1e-12));
    const Mat3 Rz = Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()).toRotationMatrix();
    const Mat3 Ry = Eigen::AngleAxisd(rpy[1], Vec3::UnitY()).toRotationMatrix();
    const Mat3 Rx = Eigen::AngleAxisd(rpy[0], Vec3::UnitX()).toRotationMatrix();
    EXPECT_LT((R - Rz * Ry * Rx).norm(), 1e-12);
  }
}

TEST(Rotation, RpyRoundTrip) {
  Rng rng(2);
  for (int i = 0; i < 200; ++i) {
    const Vec3 rpy = randomRpy(rng);
    EXPECT_LT((rpyFromRotation(rotationFromRpy(rpy)) - rpy).norm(), 1e-10);
  }
}

TEST(Rotation, GimbalLockStillReproducesTheRotation) {
  const Vec3 rpy(0.3, M_PI / 2, -0.2);
  const Mat3 R = rotationFromRpy(rpy);
  EXPECT_LT((rotationFromRpy(rpyFromRotation(R)) - R).norm(), 1e-9);
}

TEST(Rotation, ThetaURoundTripIncludingNearZeroAndNearPi) {
  Rng rng(3);
  for (double theta : {0.0, 1e-9, 1e-5, 0.3, 2.0, M_PI - 1e-3, M_PI - 1e-7}) {
    for (int i = 0; i < 20; ++i) {
      const Vec3 u = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
      const Vec3 tu = theta * u;
      const Mat3 R = rotationFromThetaU(tu);
      EXPECT_TRUE(isRotation(R, 1e-12));
      EXPECT_LT((R - Eigen::AngleAxisd(theta, u).toRotationMatrix()).norm(), 1e-12);
      EXPECT_LT((thetaUFromRotation(R) - tu).norm(), 1e-6) << "theta " << theta;
    }
  }
}

TEST(Rotation, SincIsContinuousAtZero) {
  EXPECT_DOUBLE_EQ(sinc(0.0), 1.0);
  EXPECT_NEAR(sinc(1e-4), std::sin(1e-4) / 1e-4, 1e-16);
  EXPECT_NEAR(sinc(0.5), std::sin(0.5) / 0.5, 1e-16);
}

TEST(Rotation, SkewIsCrossProduct) {
  const Vec3 a(1, -2, 0.5), b(0.3, 0.7, -1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

}  // namespace
}  // namespace seahold
