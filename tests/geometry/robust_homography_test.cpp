#include "seahold/geometry/robust_homography.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "scene_fixture.hpp"

namespace seahold::geometry {
namespace {

struct Contaminated {
  test::TwoViews scene;
  std::vector<Vec2> m_c;              // with outliers
  std::vector<std::uint8_t> outlier;  // truth
};

/// Replaces a fraction of the current points by gross outliers, at least 0.05 (40 px) from
/// where the plane would put them.
Contaminated contaminate(Rng& rng, int n, double fraction, double noise_sd) {
  Contaminated c;
  c.scene = test::randomPlanarScene(rng, n);
  c.m_c = c.scene.m_c;
  c.outlier.assign(static_cast<std::size_t>(n), 0);
  const int bad = static_cast<int>(std::round(fraction * n));
  for (int k = 0; k < bad; ++k) c.outlier[static_cast<std::size_t>(k * n / bad)] = 1;
  for (int i = 0; i < n; ++i) {
    Vec2& m = c.m_c[static_cast<std::size_t>(i)];
    if (c.outlier[static_cast<std::size_t>(i)]) {
      Vec2 jump;
      do jump = Vec2(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4));
      while (jump.norm() < 0.05);
      m += jump;
    } else {
      m += Vec2(rng.normal(0.0, noise_sd), rng.normal(0.0, noise_sd));
    }
  }
  return c;
}

Mat3 trueH(const test::TwoViews& s) { return homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d); }

void expectRecovers(RobustMethod method, double noise_sd, double h_tol) {
  Rng scenes(31);
  for (int k = 0; k < 100; ++k) {
    const auto c = contaminate(scenes, 40, 0.3, noise_sd);
    Rng rng(1000 + k);
    const auto fit = fitHomographyRobust(c.scene.m_d, c.m_c, rng, {.method = method});
    ASSERT_TRUE(fit) << k << " " << fit.message();
    EXPECT_LT((fit->H - trueH(c.scene)).cwiseAbs().maxCoeff(), h_tol) << k;
    ASSERT_EQ(fit->inlier.size(), c.outlier.size());
    int wrong = 0;
    for (std::size_t i = 0; i < c.outlier.size(); ++i) wrong += (fit->inlier[i] == c.outlier[i]);
    EXPECT_EQ(wrong, 0) << "scene " << k << ": points flagged wrongly";
    EXPECT_EQ(fit->num_inliers, 28);
    EXPECT_LE(fit->rms_inlier_error, 3.0 * noise_sd + 1e-12);
  }
}

TEST(RobustHomography, RansacRecoversExactHomographyWith30PercentOutliers) { expectRecovers(RobustMethod::Ransac, 0.0, 1e-9); }
TEST(RobustHomography, RansacWithNoisyInliers) { expectRecovers(RobustMethod::Ransac, 0.5 / 800.0, 2e-2); }
TEST(RobustHomography, LMedSRecoversExactHomographyWith30PercentOutliers) { expectRecovers(RobustMethod::LMedS, 0.0, 1e-9); }
TEST(RobustHomography, LMedSWithNoisyInliers) { expectRecovers(RobustMethod::LMedS, 0.5 / 800.0, 2e-2); }

TEST(RobustHomography, SameSeedSameResult) {
  Rng scenes(5);
  const auto c = contaminate(scenes, 30, 0.3, 1e-3);
  Rng a(77), b(77);
  const auto fa = fitHomographyRobust(c.scene.m_d, c.m_c, a);
  const auto fb = fitHomographyRobust(c.scene.m_d, c.m_c, b);
  ASSERT_TRUE(fa && fb);
  EXPECT_EQ(fa->H, fb->H);
  EXPECT_EQ(fa->inlier, fb->inlier);
  EXPECT_EQ(fa->iterations, fb->iterations);
}

TEST(RobustHomography, FlagsTheSameOutliersAsOpenCv) {
  Rng scenes(17);
  for (int k = 0; k < 20; ++k) {
    const auto c = contaminate(scenes, 40, 0.3, 0.0);
    std::vector<cv::Point2d> pd, pc;
    for (std::size_t i = 0; i < c.m_c.size(); ++i) {
      pd.emplace_back(c.scene.m_d[i].x(), c.scene.m_d[i].y());
      pc.emplace_back(c.m_c[i].x(), c.m_c[i].y());
    }
    std::vector<unsigned char> mask;
    cv::findHomography(pd, pc, cv::RANSAC, 0.005, mask);
    Rng rng(k);
    const auto fit = fitHomographyRobust(c.scene.m_d, c.m_c, rng);
    ASSERT_TRUE(fit);
    for (std::size_t i = 0; i < mask.size(); ++i) EXPECT_EQ(fit->inlier[i] != 0, mask[i] != 0) << k << " " << i;
  }
}

TEST(RobustHomography, TooFewPointsAndNonFiniteFail) {
  Rng rng(1);
  const auto s = test::randomPlanarScene(rng, 6);
  const std::span<const Vec2> d3(s.m_d.data(), 3), c3(s.m_c.data(), 3);
  EXPECT_EQ(fitHomographyRobust(d3, c3, rng).failure(), core::Failure::TooFewPoints);
  auto mc = s.m_c;
  mc[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fitHomographyRobust(s.m_d, mc, rng).failure(), core::Failure::NonFiniteInput);
}

TEST(RobustHomography, CollinearPointsFail) {
  std::vector<Vec2> md, mc;
  for (int i = 0; i < 10; ++i) {
    md.emplace_back(0.05 * i, 0.02 * i);
    mc.emplace_back(0.05 * i + 0.01, 0.02 * i);
  }
  Rng rng(2);
  const auto fit = fitHomographyRobust(md, mc, rng);
  EXPECT_FALSE(fit);
  EXPECT_EQ(fit.failure(), core::Failure::DegenerateConfiguration);
}

TEST(RobustHomography, TooFewInliersFail) {
  Rng scenes(9);
  const auto c = contaminate(scenes, 20, 0.3, 0.0);
  Rng rng(3);
  const auto fit = fitHomographyRobust(c.scene.m_d, c.m_c, rng, {.min_inliers = 18});
  EXPECT_FALSE(fit);
  EXPECT_EQ(fit.failure(), core::Failure::TooFewInliers);
}

TEST(RobustHomography, OptionsValidate) {
  EXPECT_FALSE(RobustHomographyOptions{}.validate());
  EXPECT_TRUE(RobustHomographyOptions{.inlier_threshold = 0.0}.validate());
  EXPECT_TRUE(RobustHomographyOptions{.min_inliers = 3}.validate());
  EXPECT_TRUE(RobustHomographyOptions{.confidence = 1.0}.validate());
}

}  // namespace
}  // namespace seahold::geometry
