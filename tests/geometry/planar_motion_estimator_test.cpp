#include "seahold/geometry/planar_motion_estimator.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "seahold/core/rotation.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/tsai_decomposition.hpp"

namespace seahold::geometry {
namespace {

/// Exact correspondences of the points m_d through the motion (cRd, t/d, n_d).
std::vector<Vec2> transfer(const Mat3& cRd, const Vec3& t, const Vec3& n, const std::vector<Vec2>& m_d) {
  const Mat3 H = homographyFromMotion(cRd, t, n);
  std::vector<Vec2> m_c;
  for (const Vec2& m : m_d) m_c.push_back(transferPoint(H, m));
  return m_c;
}

std::vector<Vec2> grid(double half_width, int per_side) {
  std::vector<Vec2> m;
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j)
      m.emplace_back(-half_width + 2 * half_width * i / (per_side - 1), -half_width + 2 * half_width * j / (per_side - 1));
  return m;
}

TEST(PlanarMotionEstimator, RecoversTheMotionAndTheDepthRatioOfExactPoints) {
  // A plane tilted 20 deg, a motion of 0.1 rad and 0.2 d: cRd, n_d and Z/Z* of (6.6) against
  // the scene's own values.
  const Vec3 n(std::sin(0.35), 0.0, std::cos(0.35));
  const Mat3 R = rotationFromThetaU(Vec3(0.03, -0.05, 0.08));
  const Vec3 t(0.12, -0.08, 0.1);
  const auto m_d = grid(0.3, 4);
  const auto m_c = transfer(R, t, n, m_d);
  PlanarMotionEstimator est({.n_star = Vec3::UnitZ()});
  Rng rng(1);
  const auto r = est.estimate(m_d, m_c, m_d[5], m_c[5], rng);
  ASSERT_TRUE(r) << r.message();
  EXPECT_LT((r->motion.cRd - R).norm(), 1e-9);
  EXPECT_LT((r->motion.n_d - n).norm(), 1e-9);
  // Z_d = d / n^T m~_d; Z_c = (n^T m~_d)^-1 d (H m~_d)_3 with H unscaled = R + t n^T.
  const Vec3 md = m_d[5].homogeneous();
  const double Z_ratio = (R * md + t * n.dot(md))(2);  // Z_c / Z_d
  EXPECT_NEAR(r->Z_ratio, Z_ratio, 1e-9);
  EXPECT_NEAR(r->det_H, (R + t * n.transpose()).determinant(), 1e-9);
}

TEST(PlanarMotionEstimator, AgreesWithOpenCvOnNoisyPoints) {
  // OpenCV as the oracle: cv::findHomography (least squares on all points) for H, and
  // cv::decomposeHomographyMat (same convention, H = R + t n^T) for the motion: the estimate
  // must be one of OpenCV's solutions of OpenCV's own H, to the difference of the two fits.
  Rng rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 n = Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 1.0).normalized();
    const Mat3 R = rotationFromThetaU(Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.3, 0.3)));
    const Vec3 t(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1));
    const auto m_d = grid(0.3, 5);
    auto m_c = transfer(R, t, n, m_d);
    for (Vec2& m : m_c) m += Vec2(rng.normal(0.0, 1e-4), rng.normal(0.0, 1e-4));
    PlanarMotionEstimator est({.n_star = n});
    const auto r = est.estimate(m_d, m_c, m_d[12], m_c[12], rng);
    ASSERT_TRUE(r) << trial << ": " << r.message();

    std::vector<cv::Point2d> src, dst;
    for (std::size_t i = 0; i < m_d.size(); ++i) src.emplace_back(m_d[i].x(), m_d[i].y()), dst.emplace_back(m_c[i].x(), m_c[i].y());
    const cv::Mat Hcv = cv::findHomography(src, dst, 0);
    ASSERT_FALSE(Hcv.empty());
    Mat3 H_cv;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) H_cv(a, b) = Hcv.at<double>(a, b);
    const Mat3 H_ours = r->H / r->H.norm() * (H_cv(2, 2) > 0 == r->H(2, 2) > 0 ? 1.0 : -1.0);
    // Two consistent fits of the same noisy points (Hartley-normalised DLT; OpenCV's least
    // squares with refinement) each err by about sigma / (sqrt(N) r) = 1e-4 / (5 x 0.24) ~ 1e-4
    // in H; they differ by less.
    EXPECT_LT((H_ours - H_cv / H_cv.norm()).norm(), 1e-4) << trial;

    std::vector<cv::Mat> Rs, ts, ns;
    cv::decomposeHomographyMat(Hcv, cv::Mat::eye(3, 3, CV_64F), Rs, ts, ns);
    double best = 1e9;
    for (std::size_t k = 0; k < Rs.size(); ++k) {
      Mat3 Rk;
      Vec3 nk;
      for (int a = 0; a < 3; ++a) {
        nk(a) = ns[k].at<double>(a);
        for (int b = 0; b < 3; ++b) Rk(a, b) = Rs[k].at<double>(a, b);
      }
      best = std::min(best, (Rk - r->motion.cRd).norm() + (nk - r->motion.n_d).norm());
    }
    EXPECT_LT(best, 1e-3) << trial;
    // And the truth, to the noise.
    EXPECT_LT((r->motion.cRd - R).norm(), 1e-2) << trial;
  }
}

