#include "seahold/geometry/homography.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "scene_fixture.hpp"
#include "seahold/camera/pinhole.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::geometry {
namespace {

using test::randomPlanarScene;

Mat3 trueH(const test::TwoViews& s) { return homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d); }

TEST(Homography, FromMotionHasUnitMiddleSingularValueAndDetEqualsDistanceRatio) {
  Rng rng(11);
  for (int k = 0; k < 200; ++k) {
    const auto s = randomPlanarScene(rng, 4);
    const Mat3 H = trueH(s);
    const Eigen::JacobiSVD<Mat3> svd(H);
    EXPECT_NEAR(svd.singularValues()(1), 1.0, 1e-12);
    const double d_c = s.d + (s.cRd * s.n_d).dot(s.ctd);  // n_c^T X_c = d_c
    EXPECT_NEAR(H.determinant(), d_c / s.d, 1e-12);
  }
}

TEST(Homography, ExactPointsGiveExactHomography) {
  Rng rng(2024);
  std::vector<double> errors;
  for (int k = 0; k < 500; ++k) {
    const int n = 4 + k % 47;
    const auto s = randomPlanarScene(rng, n);
    const auto fit = fitHomographyDlt(s.m_d, s.m_c);
    ASSERT_TRUE(fit) << k << " " << toString(fit.failure()) << ": " << fit.message();
    const Mat3 H = trueH(s);
    const double err = (fit->H - H).cwiseAbs().maxCoeff();
    errors.push_back(err);
    // Rounding grows with the square of the DLT system's condition number (normal equations):
    // a nearly collinear 4-point draw loses a few more digits than a spread one.
    EXPECT_LT(err, 1e-7) << "scene " << k << " n " << n;
    EXPECT_LT(fit->rms_transfer_error, 1e-8);
    EXPECT_EQ(fit->num_points, n);
    const double d_c = s.d + (s.cRd * s.n_d).dot(s.ctd);
    EXPECT_NEAR(fit->H.determinant(), d_c / s.d, 1e-7);  // A11
    for (std::size_t i = 0; i < s.m_d.size(); ++i)  // Z_c = Z_d (H m~_d)_3
      EXPECT_NEAR(fit->H.row(2).dot(s.m_d[i].homogeneous()) * s.Z_d[i], s.Z_c[i], 1e-8 * s.Z_c[i]);
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 1e-13);        // median: exact to rounding (A6)
  EXPECT_LT(errors[errors.size() * 99 / 100], 1e-10);
}

TEST(Homography, NormaliseRestoresScaleAndSign) {
  Rng rng(5);
  for (int k = 0; k < 50; ++k) {
    const auto s = randomPlanarScene(rng, 6);
    const Mat3 H = trueH(s);
    const double scale = (k % 2 ? -1.0 : 1.0) * rng.uniform(0.01, 100.0);
    EXPECT_TRUE(normaliseHomography(scale * H, s.m_d).isApprox(H, 1e-12));
    EXPECT_TRUE(normaliseHomography(scale * H).isApprox(H, 1e-12));  // det H = d_c / d > 0 here
  }
}

TEST(Homography, AgreesWithOpenCvOnPixels) {
  Rng rng(99);
  const camera::Intrinsics K;
  for (int k = 0; k < 50; ++k) {
    auto s = randomPlanarScene(rng, 12);
    std::vector<cv::Point2d> pd, pc;
    std::vector<Vec2> md, mc;
    for (std::size_t i = 0; i < s.m_d.size(); ++i) {
      // 0.3 px of noise so that both solve a least-squares problem
      Vec2 a = camera::pixelFromNormalised(K, s.m_d[i]) + Vec2(rng.normal(0, 0.3), rng.normal(0, 0.3));
      Vec2 b = camera::pixelFromNormalised(K, s.m_c[i]) + Vec2(rng.normal(0, 0.3), rng.normal(0, 0.3));
      pd.emplace_back(a.x(), a.y());
      pc.emplace_back(b.x(), b.y());
      md.push_back(camera::normalisedFromPixel(K, a));
      mc.push_back(camera::normalisedFromPixel(K, b));
    }
    const cv::Mat Hcv = cv::findHomography(pd, pc, 0);
    ASSERT_FALSE(Hcv.empty());
    Mat3 Hp;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Hp(r, c) = Hcv.at<double>(r, c);
    const Mat3 Hn_cv = normaliseHomography(K.Ainv() * Hp * K.A(), md);
    const auto fit = fitHomographyDlt(md, mc);
    ASSERT_TRUE(fit);
    // OpenCV refines the DLT by Levenberg-Marquardt on the transfer error: close, not equal. Both
    // estimate H from the same points with noise sigma_n = 0.3 px / 800 px = 3.75e-4 normalised,
    // each within a few sigma_n of the truth (measured difference up to 7.9e-4 = 2.1 sigma_n over
    // the 50 scenes), and sit near the same minimum of the transfer error, so their RMS errors
    // agree to 1 % of sigma_n.
    const double sigma_n = 0.3 / 800.0;
    EXPECT_LT((fit->H - Hn_cv).cwiseAbs().maxCoeff(), 5.0 * sigma_n) << k;
    EXPECT_LT(fit->rms_transfer_error, 3.0 / 800.0);
    EXPECT_LT(std::abs(fit->rms_transfer_error - rmsTransferError(Hn_cv, md, mc)), 0.01 * sigma_n);
  }
}

