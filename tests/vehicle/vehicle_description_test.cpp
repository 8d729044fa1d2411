#include "seahold/vehicle/vehicle_description.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace seahold::vehicle {
namespace {

SurgeSwayParams reduced() {  // table 7.1
  SurgeSwayParams p;
  p.M11 = 1800; p.M22 = 2200; p.B11 = -350; p.B22 = -680; p.D_u = 0.6; p.D_v = 0.6;
  p.a1 = 500; p.a2 = 200; p.a3 = 250;
  return p;
}

// A neutrally buoyant box: diagonal mass, linear-free quadratic drag, thrust straight onto
// surge, sway, heave and yaw.
SixDofParams box() {
  SixDofParams p;
  p.M = Vec6(100, 200, 300, 10, 20, 30).asDiagonal();
  p.B0 = Vec6(-50, -60, -70, -5, -6, -7).asDiagonal();
  p.D = Vec6::Constant(0.1);
  p.E0(0, 0) = 40; p.E0(0, 1) = 40;  // two back thrusters, 40 N each
  p.E0(1, 2) = 30;                   // lateral
  p.E0(2, 3) = 60;                   // vertical
  p.E0(5, 0) = 8; p.E0(5, 1) = -8;   // differential: yaw
  p.W = p.B = 1000.0;
  p.H = 0.05;
  return p;
}

TEST(VehicleDescription, SurgeSwayDescriptionMakesTheReducedModel) {
  const auto model = makeVehicleModel({.name = "ANGUS 003 (surge/sway)", .description = "table 7.1", .params = reduced()});
  ASSERT_TRUE(model);
  EXPECT_EQ(model->kind(), "surge_sway");
  EXPECT_EQ(model->name(), "ANGUS 003 (surge/sway)");
  // From rest: M11 u' = a1 beta + a2 |beta|, M22 v' = a3 gamma (7.1).
  const Vec6 a = model->nuDot(Vec6::Zero(), Vec6::Zero(), Vec3::Zero(), Vec4(0.5, 0.5, -0.4, 1.0));
  EXPECT_NEAR(a[0], (500 * 0.5 + 200 * 0.5) / 1800.0, 1e-15);
  EXPECT_NEAR(a[1], 250 * -0.4 / 2200.0, 1e-15);
  EXPECT_EQ(a.tail<4>(), Vec4::Zero());  // alpha is ignored, only u, v have dynamics
}

TEST(VehicleDescription, SixDofDescriptionMakesTheFullModel) {
  const auto model = makeVehicleModel({.name = "box", .description = "", .params = box()});
  ASSERT_TRUE(model);
  EXPECT_EQ(model->kind(), "six_dof");
  EXPECT_EQ(model->name(), "box");
  // At rest, level, W = B: only the thrust acts, nu' = M^-1 E0 U.
  const Vec6 a = model->nuDot(Vec6::Zero(), Vec6::Zero(), Vec3::Zero(), Vec4(1.0, 0.5, -1.0, 0.25));
  EXPECT_NEAR(a[0], 40 * 1.5 / 100.0, 1e-12);
  EXPECT_NEAR(a[1], -30 / 200.0, 1e-12);
  EXPECT_NEAR(a[2], 60 * 0.25 / 300.0, 1e-12);
  EXPECT_NEAR(a[5], 8 * 0.5 / 30.0, 1e-12);
  EXPECT_NEAR(a.segment<2>(3).norm(), 0.0, 1e-12);
  // Moving at u = 0.5 with no thrust: quadratic drag B u (|u| + D) decelerates it.
  Vec6 nu = Vec6::Zero();
  nu[0] = 0.5;
  EXPECT_NEAR(model->nuDot(Vec6::Zero(), nu, Vec3::Zero(), Vec4::Zero())[0], -50 * 0.5 * 0.6 / 100.0, 1e-12);
}

TEST(VehicleDescription, InvalidParametersAreAContractViolation) {
  SurgeSwayParams p = reduced();
  p.M11 = 0.0;
  EXPECT_THROW(makeVehicleModel({.name = "x", .description = "", .params = p}), std::logic_error);
  SixDofParams q = box();
  q.W = -1.0;
  EXPECT_THROW(makeVehicleModel({.name = "x", .description = "", .params = q}), std::logic_error);
}

}  // namespace
}  // namespace seahold::vehicle
