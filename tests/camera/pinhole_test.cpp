#include "seahold/camera/pinhole.hpp"

#include <gtest/gtest.h>

namespace seahold::camera {
namespace {

TEST(Pinhole, PixelNormalisedRoundTripWithSkew) {
  Intrinsics K;
  K.skew = 3.5;
  for (double x : {-0.3, 0.0, 0.25})
    for (double y : {-0.2, 0.1}) {
      const Vec2 m(x, y);
      EXPECT_LT((normalisedFromPixel(K, pixelFromNormalised(K, m)) - m).norm(), 1e-14);
      const Vec3 p = K.A() * Vec3(x, y, 1);
      EXPECT_LT((pixelFromNormalised(K, m) - p.head<2>()).norm(), 1e-12);
    }
  EXPECT_LT((K.A() * K.Ainv() - Mat3::Identity()).norm(), 1e-12);
}

TEST(Pinhole, PrincipalPointIsTheImageOfTheOpticalAxis) {
  const Intrinsics K;
  const auto m = projectNormalised({0, 0, 3});
  ASSERT_TRUE(m);
  EXPECT_LT((pixelFromNormalised(K, *m) - Vec2(292.1, 242.6)).norm(), 1e-12);
}

TEST(Pinhole, PointBehindTheCameraHasNoImage) {
  EXPECT_FALSE(projectNormalised({0.1, 0.1, -1.0}));
  EXPECT_FALSE(projectNormalised({0.1, 0.1, 0.0}));
}

TEST(Pinhole, BoundedImage) {
  const Intrinsics K;
  EXPECT_TRUE(insideImage(K, {0, 0}));
  EXPECT_FALSE(insideImage(K, {512, 10}));
  EXPECT_FALSE(insideImage(K, {-0.1, 10}));
  EXPECT_FALSE(insideImage(K, {5, 5}, 6.0));
}

TEST(Pinhole, ValidationNamesTheProblem) {
  Intrinsics K;
  EXPECT_FALSE(K.validate());
  K.alpha_x = -1;
  ASSERT_TRUE(K.validate());
  EXPECT_NE(K.validate()->find("focal"), std::string::npos);
  K.alpha_x = std::nan("");
  EXPECT_TRUE(K.validate());
}

}  // namespace
}  // namespace seahold::camera
