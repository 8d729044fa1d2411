#include "seahold/vehicle/thrusters.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "angus_fixture.hpp"
#include "seahold/vehicle/six_dof_model.hpp"
#include "seahold/vehicle/thruster_allocator.hpp"

namespace seahold::vehicle {
namespace {

TEST(Thrusters, MapsDemandToPortStarboardLateralVertical) {
  const ThrusterCommand c = thrusterMapping(Vec4(0.3, -0.2, 0.1, 0.25));
  EXPECT_LT((c.U - Vec4(0.55, 0.05, -0.2, 0.1)).norm(), 1e-15);
  EXPECT_FALSE(c.saturated);
  EXPECT_FALSE(c.non_finite_demand);
  // Forward thrust is the mean of the back thrusters (fig. 6.23).
  EXPECT_DOUBLE_EQ(0.5 * (c.U[0] + c.U[1]), 0.3);
}

// The loop asks its vehicle's allocator: for ANGUS that is A1, bit for bit.
TEST(Thrusters, TheAngusAllocatorIsTheA1Mapping) {
  const SixDofModel model(test::angusParams());
  const auto allocator = makeAllocator(model, {.saturate = true});
  ASSERT_TRUE(allocator);
  for (const Vec4& d : {Vec4(0.3, -0.2, 0.1, 0.25), Vec4(0.8, -3.0, 1.5, 0.5), Vec4(0, 0, 0, 0)}) {
    const AllocatedCommand a = allocator->command(d);
    const ThrusterCommand c = thrusterMapping(d);
    ASSERT_EQ(a.U.size(), 4);
    EXPECT_TRUE(a.U == Eigen::VectorXd(c.U));
    EXPECT_EQ(a.saturated, c.saturated);
    EXPECT_EQ(allocator->atLimit(a.U), c.U.cwiseAbs().maxCoeff() >= 1.0);
  }
  const auto fossen = io::loadVehicleFile(test::vehicleDataFile("bluerov2-heavy"));
  EXPECT_EQ(fossen->thrusterNames().size(), 8u);
  EXPECT_EQ(makeAllocator(*fossen, {})->input(), DemandKind::BodyWrench);  // wrench_allocator_test.cpp
}

TEST(Thrusters, SaturatesEachInputToUnitRange) {
  const ThrusterCommand c = thrusterMapping(Vec4(0.8, -3.0, 1.5, 0.5));
  EXPECT_LT((c.U - Vec4(1.0, 0.3, -1.0, 1.0)).norm(), 1e-15);
  EXPECT_TRUE(c.saturated);
  const ThrusterCommand raw = thrusterMapping(Vec4(0.8, -3.0, 1.5, 0.5), {.saturate = false});
  EXPECT_LT((raw.U - Vec4(1.3, 0.3, -3.0, 1.5)).norm(), 1e-15);
  EXPECT_FALSE(raw.saturated);
}

TEST(Thrusters, NonFiniteDemandGivesNoThrustOnThatChannelAndIsReported) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const ThrusterCommand c = thrusterMapping(Vec4(nan, 0.2, inf, 0.1));
  EXPECT_TRUE(c.non_finite_demand);
  EXPECT_TRUE(c.U.allFinite());
  EXPECT_LT((c.U - Vec4(0.1, -0.1, 0.2, 0.0)).norm(), 1e-15);
}

// A positive yaw demand gives port > starboard, and E row 6 (+100, -100) and F row 6 (+40, -40)
// of appendix A turn that into a positive (clockwise from above) yaw moment N.
TEST(Thrusters, PositiveYawDemandGivesPositiveYawMoment) {
  const SixDofModel model(test::angusParams());
  for (double r : {0.1, 0.5, 1.0, 2.0}) {
    const ThrusterCommand c = thrusterMapping(Vec4(0, 0, 0, r));
    EXPECT_GT(c.U[0], c.U[1]);
    const Vec6 tau = model.forces(Vec6::Zero(), Vec6::Zero(), Vec3::Zero(), c.U).thrust;
    EXPECT_GT(tau[5], 0.0);
    // Port ahead, starboard astern: E cancels in surge, but F (the thrusters are weaker in
    // reverse) leaves a forward force 100 |port| + 100 |starboard|.
    EXPECT_NEAR(tau[0], 200.0 * c.U[0], 1e-12);
  }
  // With forward thrust, a yaw demand still turns to starboard.
  const ThrusterCommand c = thrusterMapping(Vec4(0.5, 0, 0, 0.2));
  EXPECT_GT(model.forces(Vec6::Zero(), Vec6::Zero(), Vec3::Zero(), c.U).thrust[5], 0.0);
}

}  // namespace
}  // namespace seahold::vehicle
