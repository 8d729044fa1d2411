#include "seahold/servo/interaction_matrix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scene_fixture.hpp"
#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/servo/task_function.hpp"

namespace seahold::servo {
namespace {

using test::measure;
using test::PlanarScene;
using test::se3Exp;

constexpr double kDt = 1e-6;  // s, the finite-difference step of the camera motion

Vec6 randomTwist(Rng& rng) {
  Vec6 nu;
  for (int i = 0; i < 6; ++i) nu[i] = rng.uniform(-1.0, 1.0);
  return nu;
}

Mat3 randomRotation(Rng& rng, double angle) {
  const Vec3 axis = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
  return rotationFromThetaU(angle * axis);
}

// (e(dt) - e(0)) / dt for the camera moved by exp(nu dt) in its own frame, against L nu.
void expectTaskJacobian(const PlanarScene& scene, const Pose& dMc, const TaskOptions& opt, const Vec6& nu) {
  const auto t0 = twoHalfDTask(measure(scene, dMc), opt);
  const auto t1 = twoHalfDTask(measure(scene, dMc * se3Exp(nu * kDt)), opt);
  ASSERT_TRUE(t0.has_value() && t1.has_value());
  const Vec6 fd = (t1->e - t0->e) / kDt;
  const Vec6 an = t0->L * nu;
  EXPECT_LT((fd - an).norm(), 2e-5 * (1.0 + an.norm())) << "fd " << fd.transpose() << "\nL nu " << an.transpose();
}

TEST(PointInteraction, MatchesFiniteDifferencesOfProjection) {
  Rng rng(11);
  for (int i = 0; i < 100; ++i) {
    const Vec3 X_c(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.5, 4.0));
    const Vec6 nu = randomTwist(rng);
    const Vec3 X_c1 = se3Exp(nu * kDt).inverse() * X_c;  // the fixed point seen from the moved camera
    const Vec2 fd = (X_c1.head<2>() / X_c1.z() - X_c.head<2>() / X_c.z()) / kDt;
    const Vec2 an = pointInteraction(X_c.x() / X_c.z(), X_c.y() / X_c.z(), X_c.z()) * nu;
    EXPECT_LT((fd - an).norm(), 1e-5 * (1.0 + an.norm()));
  }
}

TEST(PointInteraction, StackedRowsArePerPoint) {
  const std::vector<Vec2> s{{0.1, 0.2}, {-0.3, 0.05}};
  const std::vector<double> Z{2.0, 3.0};
  const MatX6 L = stackedPointInteraction(s, Z);
  ASSERT_EQ(L.rows(), 4);
  EXPECT_EQ(L.middleRows<2>(2), pointInteraction(-0.3, 0.05, 3.0));
}

TEST(CogInteraction, MatchesTranslationOfAFrontoParallelScene) {
  Rng rng(12);
  const double Z_g = 1.1;
  std::vector<Vec3> X;
  for (int i = 0; i < 10; ++i) X.emplace_back(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), Z_g);
  auto cog = [&](const Vec3& t) {
    Vec2 g = Vec2::Zero();
    for (const Vec3& p : X) g += (p - t).head<2>() / (p - t).z();
    return Vec2(g / static_cast<double>(X.size()));
  };
  const Vec2 v(0.3, -0.2);
  const Vec2 fd = (cog(Vec3(v.x(), v.y(), 0.0) * kDt) - cog(Vec3::Zero())) / kDt;
  EXPECT_LT((fd - cogInteraction(Z_g) * v).norm(), 1e-8);
}

TEST(RotationInteraction, InverseDeterminantAndFixedVector) {
  Rng rng(13);
  for (double angle : {0.0, 1e-8, 1e-4, 1e-3 * 0.999, 1e-3 * 1.001, 0.1, 0.7, 40.0 * M_PI / 180.0, 2.0, 3.0}) {
    const Vec3 thetaU = angle * Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    const Mat3 L_w = rotationInteraction(thetaU);
    EXPECT_LT((L_w * rotationInteractionInverse(thetaU) - Mat3::Identity()).norm(), 1e-12) << angle;
    const double half = sinc(angle / 2.0);
    EXPECT_NEAR(L_w.determinant(), 1.0 / (half * half), 1e-12) << angle;  // (6.4)
    EXPECT_LT((rotationInteractionInverse(thetaU) * thetaU - thetaU).norm(), 1e-15 + 1e-13 * angle);  // (6.21)
  }
}

TEST(RotationInteraction, DiagonalIsOneMinusBetaTimesOneMinusLSquared) {
  // A12: the printed diagonal 1 - beta (1 + l_i^2) must read 1 - beta (1 - l_i^2).
  const double Omega = 1.2;
  const Vec3 l = Vec3(0.3, -0.5, 0.8).normalized();
  const double half = sinc(Omega / 2.0);
  const double beta = 1.0 - sinc(Omega) / (half * half);
  const Mat3 L_w = rotationInteraction(Omega * l);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(L_w(i, i), 1.0 - beta * (1.0 - l[i] * l[i]), 1e-14);
  const double alpha = Omega / 2.0;
  EXPECT_NEAR(L_w(0, 1), beta * l.x() * l.y() - alpha * l.z(), 1e-14);
  EXPECT_NEAR(L_w(1, 0), beta * l.x() * l.y() + alpha * l.z(), 1e-14);  // entry (5,4) of (6.12), sign corrected
}

