#include "seahold/tracking/consistency.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "seahold/tracking/selection.hpp"
#include "texture.hpp"

namespace seahold::tracking {
namespace {

/// The texture under the affine map p -> A p + t (a point at p appears at A p + t).
cv::Mat warpedBy(const cv::Mat& texture, const Eigen::Matrix2d& A, const Vec2& t) {
  const cv::Mat M = (cv::Mat_<double>(2, 3) << A(0, 0), A(0, 1), t.x(), A(1, 0), A(1, 1), t.y());
  cv::Mat warped, out;
  cv::warpAffine(texture, warped, M, texture.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  warped.convertTo(out, CV_8U);
  return out;
}

}  // namespace

TEST(AffineFit, RecoversAKnownAffineMotionAndHasASmallResidual) {
  const cv::Mat texture = test::makeTexture({256, 256}, 31);
  const cv::Mat first = test::shifted(texture, 0, 0);
  Eigen::Matrix2d A;
  A << 1.03, -0.04, 0.05, 0.98;  // 3 % zoom, 2.6 deg rotation, shear
  const Vec2 t(2.1, -1.4);
  const cv::Mat current = warpedBy(texture, A, t);
  FeatureSelector selector;
  const auto features = selector.select(first, {.max_features = 20, .window = 21, .min_distance = 30.0});
  int n = 0;
  for (const auto& f : features) {
    if ((f.position_px.array() < 40.0).any() || (f.position_px.array() > 216.0).any()) continue;  // stays inside
    ++n;
    AffineTemplate tmpl;
    ASSERT_TRUE(makeAffineTemplate(first, f.position_px, 21, tmpl));
    const Vec2 truth = A * f.position_px + t;
    tmpl.d = truth + Vec2(0.3, -0.3);  // a translational estimate a little off
    const AffineFitResult fit = fitAffine(current, tmpl, {.window = 21, .max_iterations = 30, .epsilon = 1e-3});
    ASSERT_TRUE(fit.inside);
    EXPECT_TRUE(fit.converged);
    EXPECT_NEAR((tmpl.A - A).cwiseAbs().maxCoeff(), 0.0, 0.01);
    EXPECT_NEAR((tmpl.d - truth).norm(), 0.0, 0.05);
    EXPECT_LT(fit.rms_grey, 2.0);  // interpolation and 8-bit rounding only
    EXPECT_LT(fit.residual, 0.05);
  }
  EXPECT_GE(n, 5);
}

TEST(AffineFit, TemplateMatrixIsTheSixBySixOfEquation56) {
  const cv::Mat first = test::shifted(test::makeTexture({96, 96}, 32), 0, 0);
  AffineTemplate tmpl;
  ASSERT_TRUE(makeAffineTemplate(first, Vec2(48, 48), 9, tmpl));
  // T^-1 is symmetric positive definite, and its inverse's translational block is G of (5.7).
  const Eigen::Matrix<double, 6, 6> T = tmpl.T_inv.inverse();
  EXPECT_LT((T - T.transpose()).cwiseAbs().maxCoeff(), 1e-6 * T.cwiseAbs().maxCoeff());
  double g11 = 0;
  for (std::size_t k = 0; k < tmpl.grad_u.size(); ++k) g11 += tmpl.grad_u[k] * tmpl.grad_u[k];
  EXPECT_NEAR(T(4, 4), g11, 1e-6 * g11);
}

TEST(AffineFit, ChangedAppearanceGivesALargeResidual) {
  const cv::Mat texture = test::makeTexture({128, 128}, 33);
  const cv::Mat first = test::shifted(texture, 0, 0);
  cv::Mat current = first.clone();
  test::shifted(test::makeTexture({128, 128}, 34), 0, 0)(cv::Rect(40, 40, 40, 40)).copyTo(current(cv::Rect(40, 40, 40, 40)));
  AffineTemplate clean, corrupt;
  ASSERT_TRUE(makeAffineTemplate(first, Vec2(30, 90), 15, clean));
  ASSERT_TRUE(makeAffineTemplate(first, Vec2(60, 60), 15, corrupt));
  const AffineFitOptions options{.window = 15};
  EXPECT_LT(fitAffine(current, clean, options).residual, 0.05);
  EXPECT_GT(fitAffine(current, corrupt, options).residual, 0.5);
}

TEST(AffineFit, RefusesFlatWindowsAndReportsLeavingTheImage) {
  const cv::Mat flat(64, 64, CV_8UC1, cv::Scalar(50));
  AffineTemplate tmpl;
  EXPECT_FALSE(makeAffineTemplate(flat, Vec2(32, 32), 11, tmpl));
  EXPECT_FALSE(tmpl.valid);
  const cv::Mat first = test::shifted(test::makeTexture({64, 64}, 35), 0, 0);
  EXPECT_FALSE(makeAffineTemplate(first, Vec2(3, 32), 11, tmpl));
  ASSERT_TRUE(makeAffineTemplate(first, Vec2(32, 32), 11, tmpl));
  tmpl.d = Vec2(62, 32);
  EXPECT_FALSE(fitAffine(first, tmpl, {.window = 11}).inside);
}

}  // namespace seahold::tracking
