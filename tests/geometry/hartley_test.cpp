#include "seahold/geometry/hartley.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "seahold/core/random.hpp"

namespace seahold::geometry {
namespace {

TEST(Hartley, CentresAndScalesToMeanDistanceSqrt2) {
  Rng rng(7);
  std::vector<Vec2> pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(rng.uniform(100, 400), rng.uniform(50, 300));
  const auto T = hartleyTransform(pts);
  ASSERT_TRUE(T);
  Vec2 c = Vec2::Zero();
  double mean = 0.0;
  for (const Vec2& p : pts) {
    const Vec2 q = T->apply(p);
    c += q;
    mean += q.norm();
    EXPECT_NEAR((T->T() * p.homogeneous()).hnormalized().x(), q.x(), 1e-12);
  }
  EXPECT_NEAR(c.norm() / 20.0, 0.0, 1e-12);
  EXPECT_NEAR(mean / 20.0, std::sqrt(2.0), 1e-12);
  EXPECT_TRUE((T->T() * T->Tinv()).isApprox(Mat3::Identity(), 1e-14));
  const std::vector<Vec2> same(5, Vec2(1.0, 2.0));
  EXPECT_FALSE(hartleyTransform(same));
}

TEST(Hartley, RefusesEmptyAndNonFiniteSets) {
  EXPECT_FALSE(hartleyTransform({}));
  const std::vector<Vec2> bad = {Vec2(0, 0), Vec2(1, std::numeric_limits<double>::quiet_NaN())};
  EXPECT_FALSE(hartleyTransform(bad));
}

}  // namespace
}  // namespace seahold::geometry