TEST(TwoHalfDInteraction, MatchesFiniteDifferencesAtOmegaZero) {
  Rng rng(21);
  for (int i = 0; i < 50; ++i) {
    const PlanarScene scene = test::randomScene(rng);
    const Pose dMc{Mat3::Identity(), Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3))};
    for (DepthSource depth : {DepthSource::rho, DepthSource::ratio}) {
      expectTaskJacobian(scene, dMc, {.variant = TaskVariant::thesis, .d_star = scene.d_star, .depth = depth},
                         randomTwist(rng));
    }
  }
}

TEST(TwoHalfDInteraction, MatchesFiniteDifferencesAtFortyDegrees) {
  Rng rng(22);
  int tested = 0;
  for (int i = 0; i < 50; ++i) {
    const PlanarScene scene = test::randomScene(rng, 0.3);
    const Pose dMc{randomRotation(rng, 40.0 * M_PI / 180.0), Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0.0)};
    if (!twoHalfDTask(measure(scene, dMc), {.d_star = scene.d_star}).has_value()) continue;
    expectTaskJacobian(scene, dMc, {.variant = TaskVariant::thesis, .d_star = scene.d_star}, randomTwist(rng));
    ++tested;
  }
  EXPECT_GT(tested, 40);
}

TEST(TwoHalfDInteraction, MatchesFiniteDifferencesOnRandomPoses) {
  Rng rng(23);
  int tested = 0;
  for (int i = 0; i < 200; ++i) {
    const PlanarScene scene = test::randomScene(rng);
    const Pose dMc{randomRotation(rng, rng.uniform(0.0, 1.0)),
                   Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3))};
    if (!twoHalfDTask(measure(scene, dMc), {.d_star = scene.d_star}).has_value()) continue;
    expectTaskJacobian(scene, dMc, {.variant = TaskVariant::thesis, .d_star = scene.d_star}, randomTwist(rng));
    ++tested;
  }
  EXPECT_GT(tested, 150);
}

TEST(TiltCompensatedInteraction, MatchesFiniteDifferences) {
  Rng rng(24);
  int tested = 0;
  for (int i = 0; i < 200; ++i) {
    const PlanarScene scene = test::randomScene(rng);
    const Vec3 rpy(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1.0, 1.0));
    const Pose dMc = test::poseFromRpyAndPosition(
        rpy, Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)));
    const TaskOptions opt{.variant = TaskVariant::tilt_compensated, .d_star = scene.d_star};
    if (!twoHalfDTask(measure(scene, dMc), opt).has_value()) continue;
    expectTaskJacobian(scene, dMc, opt, randomTwist(rng));
    ++tested;
  }
  EXPECT_GT(tested, 150);
}

TEST(TiltCompensatedInteraction, MatchesFiniteDifferencesWhenLevel) {
  Rng rng(25);
  const PlanarScene scene = test::sceneWithPoint(Vec3::UnitZ(), 3.0, Vec2(0.25, 0.25));
  expectTaskJacobian(scene, Pose::identity(), {.variant = TaskVariant::tilt_compensated, .d_star = 3.0},
                     randomTwist(rng));
}

TEST(ReducedInteraction, IsTheColumnsUVWRofL) {
  Rng rng(31);
  const Mat6 L = twoHalfDInteraction(Vec2(0.2, -0.1), 2.5, Vec3(0.1, -0.2, 0.3));
  const Mat64 L_r = reducedInteraction(L);
  EXPECT_EQ(L_r.col(0), L.col(0));
  EXPECT_EQ(L_r.col(1), L.col(1));
  EXPECT_EQ(L_r.col(2), L.col(2));
  EXPECT_EQ(L_r.col(3), L.col(5));
  const Vec4 nu_r(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  const Vec6 twist = (Vec6() << nu_r.head<3>(), 0.0, 0.0, nu_r[3]).finished();  // p = q = 0 (6.24)
  EXPECT_LT((L_r * nu_r - L * twist).norm(), 1e-15);
  // Last column: [y, -x, 0, L_w(:, 2)] (6.25 corrected).
  EXPECT_DOUBLE_EQ(L_r(0, 3), -0.1);
  EXPECT_DOUBLE_EQ(L_r(1, 3), -0.2);
  EXPECT_DOUBLE_EQ(L_r(2, 3), 0.0);
}

TEST(ReducedPseudoInverse, IsALeftInverse) {
  Rng rng(32);
  for (int i = 0; i < 50; ++i) {
    const Vec3 thetaU(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    const Mat64 L_r = reducedInteraction(twoHalfDInteraction(Vec2(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4)),
                                                             rng.uniform(0.5, 5.0), thetaU));
    const auto pinv = reducedPseudoInverse(L_r);
    ASSERT_TRUE(pinv);
    EXPECT_LT((*pinv * L_r - Eigen::Matrix4d::Identity()).norm(), 1e-12);
  }
}

TEST(ReducedPseudoInverse, RankDeficientIsRefused) {
  Mat64 L_r = reducedInteraction(twoHalfDInteraction(Vec2(0.1, 0.1), 3.0, Vec3::Zero()));
  L_r.col(3).setZero();
  EXPECT_FALSE(reducedPseudoInverse(L_r));
  EXPECT_FALSE(reducedPseudoInverse(Mat64::Zero()));
  Mat64 nan = L_r;
  nan(0, 0) = std::nan("");
  EXPECT_FALSE(reducedPseudoInverse(nan));
}

}  // namespace
}  // namespace seahold::servo
