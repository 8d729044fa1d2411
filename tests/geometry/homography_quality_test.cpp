#include "seahold/geometry/homography_quality.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "seahold/core/random.hpp"

namespace seahold::geometry {
namespace {

constexpr int kW = 640, kH = 480;

Vec2 apply(const Mat3& H, const Vec2& p) { return (H * p.homogeneous()).hnormalized(); }

Mat3 someHomography() {
  Mat3 H;
  H << 0.98, -0.05, 12.0, 0.04, 1.01, -7.0, 2e-5, -1e-5, 1.0;
  return H;
}

/// n points uniform in the rectangle [x0, x0 + w] x [y0, y0 + h], and their images by H.
void pointsIn(Rng& rng, int n, double x0, double y0, double w, double h, const Mat3& H, std::vector<Vec2>& d,
              std::vector<Vec2>& c) {
  d.clear();
  c.clear();
  for (int i = 0; i < n; ++i) {
    d.emplace_back(x0 + rng.uniform(0.0, w), y0 + rng.uniform(0.0, h));
    c.push_back(apply(H, d.back()));
  }
}

TEST(ConvexHullArea, ClosedForms) {
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5, 1.5}};
  EXPECT_DOUBLE_EQ(convexHullArea(square), 4.0);
  const std::vector<Vec2> triangle{{0, 0}, {4, 0}, {0, 3}};
  EXPECT_DOUBLE_EQ(convexHullArea(triangle), 6.0);
  const std::vector<Vec2> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_DOUBLE_EQ(convexHullArea(line), 0.0);
  EXPECT_DOUBLE_EQ(convexHullArea(std::vector<Vec2>{{0, 0}, {1, 0}}), 0.0);
}

TEST(DltConditionNumber, FiniteForSpreadPointsInfiniteForDegenerate) {
  Rng rng = Rng::stream(1, "quality");
  std::vector<Vec2> d, c;
  pointsIn(rng, 30, 0, 0, kW, kH, someHomography(), d, c);
  const double spread = dltConditionNumber(d, c);
  EXPECT_GT(spread, 1.0);
  EXPECT_LT(spread, 1e3);
  // Nearly collinear: the same points squeezed into a 0.01 px band about a line.
  std::vector<Vec2> dl, cl;
  for (int i = 0; i < 30; ++i) {
    dl.emplace_back(20.0 * i, 100.0 + 0.01 * rng.uniform(-1.0, 1.0));
    cl.push_back(apply(someHomography(), dl.back()));
  }
  EXPECT_GT(dltConditionNumber(dl, cl), 100 * spread);
  const std::vector<Vec2> three{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_TRUE(std::isinf(dltConditionNumber(three, three)));
  const std::vector<Vec2> same(6, Vec2(3, 4));
  EXPECT_TRUE(std::isinf(dltConditionNumber(same, same)));
}

TEST(CheckHomography, AcceptsASpreadExactSet) {
  Rng rng = Rng::stream(2, "quality");
  std::vector<Vec2> d, c;
  const Mat3 H = someHomography();
  pointsIn(rng, 40, 0, 0, kW, kH, H, d, c);
  const auto q = checkHomography(H, d, c, kW, kH, {});
  EXPECT_TRUE(q.ok()) << q.message;
  EXPECT_GT(q.hull_fraction, 0.5);
  EXPECT_EQ(q.num_inliers, 40);
}

TEST(CheckHomography, RefusesTooFewInliers) {
  Rng rng = Rng::stream(3, "quality");
  std::vector<Vec2> d, c;
  pointsIn(rng, 5, 0, 0, kW, kH, someHomography(), d, c);
  const auto q = checkHomography(someHomography(), d, c, kW, kH, {});
  EXPECT_EQ(q.reason, NoEstimateReason::TooFewInliers);
  EXPECT_FALSE(q.message.empty());
}

TEST(CheckHomography, RefusesAClusterAndALine) {
  Rng rng = Rng::stream(4, "quality");
  std::vector<Vec2> d, c;
  // 20 points in a 15 x 15 px patch: 0.07 % of the image.
  pointsIn(rng, 20, 300, 200, 15, 15, someHomography(), d, c);
  EXPECT_EQ(checkHomography(someHomography(), d, c, kW, kH, {}).reason, NoEstimateReason::TooLittleSpread);
  // 20 points along a 600 px long, 2 px wide strip: area 0.4 % but elongated.
  pointsIn(rng, 20, 20, 200, 600, 2, someHomography(), d, c);
  const auto q = checkHomography(someHomography(), d, c, kW, kH, {.min_hull_fraction = 1e-4});
  EXPECT_EQ(q.reason, NoEstimateReason::TooLittleSpread) << q.aspect;
}

TEST(CheckHomography, RefusesAnIllConditionedSystem) {
  Rng rng = Rng::stream(5, "quality");
  std::vector<Vec2> d, c;
  pointsIn(rng, 30, 0, 0, kW, kH, someHomography(), d, c);
  const auto q = checkHomography(someHomography(), d, c, kW, kH, {});
  ASSERT_TRUE(q.ok());
  // The same set with a bound below its own condition number is refused for that reason.
  const auto tight = checkHomography(someHomography(), d, c, kW, kH, {.max_condition = 0.5 * q.condition});
  EXPECT_EQ(tight.reason, NoEstimateReason::IllConditioned);
}

TEST(CheckHomography, RefusesAJumpBeyondTheBasin) {
  Rng rng = Rng::stream(6, "quality");
  std::vector<Vec2> d, c;
  const Mat3 H = someHomography();
  Mat3 jump = Mat3::Identity();
  jump(0, 2) = 30.0;  // the current image shifted by 30 px
  const Mat3 H2 = jump * H;
  pointsIn(rng, 30, 0, 0, kW, kH, H2, d, c);
  const HomographyQualityOptions o{.basin_px = 20.0};
  const auto q = checkHomography(H2, d, c, kW, kH, o, H, 1);
  EXPECT_EQ(q.reason, NoEstimateReason::InconsistentMotion);
  EXPECT_NEAR(q.motion_change_px, 30.0, 1e-9);
  // Two frames since the last estimate: a 40 px basin holds a 30 px move.
  EXPECT_TRUE(checkHomography(H2, d, c, kW, kH, o, H, 2).ok());
  // Without a basin the test is off.
  EXPECT_TRUE(checkHomography(H2, d, c, kW, kH, {}, H, 1).ok());
}

TEST(CheckHomography, RefusesNonFiniteInput) {
  Rng rng = Rng::stream(7, "quality");
  std::vector<Vec2> d, c;
  pointsIn(rng, 30, 0, 0, kW, kH, someHomography(), d, c);
  c[3].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(checkHomography(someHomography(), d, c, kW, kH, {}).reason, NoEstimateReason::FitFailed);
}

TEST(HomographyQualityOptions, Validate) {
  EXPECT_FALSE(HomographyQualityOptions{}.validate());
  EXPECT_TRUE(HomographyQualityOptions{.min_inliers = 3}.validate());
  EXPECT_TRUE(HomographyQualityOptions{.min_hull_fraction = 0.0}.validate());
  EXPECT_TRUE(HomographyQualityOptions{.max_condition = std::numeric_limits<double>::infinity()}.validate());
  EXPECT_TRUE(HomographyQualityOptions{.basin_px = -1}.validate());
  EXPECT_EQ(toString(NoEstimateReason::TooLittleSpread), "too_little_spread");
}

}  // namespace
}  // namespace seahold::geometry