TEST(Homography, TooFewPointsFail) {
  Rng rng(1);
  const auto s = randomPlanarScene(rng, 3);
  const auto fit = fitHomographyDlt(s.m_d, s.m_c);
  EXPECT_FALSE(fit);
  EXPECT_EQ(fit.failure(), core::Failure::TooFewPoints);
  EXPECT_FALSE(fitHomographyDlt({}, {}));
}

TEST(Homography, CollinearPointsFail) {
  for (const int n : {4, 5, 10}) {
    std::vector<Vec2> md, mc;
    for (int i = 0; i < n; ++i) {
      const double u = -0.3 + 0.6 * i / (n - 1);
      md.emplace_back(u, 0.5 * u + 0.1);
      mc.emplace_back(1.1 * u + 0.02, 0.4 * u - 0.05);
    }
    const auto fit = fitHomographyDlt(md, mc);
    EXPECT_FALSE(fit) << n;
    EXPECT_EQ(fit.failure(), core::Failure::DegenerateConfiguration) << n;
  }
}

TEST(Homography, ThreeOfFourCollinearFails) {
  Rng rng(3);
  auto s = randomPlanarScene(rng, 4);
  // Move the third point of D onto the line through the first two, keeping it on the plane.
  const Vec3 X = s.X_d[0] + 0.37 * (s.X_d[1] - s.X_d[0]);
  s.X_d[2] = X;
  ASSERT_TRUE(test::project(s));
  const auto fit = fitHomographyDlt(s.m_d, s.m_c);
  EXPECT_FALSE(fit);
}

TEST(Homography, CoincidentPointsFail) {
  const std::vector<Vec2> md(6, Vec2(0.1, 0.2));
  const std::vector<Vec2> mc(6, Vec2(0.0, 0.1));
  const auto fit = fitHomographyDlt(md, mc);
  EXPECT_FALSE(fit);
  EXPECT_EQ(fit.failure(), core::Failure::DegenerateConfiguration);
}

TEST(Homography, NonFiniteInputFails) {
  Rng rng(4);
  auto s = randomPlanarScene(rng, 6);
  s.m_c[3].x() = std::numeric_limits<double>::quiet_NaN();
  auto fit = fitHomographyDlt(s.m_d, s.m_c);
  EXPECT_FALSE(fit);
  EXPECT_EQ(fit.failure(), core::Failure::NonFiniteInput);
  s.m_c[3].x() = 0.0;
  s.m_d[0].y() = std::numeric_limits<double>::infinity();
  fit = fitHomographyDlt(s.m_d, s.m_c);
  EXPECT_EQ(fit.failure(), core::Failure::NonFiniteInput);
  EXPECT_FALSE(fit.message().empty());
}

TEST(Homography, FailureHasNoValue) {
  const auto fit = fitHomographyDlt({}, {});
  EXPECT_FALSE(fit.has_value());
  EXPECT_THROW(fit.value(), std::logic_error);
}

TEST(Homography, OptionsValidate) {
  EXPECT_FALSE(HomographyFitOptions{}.validate());
  EXPECT_TRUE(HomographyFitOptions{.min_singular_ratio = 0.0}.validate());
  EXPECT_TRUE(HomographyFitOptions{.min_condition = 2.0}.validate());
}

}  // namespace
}  // namespace seahold::geometry
