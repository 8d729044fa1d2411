#include "seahold/servo/task_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixture.hpp"
#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::servo {
namespace {

using test::measure;
using test::PlanarScene;
using test::poseFromRpyAndPosition;

constexpr double kDeg = M_PI / 180.0;

const PlanarScene kCentreScene = test::sceneWithPoint(Vec3::UnitZ(), 3.0, Vec2::Zero());
const PlanarScene kM1Scene = test::sceneWithPoint(Vec3::UnitZ(), 3.0, Vec2(0.25 / 3.0, 0.25 / 3.0));  // M1 of R6.3

TEST(TwoHalfDTask, ZeroAtTheStart) {
  Rng rng(1);
  for (int i = 0; i < 20; ++i) {
    const PlanarScene scene = test::randomScene(rng);
    for (TaskVariant v : {TaskVariant::thesis, TaskVariant::tilt_compensated}) {
      const auto task = twoHalfDTask(measure(scene, Pose::identity()), {.variant = v, .d_star = scene.d_star});
      ASSERT_TRUE(task.has_value());
      EXPECT_LT(task->e.norm(), 1e-15);
      EXPECT_LT(task->e.tail<3>().norm(), 1e-15);  // Omega l = 0
    }
  }
}

TEST(TwoHalfDTask, ThesisTaskIsTheGeometry) {
  Rng rng(2);
  for (int i = 0; i < 50; ++i) {
    const PlanarScene scene = test::randomScene(rng);
    const Pose dMc = poseFromRpyAndPosition(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1, 1)),
                                            Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)));
    const TwoHalfDMeasurement meas = measure(scene, dMc);
    const auto task = twoHalfDTask(meas, {.d_star = scene.d_star});
    ASSERT_TRUE(task.has_value());
    const Vec3 X_c = dMc.inverse() * scene.P_d;
    EXPECT_NEAR(task->Z, X_c.z(), 1e-12);  // Z = rho d* (6.13)
    EXPECT_NEAR(*depthFromRatio(meas.Z_ratio, scene.n_d, meas.m_star, scene.d_star), X_c.z(), 1e-12);
    EXPECT_NEAR(task->e[2], std::log(X_c.z() / scene.P_d.z()), 1e-12);
    EXPECT_LT((task->e.tail<3>() - thetaUFromRotation(dMc.R)).norm(), 1e-12);  // theta-u of cRd^T
  }
}

TEST(TwoHalfDTask, PureTiltAtTheStartMovesOnlyTheThesisTask) {
  for (const Vec3& rpy : {Vec3(0.0, 3.0 * kDeg, 0.0), Vec3(-2.0 * kDeg, 0.0, 0.0), Vec3(-0.9 * kDeg, 2.7 * kDeg, 0.0),
                         Vec3(10.0 * kDeg, -8.0 * kDeg, 0.0)}) {
    const TwoHalfDMeasurement meas = measure(kCentreScene, poseFromRpyAndPosition(rpy, Vec3::Zero()));
    const auto tilt = twoHalfDTask(meas, {.variant = TaskVariant::tilt_compensated, .d_star = 3.0});
    const auto thesis = twoHalfDTask(meas, {.variant = TaskVariant::thesis, .d_star = 3.0});
    ASSERT_TRUE(tilt.has_value() && thesis.has_value());
    EXPECT_LT(tilt->e.norm(), 1e-14) << rpy.transpose();
    // The point below a camera pitched by theta is seen at x = -tan(theta); rolled by phi, at
    // y = tan(phi).
    if (rpy.x() == 0.0) {
      EXPECT_NEAR(thesis->e[0], -std::tan(rpy.y()), 1e-14);
    }
    if (rpy.y() == 0.0) {
      EXPECT_NEAR(thesis->e[1], std::tan(rpy.x()), 1e-14);
    }
    EXPECT_GT(thesis->e.head<2>().norm(), 0.5 * std::tan(rpy.head<2>().norm()));
  }
}