TEST(PlanarMotionEstimator, FailsWhenEveryDecompositionPutsAPointBehindACamera) {
  // A plane tilted 50 deg about y and a point at x = -2 (63 deg off axis on the far side):
  // n^T m~ < 0 there, so the true decomposition puts it behind D; its mirror (-n) puts the
  // others behind, and the second pair's normal (near the direction of t, 70 deg off axis)
  // has points on both sides too. Exact data: no noise can excuse it.
  const Vec3 n(std::sin(0.87), 0.0, std::cos(0.87));
  const Mat3 R = rotationFromThetaU(Vec3(0.02, 0.01, 0.05));
  const Vec3 t(0.3, 0.1, 0.1);
  const std::vector<Vec2> m_d{{-2.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}, {0.5, 0.5}, {-0.5, 0.3}};
  const auto m_c = transfer(R, t, n, m_d);
  // The premise: Tsai's candidates exist and none passes A11's test.
  const auto fit = fitHomographyDlt(m_d, m_c);
  ASSERT_TRUE(fit);
  const auto tsai = decomposeHomographyTsai(fit->H);
  ASSERT_TRUE(tsai);
  ASSERT_EQ(tsai->count, 4);
  ASSERT_FALSE(selectMotion(*tsai, m_d, Vec3::UnitZ()));

  PlanarMotionEstimator est({});
  Rng rng(1);
  const auto r = est.estimate(m_d, m_c, m_d[4], m_c[4], rng);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.failure(), core::Failure::NoValidSolution);
  EXPECT_NE(std::string(r.message()).find("in front"), std::string::npos);
}

TEST(PlanarMotionEstimator, TranslationResolvedAgainstTheFitNoise) {
  // 25 points of spread 0.2 with 1e-3 of transfer noise: a fit error ||E|| ~ 2e-3 / (5 x 0.2)
  // = 2e-3, so gaps below 6 ||E|| = 1.2e-2 are noise.
  const double spread = 0.2, rms = 1e-3 * std::sqrt(1.0 - 4.0 / 25.0);
  EXPECT_FALSE(translationResolved(Vec3(1.005, 1.0, 0.997), rms, 25, spread));
  EXPECT_TRUE(translationResolved(Vec3(1.05, 1.0, 0.98), rms, 25, spread));
  // An exact fit (no residual) resolves any gap.
  EXPECT_TRUE(translationResolved(Vec3(1.0 + 1e-12, 1.0, 1.0), 0.0, 25, spread));
  EXPECT_TRUE(translationResolved(Vec3(1.005, 1.0, 0.997), rms, 4, spread));
}

TEST(PlanarMotionEstimator, NoisyPointsOnStationKeepEveryPointInFrontOrThePriorNormal) {
  // On station (t/d = 1e-5, far below the noise), pixel-level noise makes the case-1 normal
  // noise. Each estimate must either put every point in front of D (A11) or, when no candidate
  // does, report the prior normal (case 3); it must never fail or pick a candidate with a
  // point behind.
  const Vec3 n = Vec3::UnitZ();
  const Mat3 R = rotationFromThetaU(Vec3(0.002, -0.001, 0.01));
  const Vec3 t(1e-5, -1e-5, 1e-5);
  const auto m_d = grid(0.3, 5);
  const auto exact = transfer(R, t, n, m_d);
  int unobservable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Rng rng(static_cast<std::uint64_t>(trial) + 1);
    std::vector<Vec2> m_c = exact;
    for (Vec2& m : m_c) m += Vec2(rng.normal(0.0, 2e-3), rng.normal(0.0, 2e-3));
    const Vec3 prior(0.0, 0.0, 1.0);
    PlanarMotionEstimator est({.n_star = prior});
    const auto r = est.estimate(m_d, m_c, m_d[12], m_c[12], rng);
    ASSERT_TRUE(r) << "trial " << trial << ": " << r.message();
    const Vec3& nd = r->motion.n_d;
    if (nd == prior) {
      ++unobservable;
      continue;
    }
    for (const Vec2& m : m_d) EXPECT_GT(nd.dot(m.homogeneous()), 0.0) << "trial " << trial;
  }
  // The premise: noise does make every candidate fail in some trials.
  EXPECT_GT(unobservable, 0);
}

}  // namespace
}  // namespace seahold::geometry
