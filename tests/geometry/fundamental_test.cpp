#include "seahold/geometry/fundamental.hpp"

#include <cmath>
#include <limits>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "scene_fixture.hpp"
#include "seahold/camera/pinhole.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::geometry {
namespace {

/// Distance between two matrices defined up to scale and sign.
double projectiveDistance(const Mat3& A, const Mat3& B) {
  const Mat3 a = A / A.norm(), b = B / B.norm();
  return std::min((a - b).norm(), (a + b).norm());
}

Mat3 trueE(const test::TwoViews& s) { return skew(s.ctd) * s.cRd; }  // (4.22)

std::vector<Vec2> toPixels(const camera::Intrinsics& K, const std::vector<Vec2>& m) {
  std::vector<Vec2> p;
  for (const Vec2& x : m) p.push_back(camera::pixelFromNormalised(K, x));
  return p;
}

TEST(Fundamental, EightPointRecoversEssentialAndMotion) {
  Rng rng(88);
  const camera::Intrinsics K;
  for (int k = 0; k < 300; ++k) {
    const int n = 8 + k % 43;
    const auto s = test::randomGeneralScene(rng, n);
    const auto pd = toPixels(K, s.m_d), pc = toPixels(K, s.m_c);
    const auto fit = fitFundamental8Point(pd, pc);
    ASSERT_TRUE(fit) << k << " " << fit.message();
    EXPECT_NEAR(fit->F.norm(), 1.0, 1e-12);
    EXPECT_LT(std::abs(fit->F.determinant()), 1e-12);  // rank 2 (4.16)
    EXPECT_LT(fit->rms_sampson, 1e-8);                 // pixels
    const Mat3 E = essentialFromFundamental(fit->F, K.A());  // (4.21)
    EXPECT_LT(projectiveDistance(E, trueE(s)), 1e-8) << k;
    const auto motion = motionFromEssential(projectToEssential(E), s.m_d, s.m_c);
    ASSERT_TRUE(motion);
    EXPECT_EQ(motion->num_in_front, n);
    EXPECT_LT((motion->cRd - s.cRd).cwiseAbs().maxCoeff(), 1e-8) << k;
    EXPECT_LT((motion->ctd_direction - s.ctd.normalized()).norm(), 1e-8) << k;
  }
}

TEST(Fundamental, EssentialDirectlyFromNormalisedPoints) {
  Rng rng(89);
  for (int k = 0; k < 100; ++k) {
    const auto s = test::randomGeneralScene(rng, 12);
    const auto E = fitEssential8Point(s.m_d, s.m_c);
    ASSERT_TRUE(E);
    const Eigen::JacobiSVD<Mat3> svd(*E);
    EXPECT_NEAR(svd.singularValues()(0), svd.singularValues()(1), 1e-12);
    EXPECT_NEAR(svd.singularValues()(2), 0.0, 1e-12);
    EXPECT_LT(projectiveDistance(*E, trueE(s)), 1e-8);
    for (std::size_t i = 0; i < s.m_d.size(); ++i)  // (4.20)
      EXPECT_NEAR(s.m_c[i].homogeneous().dot(*E * s.m_d[i].homogeneous()), 0.0, 1e-10);
  }
}

TEST(Fundamental, AgreesWithOpenCvEightPoint) {
  Rng rng(90);
  double worst_cv = 0.0;
  const camera::Intrinsics K;
  for (int k = 0; k < 100; ++k) {
    const auto s = test::randomGeneralScene(rng, 8 + k % 20);
    auto pd = toPixels(K, s.m_d), pc = toPixels(K, s.m_c);
    const bool noisy = k % 2 == 1;
    if (noisy)
      for (auto* set : {&pd, &pc})
        for (Vec2& p : *set) p += Vec2(rng.normal(0.0, 0.5), rng.normal(0.0, 0.5));
    std::vector<cv::Point2d> a, b;
    for (std::size_t i = 0; i < pd.size(); ++i) {
      a.emplace_back(pd[i].x(), pd[i].y());
      b.emplace_back(pc[i].x(), pc[i].y());
    }
    const cv::Mat Fcv = cv::findFundamentalMat(a, b, cv::FM_8POINT);
    ASSERT_FALSE(Fcv.empty());
    Mat3 F_cv;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) F_cv(r, c) = Fcv.at<double>(r, c);
    const auto fit = fitFundamental8Point(pd, pc);
    ASSERT_TRUE(fit);
    const Mat3 F_true = K.Ainv().transpose() * trueE(s) * K.Ainv();
    if (noisy) {
      // The same algorithm on the same pixels gives the same least-squares F.
      EXPECT_LT(projectiveDistance(fit->F, F_cv), 1e-6) << k;
    } else {
      // Exact points: ours is exact to rounding; OpenCV's solver is good to about 1e-5 here.
      EXPECT_LT(projectiveDistance(fit->F, F_true), 1e-11) << k;
      EXPECT_LT(projectiveDistance(fit->F, F_cv), 1e-4) << k;
      worst_cv = std::max(worst_cv, projectiveDistance(F_cv, F_true));
    }
  }
  std::cout << "OpenCV FM_8POINT on exact points: worst distance to the true F " << worst_cv << "\n";
}

TEST(Fundamental, PlanarScenesAndPureRotationsAreDegenerate) {
  Rng rng(91);
  const auto planar = test::randomPlanarScene(rng, 20);
  auto fit = fitFundamental8Point(planar.m_d, planar.m_c);
  EXPECT_FALSE(fit);
  EXPECT_EQ(fit.failure(), core::Failure::DegenerateConfiguration);

  auto rot = test::randomGeneralScene(rng, 20);
  rot.ctd.setZero();
  ASSERT_TRUE(test::project(rot));
  fit = fitFundamental8Point(rot.m_d, rot.m_c);
  EXPECT_FALSE(fit);
  EXPECT_EQ(fit.failure(), core::Failure::DegenerateConfiguration);
}

TEST(Fundamental, TooFewOrNonFinitePointsFail) {
  Rng rng(92);
  auto s = test::randomGeneralScene(rng, 8);
  const std::span<const Vec2> d7(s.m_d.data(), 7), c7(s.m_c.data(), 7);
  EXPECT_EQ(fitFundamental8Point(d7, c7).failure(), core::Failure::TooFewPoints);
  EXPECT_EQ(fitEssential8Point(d7, c7).failure(), core::Failure::TooFewPoints);
  s.m_d[4].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fitFundamental8Point(s.m_d, s.m_c).failure(), core::Failure::NonFiniteInput);
}

TEST(Fundamental, MotionFromEssentialRefusesBadInput) {
  const std::vector<Vec2> one = {Vec2(0.1, 0.1)};
  EXPECT_EQ(motionFromEssential(Mat3::Zero(), one, one).failure(), core::Failure::SingularMatrix);
  Mat3 E = skew(Vec3(1, 0, 0));
  E(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(motionFromEssential(E, one, one).failure(), core::Failure::NonFiniteInput);
  EXPECT_EQ(motionFromEssential(skew(Vec3(1, 0, 0)), {}, {}).failure(), core::Failure::TooFewPoints);
}

TEST(Fundamental, OptionsValidate) {
  EXPECT_FALSE(EpipolarFitOptions{}.validate());
  EXPECT_TRUE(EpipolarFitOptions{.min_singular_ratio = 1.5}.validate());
}

}  // namespace
}  // namespace seahold::geometry
