#include "seahold/servo/wrench_law.hpp"

#include <gtest/gtest.h>

#include "scene_fixture.hpp"

namespace seahold::servo {
namespace {

using test::measure;
using test::se3Exp;

// M1 = (0.25, 0.25) on the plane Z = 3 m, n* = [0 0 1], d* = 3 m (R6.3).
const test::PlanarScene kScene = test::sceneWithPoint(Vec3::UnitZ(), 3.0, Vec2(0.25 / 3.0, 0.25 / 3.0));

TwoHalfDTask taskAt(const Pose& dMc) {
  const auto task = twoHalfDTask(measure(kScene, dMc), {.variant = TaskVariant::thesis, .d_star = kScene.d_star});
  EXPECT_TRUE(task.has_value());
  return *task;
}

WrenchLawOptions gains() {
  WrenchLawOptions o;
  o.pid.K_P << 20, 20, 32, 2, 2, 0.6;
  o.pid.K_D << 30, 30, 48, 1, 1, 0.9;
  o.pid.K_I << 2, 2, 3.2, 0.4, 0.4, 0.06;
  o.pid.T_s = 0.2;
  o.feed_forward << 0, 0, -0.98, 0, 0, 0;
  return o;
}

// delta = L^-1 e is the body displacement to first order: for the pose exp(xi) of a small twist,
// e = L xi + O(|xi|^2). The first sample (no derivative yet) is then
// tau = -(K_P + K_I T_s) delta + tau_ff, each axis opposing its own displacement.
TEST(WrenchLaw, DeltaIsTheSmallDisplacementAndEachAxisPushesBack) {
  for (int axis = 0; axis < 6; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Vec6 xi = Vec6::Zero();
      xi[axis] = sign * 1e-4;
      FullyActuatedTwoHalfDController law(gains());
      const auto cmd = law.update(taskAt(se3Exp(xi)));
      ASSERT_TRUE(cmd.has_value());
      EXPECT_LT((cmd->delta - xi).norm(), 1e-7) << "axis " << axis << ": " << cmd->delta.transpose();
      const WrenchLawOptions o = gains();
      const Vec6 expected = -(o.pid.K_P + o.pid.K_I * o.pid.T_s).cwiseProduct(cmd->delta) + o.feed_forward;
      EXPECT_LT((cmd->tau - expected).norm(), 1e-12);
      EXPECT_LT(sign * (cmd->tau - o.feed_forward)[axis], 0.0) << "axis " << axis;
    }
  }
}

// At the desired pose the wrench is the feed-forward alone.
TEST(WrenchLaw, AtTheDesiredPoseOnlyTheFeedForwardActs) {
  FullyActuatedTwoHalfDController law(gains());
  const auto cmd = law.update(taskAt(Pose{}));
  ASSERT_TRUE(cmd.has_value());
  EXPECT_LT((cmd->tau - gains().feed_forward).norm(), 1e-12);
}

// A singular L (the tilt-compensated task's zero roll and pitch rows) is refused and leaves the
// PID untouched.
TEST(WrenchLaw, SingularInteractionFailsAndLeavesThePidAlone) {
  FullyActuatedTwoHalfDController law(gains());
  TwoHalfDTask task = taskAt(se3Exp((Vec6() << 0.01, 0, 0, 0, 0, 0).finished()));
  TwoHalfDTask singular = task;
  singular.L.row(3).setZero();
  EXPECT_EQ(law.update(singular).failure(), core::Failure::SingularInteraction);
  const auto cmd = law.update(task);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_LT((cmd->pid.integral - cmd->delta * 0.2).norm(), 1e-15);  // the first sample of the PID
}

}  // namespace
}  // namespace seahold::servo
