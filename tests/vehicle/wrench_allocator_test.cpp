#include "seahold/vehicle/wrench_allocator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "angus_fixture.hpp"
#include "seahold/io/vehicle_file.hpp"

namespace seahold::vehicle {
namespace {

const FossenModel& bluerov2() {
  static const auto model = io::loadVehicleFile(test::vehicleDataFile("bluerov2-heavy"));
  return dynamic_cast<const FossenModel&>(*model);
}

std::unique_ptr<ThrusterAllocator> allocatorOf(const FossenModel& m) { return makeAllocator(m, {}); }

TEST(WrenchAllocator, AFossenVehicleTakesABodyWrench) {
  const auto a = allocatorOf(bluerov2());
  ASSERT_TRUE(a);
  EXPECT_EQ(a->input(), DemandKind::BodyWrench);
  EXPECT_THROW(a->command(Vec4::Zero()), std::logic_error);  // not an [u v w r] demand
}

// Within the thrust ranges, the commands' forces through the curves reproduce the wrench.
TEST(WrenchAllocator, UnsaturatedWrenchIsReproducedThroughTheCurves) {
  const auto a = allocatorOf(bluerov2());
  const ThrusterSet& ts = bluerov2().params().thrusters;
  for (const Vec6& tau : {Vec6(10, -5, 3, 0.2, -0.3, 0.5), Vec6(-20, 8, -15, 0, 0.5, -1), Vec6::Zero().eval()}) {
    const AllocatedCommand c = a->commandWrench(tau);
    ASSERT_EQ(c.U.size(), 8);
    EXPECT_FALSE(c.saturated);
    EXPECT_LT((ts.wrench(c.U) - tau).norm(), 1e-9) << tau.transpose();
    EXPECT_FALSE(a->atLimit(c.U));
  }
}

// The hover wrench g(0) = [0 0 -(W - B) 0 0 0]: the four vertical thrusters (pushing up, d = -z)
// share W - B equally by symmetry, the horizontal ones stay off.
TEST(WrenchAllocator, HoverIsSharedByTheVerticalThrusters) {
  const FossenParams& p = bluerov2().params();
  const double WB = p.W - p.B;
  EXPECT_NEAR(WB, 13.5 * 9.82 - 1000 * 0.0134 * 9.82, 1e-9);  // 0.982 N
  const AllocatedCommand c = allocatorOf(bluerov2())->commandWrench(Vec6(0, 0, -WB, 0, 0, 0));
  const Eigen::VectorXd f = p.thrusters.thrusts(c.U);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f[i], 0.0, 1e-9);
  for (int i = 4; i < 8; ++i) EXPECT_NEAR(f[i], WB / 4, 1e-9);
}

// Asking for more surge than the thrusters give: the wrench keeps its direction and reaches
// the largest surge force, four horizontal thrusters at +-45 deg at full thrust: 4 F_max cos 45.
TEST(WrenchAllocator, ExcessSurgeSaturatesAtTheMaximumSurgeForce) {
  const auto a = allocatorOf(bluerov2());
  const ThrusterSet& ts = bluerov2().params().thrusters;
  const double f_max = ts.thrusters[0].curve.maxThrust();
  const AllocatedCommand c = a->commandWrench(Vec6(1000, 0, 0, 0, 0, 0));
  EXPECT_TRUE(c.saturated);
  EXPECT_TRUE(a->atLimit(c.U));
  const Vec6 achieved = ts.wrench(c.U);
  EXPECT_NEAR(achieved[0], 4 * f_max * std::sqrt(0.5), 1e-6);
  EXPECT_LT(achieved.tail<5>().norm(), 1e-6);
}

TEST(WrenchAllocator, NonFiniteComponentIsTakenAsZero) {
  const auto a = allocatorOf(bluerov2());
  const AllocatedCommand c = a->commandWrench(Vec6(std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0));
  EXPECT_TRUE(c.non_finite_demand);
  EXPECT_TRUE(c.U.allFinite());
  EXPECT_LT(bluerov2().params().thrusters.wrench(c.U).norm(), 1e-9);
}

}  // namespace
}  // namespace seahold::vehicle
