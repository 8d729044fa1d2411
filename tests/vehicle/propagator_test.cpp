#include "seahold/vehicle/propagator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "angus_fixture.hpp"
#include "seahold/core/random.hpp"
#include "seahold/vehicle/six_dof_model.hpp"
#include "seahold/vehicle/surge_sway_model.hpp"

namespace seahold::vehicle {
namespace {

using Mat12 = Eigen::Matrix<double, 12, 12>;

Mat12 linearisation(const VehicleModel& model, const VehicleState& s0, const Vec4& U) {
  Mat12 A;
  const double d = 1e-6;
  for (int j = 0; j < 12; ++j) {
    VehicleState sp = s0, sm = s0;
    (j < 6 ? sp.eta[j] : sp.nu[j - 6]) += d;
    (j < 6 ? sm.eta[j] : sm.nu[j - 6]) -= d;
    A.col(j) = (stateDerivative(model, sp, Vec3::Zero(), U) - stateDerivative(model, sm, Vec3::Zero(), U)) / (2 * d);
  }
  return A;
}

// The header's argument for h = 10 ms: at rest and at full surge speed the fastest mode of
// the linearised ANGUS dynamics has |lambda| below 3 1/s, so |lambda h| <= 0.03.
TEST(Propagator, DefaultStepIsSmallAgainstTheFastestMode) {
  const SixDofModel model(test::angusParams());
  VehicleState rest;
  VehicleState cruising;
  cruising.nu[0] = 1.15;
  for (const auto& [s, U] : {std::pair{rest, Vec4::Zero().eval()}, std::pair{cruising, Vec4(1, 1, 0, 0)}}) {
    const Eigen::VectorXcd lambda = linearisation(model, s, U).eigenvalues();
    const double fastest = lambda.cwiseAbs().maxCoeff();
    EXPECT_LT(fastest * kDefaultStepS, 0.03);
    EXPECT_GT(fastest, 1.0);  // the roll/pitch restoring oscillation ~1.3 rad/s is there
    for (int i = 0; i < lambda.size(); ++i) EXPECT_LT(lambda[i].real(), 1e-6) << "unstable mode";
  }
}

// RK4 is fourth order: halving h divides the error after a fixed time by about 16.
TEST(Propagator, ConvergesAtFourthOrder) {
  const SixDofModel model(test::angusParams());
  VehicleState s0;
  s0.nu << 0.5, -0.2, 0.1, 0.8, -0.6, 0.9;
  s0.eta << 0, 0, 0, 0.4, -0.3, 1.0;
  const Vec4 U(0.7, -0.4, 0.5, -0.3);
  const Vec3 Vc_W(-0.6, -0.2, -0.2);
  const auto run = [&](double h) {
    VehicleState s = s0;
    EXPECT_TRUE(propagate(model, s, Vc_W, U, 2.0, h).has_value());
    Eigen::Matrix<double, 12, 1> x;
    x << s.eta, s.nu;
    return x;
  };
  const auto ref = run(0.0005);
  const double e1 = (run(0.08) - ref).norm(), e2 = (run(0.04) - ref).norm();
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(Propagator, DurationNotAMultipleOfTheStepEndsWithAShortStep) {
  const SixDofModel model(test::angusParams());
  VehicleState a, b;
  const Vec4 U(1, 0.5, 0.3, -0.2);
  const auto r = propagate(model, a, Vec3::Zero(), U, 0.195, 0.01);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->steps, 20);
  EXPECT_DOUBLE_EQ(r->time_s, 0.195);
  // The same motion in many small steps.
  ASSERT_TRUE(propagate(model, b, Vec3::Zero(), U, 0.195, 0.195 / 200).has_value());
  EXPECT_LT((a.nu - b.nu).norm(), 1e-10);
  EXPECT_LT((a.eta - b.eta).norm(), 1e-10);
  // Zero duration leaves the state alone.
  VehicleState c = a;
  EXPECT_EQ(propagate(model, c, Vec3::Zero(), U, 0.0)->steps, 0);
  EXPECT_EQ(c.nu, a.nu);
}

TEST(Propagator, ConsecutiveCallsEqualOneLongCall) {
  const SurgeSwayModel model(test::angusReducedParams());
  VehicleState a, b;
  const Vec3 Vc_W(-0.2, -0.5, 0);
  const Vec4 U(0.4, 0.4, 0.9, 0);
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(propagate(model, a, Vc_W, U, 0.2 / 30, 0.2 / 30).has_value());
  ASSERT_TRUE(propagate(model, b, Vc_W, U, 0.2, 0.2 / 30).has_value());
  EXPECT_LT((a.eta - b.eta).norm(), 1e-14);
  EXPECT_LT((a.nu - b.nu).norm(), 1e-14);
}

TEST(Propagator, KinematicsMoveThePoseInTheEarthFrame) {
  // The surge/sway model heading east: surge moves the vehicle along +y of W.
  const SurgeSwayModel model(test::angusReducedParams());
  VehicleState s;
  s.eta[5] = M_PI / 2;
  ASSERT_TRUE(propagate(model, s, Vec3::Zero(), Vec4(1, 1, 0, 0), 5.0).has_value());
  EXPECT_GT(s.eta[1], 0.5);
  EXPECT_NEAR(s.eta[0], 0.0, 1e-12);
}

TEST(Propagator, ReportsNonFiniteInputsAndStates) {
  const SixDofModel model(test::angusParams());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  VehicleState s;
  EXPECT_EQ(propagate(model, s, Vec3(nan, 0, 0), Vec4::Zero(), 1.0).failure(), core::Failure::NonFiniteInput);
  EXPECT_EQ(propagate(model, s, Vec3::Zero(), Vec4(0, nan, 0, 0), 1.0).failure(), core::Failure::NonFiniteInput);
  EXPECT_TRUE(s.nu.isZero());
  // An absurd input (unsaturated, 1e200) overflows the quadratic drag: reported, and the state
  // is the last finite one.
  const auto r = propagate(model, s, Vec3::Zero(), Vec4(1e200, 1e200, 0, 0), 1.0);
  EXPECT_EQ(r.failure(), core::Failure::NonFiniteState);
  EXPECT_NE(r.message().find("non-finite state at t = "), std::string_view::npos) << r.message();
  EXPECT_TRUE(s.eta.allFinite());
  EXPECT_TRUE(s.nu.allFinite());
}

TEST(Propagator, ReportsTheEulerSingularity) {
  // A pure pitch rate, no dynamics to stop it: the surge/sway model has no pitch dynamics.
  const SurgeSwayModel model(test::angusReducedParams());
  VehicleState s;
  s.nu[4] = 1.0;  // q = 1 rad/s: theta reaches pi/2 at t = 1.5708 s
  const auto r = propagate(model, s, Vec3::Zero(), Vec4::Zero(), 3.0, 1e-4);
  EXPECT_EQ(r.failure(), core::Failure::EulerSingularity);
  // The state is the last regular one, just short of pi/2, reached at t = theta (q = 1 rad/s).
  EXPECT_LT(s.eta[4], M_PI / 2);
  EXPECT_NEAR(s.eta[4], M_PI / 2, 1e-3);
  EXPECT_NE(r.message().find("at t = 1.57"), std::string_view::npos) << r.message();
}

}  // namespace
}  // namespace seahold::vehicle