TEST(TwoHalfDTask, ThesisTaskIsZeroDStarTanThetaOffStation) {
  // A9: pitched by theta, the thesis task's image error vanishes with the camera displaced by
  // -d* tan(theta) along x; the tilt-compensated task there reports that displacement.
  const double theta = 2.7 * kDeg;
  const double dx = -3.0 * std::tan(theta);
  const TwoHalfDMeasurement meas = measure(kCentreScene, poseFromRpyAndPosition(Vec3(0, theta, 0), Vec3(dx, 0, 0)));
  const auto thesis = twoHalfDTask(meas, {.variant = TaskVariant::thesis, .d_star = 3.0});
  const auto tilt = twoHalfDTask(meas, {.variant = TaskVariant::tilt_compensated, .d_star = 3.0});
  ASSERT_TRUE(thesis.has_value() && tilt.has_value());
  EXPECT_NEAR(thesis->e[0], 0.0, 1e-14);
  EXPECT_NEAR(tilt->e[0], -dx / 3.0, 1e-14);
  EXPECT_NEAR(std::abs(dx), 0.1415, 1e-3);  // 14 cm at d* = 3 m, as A9 derives for run 2
}

TEST(TwoHalfDTask, TiltCompensatedTaskIgnoresRollAndPitchAnywhere) {
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const PlanarScene scene = test::randomScene(rng, 0.5);
    const Vec3 t(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    const double psi = rng.uniform(-1.0, 1.0);
    const TaskOptions opt{.variant = TaskVariant::tilt_compensated, .d_star = scene.d_star};
    const auto level = twoHalfDTask(measure(scene, poseFromRpyAndPosition(Vec3(0, 0, psi), t)), opt);
    const auto tilted = twoHalfDTask(
        measure(scene, poseFromRpyAndPosition(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), psi), t)), opt);
    ASSERT_TRUE(level.has_value() && tilted.has_value());
    EXPECT_LT((level->e - tilted->e).norm(), 1e-12);
    EXPECT_NEAR(level->e[5], psi, 1e-14);
    EXPECT_NEAR(level->e[2], std::log((scene.d_star - scene.n_d.dot(t)) / scene.d_star), 1e-14);
  }
}

TEST(TwoHalfDTask, YawOfAFrontoParallelSceneIsThetaU) {
  const double psi = 0.4;
  const TwoHalfDMeasurement meas = measure(kM1Scene, poseFromRpyAndPosition(Vec3(0, 0, psi), Vec3::Zero()));
  for (TaskVariant v : {TaskVariant::thesis, TaskVariant::tilt_compensated}) {
    const auto task = twoHalfDTask(meas, {.variant = v, .d_star = 3.0});
    ASSERT_TRUE(task.has_value());
    EXPECT_LT((task->e.tail<3>() - Vec3(0, 0, psi)).norm(), 1e-14);
  }
}

TEST(TwoHalfDTask, DegenerateInputsFailWithAReason) {
  TwoHalfDMeasurement meas = measure(kM1Scene, Pose::identity());
  meas.det_H = -0.5;
  for (TaskVariant v : {TaskVariant::thesis, TaskVariant::tilt_compensated}) {
    const auto task = twoHalfDTask(meas, {.variant = v});
    EXPECT_FALSE(task.has_value());
    EXPECT_EQ(task.failure(), core::Failure::PointBehindCamera);
  }
  meas = measure(kM1Scene, Pose::identity());
  meas.Z_ratio = 0.0;
  EXPECT_EQ(twoHalfDTask(meas, {.depth = DepthSource::ratio}).failure(), core::Failure::PointBehindCamera);
  meas = measure(kM1Scene, Pose::identity());
  meas.cRd = rotationFromRpy(Vec3(0.1, M_PI / 2, 0.2)).transpose();
  EXPECT_EQ(twoHalfDTask(meas, {.variant = TaskVariant::tilt_compensated}).failure(), core::Failure::DegenerateAttitude);
  EXPECT_FALSE(depthFromRho(1.0, -Vec3::UnitZ(), Vec2::Zero(), 3.0));
  EXPECT_FALSE(depthFromRatio(1.0, Vec3::UnitZ(), Vec2::Zero(), 3.0) == std::nullopt);
}

TEST(TaskOptions, ValidateNamesTheProblem) {
  EXPECT_FALSE(TaskOptions{}.validate());
  const auto bad = TaskOptions{.d_star = -1.0}.validate();
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("d_star"), std::string::npos);
}

}  // namespace
}  // namespace seahold::servo
