#include "seahold/geometry/depth_ratio.hpp"

#include <gtest/gtest.h>

#include "scene_fixture.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/tsai_decomposition.hpp"

namespace seahold::geometry {
namespace {

TEST(DepthRatio, MatchesTrueDepthsForEveryPoint) {
  Rng rng(66);
  for (int k = 0; k < 300; ++k) {
    const auto s = test::randomPlanarScene(rng, 8);
    const auto fit = fitHomographyDlt(s.m_d, s.m_c);
    ASSERT_TRUE(fit);
    const auto m = selectMotion(decomposeHomographyTsai(fit->H).value(), s.m_d, s.n_d);
    ASSERT_TRUE(m);
    for (std::size_t i = 0; i < s.m_d.size(); ++i) {
      const auto ratio = depthRatio(fit->H, m->cRd, m->n_d, s.m_d[i], s.m_c[i]);  // (6.6)
      ASSERT_TRUE(ratio);
      EXPECT_NEAR(*ratio, s.Z_c[i] / s.Z_d[i], 1e-9 * s.Z_c[i] / s.Z_d[i]);
      const auto rho = depthOverDesiredDistance(fit->H, m->cRd, m->n_d, s.m_c[i]);  // (6.13)
      ASSERT_TRUE(rho);
      EXPECT_NEAR(*rho * s.d, s.Z_c[i], 1e-9 * s.Z_c[i]);
    }
  }
}

TEST(DepthRatio, UsesTheCurrentFrameNormal) {
  // A11: with a rotated camera the desired-frame normal in the denominator gives the wrong ratio.
  test::TwoViews s;
  s.n_d = Vec3::UnitZ();
  s.d = 3.0;
  s.cRd = rotationFromThetaU(Vec3(0.0, 0.4, 0.0));
  s.ctd = Vec3(0.2, -0.1, 0.3);
  Rng rng(1);
  test::pointsOnPlane(s, rng, 4);
  ASSERT_TRUE(test::project(s));
  const Mat3 H = homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d);
  const auto right = depthRatio(H, s.cRd, s.n_d, s.m_d[0], s.m_c[0]);
  ASSERT_TRUE(right);
  EXPECT_NEAR(*right, s.Z_c[0] / s.Z_d[0], 1e-12);
  const double wrong = H.determinant() * s.n_d.dot(s.m_d[0].homogeneous()) / s.n_d.dot(s.m_c[0].homogeneous());
  EXPECT_GT(std::abs(wrong - *right), 1e-2);
}

TEST(DepthRatio, PointBehindACameraHasNoRatio) {
  const Mat3 H = Mat3::Identity();
  const Vec3 n_d = Vec3::UnitZ();
  // n^T m~ = 1 for every finite point with n = +Z; a normal facing away gives a negative one.
  EXPECT_FALSE(depthRatio(H, Mat3::Identity(), -n_d, Vec2(0.1, 0.1), Vec2(0.1, 0.1)));
  EXPECT_FALSE(depthOverDesiredDistance(H, Mat3::Identity(), -n_d, Vec2(0.1, 0.1)));
  EXPECT_FALSE(depthRatio(-H, Mat3::Identity(), n_d, Vec2(0.1, 0.1), Vec2(0.1, 0.1)));
  const auto one = depthRatio(H, Mat3::Identity(), n_d, Vec2(0.1, 0.1), Vec2(0.1, 0.1));
  ASSERT_TRUE(one);
  EXPECT_DOUBLE_EQ(*one, 1.0);
}

}  // namespace
}  // namespace seahold::geometry
