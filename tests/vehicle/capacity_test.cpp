#include "seahold/vehicle/capacity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "angus_fixture.hpp"
#include "seahold/vehicle/propagator.hpp"
#include "seahold/vehicle/six_dof_model.hpp"
#include "seahold/vehicle/surge_sway_model.hpp"

namespace seahold::vehicle {
namespace {

double terminalSpeed(double D, double c) { return 0.5 * (-D + std::sqrt(D * D + 4.0 * c)); }

TEST(Capacity, HoldEquilibriumIsAnEquilibrium) {
  const SixDofModel model(test::angusParams());
  const Vec3 Vc_W(-0.6, -0.2, -0.2);  // run 2 of chapter 6
  const auto eq = holdEquilibrium(model, Vc_W);
  ASSERT_TRUE(eq);
  VehicleState s;
  s.eta[3] = eq->phi;
  s.eta[4] = eq->theta;
  EXPECT_LT(model.nuDot(s.eta, s.nu, Vc_W, eq->U).norm(), 1e-9);
  // Held there, it stays there for a control period. The equilibrium sits on the
  // discontinuity of B(3,1) = 30 u/|u| at u = 0, which the first rounding-level surge switches to
  // +-22 N, so this part is checked on the model without that term (it does not enter the
  // equilibrium, where u = 0 and sgn(0) = 0).
  SixDofParams smooth = test::angusParams();
  smooth.B_sign_u.setZero();
  const SixDofModel smooth_model(smooth);
  ASSERT_LT(smooth_model.nuDot(s.eta, s.nu, Vc_W, eq->U).norm(), 1e-9);
  ASSERT_TRUE(propagate(smooth_model, s, Vc_W, eq->U, 0.2).has_value());
  EXPECT_LT(s.nu.norm(), 1e-9);
  EXPECT_LT(s.eta.head<3>().norm(), 1e-9);
  // SPEC A9: run 2 tilts the printed model by degrees (about -0.9 deg roll, +2.7 deg pitch).
  EXPECT_NEAR(eq->phi * 180 / M_PI, -0.9, 0.05);  // A9 prints one decimal: half of its last digit
  EXPECT_NEAR(eq->theta * 180 / M_PI, 2.7, 0.05);
}

// One axis at a time the steady state is a quadratic: 350 u(u + 0.6) = 700 N forward,
// 680 v(v + 0.6) = 250 N across, 1300 w(w + 0.4) = 400 + 50 - 4 N against an upward current.
// The coupled solve (pitch, roll, the yaw moment that the back thrusters cancel) moves X by ~1 %
// (pitch from E0(5, 1..2) and B(5, 1)), Y by a few 1e-4 (roll from the lateral thruster's
// moment) and leaves Z at the closed form to the search's resolution (SPEC A15: about 1.15,
// 0.37, 0.42 m/s).
TEST(Capacity, AngusStaticCapacityNearTheSingleAxisClosedForms) {
  const SixDofModel model(test::angusParams());
  const CurrentCapacity c = currentCapacity(model, {.resolution = 1e-5, .hold = {}});
  const double x = terminalSpeed(0.6, 700.0 / 350.0), y = terminalSpeed(0.6, 250.0 / 680.0),
               z = terminalSpeed(0.4, 446.0 / 1300.0);
  EXPECT_NEAR(x, 1.146, 1e-3);
  EXPECT_NEAR(y, 0.376, 1e-3);
  EXPECT_NEAR(z, 0.419, 1e-3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(c.negative[i].limited);
    EXPECT_TRUE(c.positive[i].limited);
  }
  EXPECT_NEAR(c.negative[0].speed, x, 0.05 * x);
  EXPECT_NEAR(c.negative[1].speed, y, 1e-3);   // measured 4.2e-4
  EXPECT_NEAR(c.negative[2].speed, z, 1e-5);   // the bisection resolution; measured 2e-6
  // Astern the back thrusters give 300 N: a current from behind is held only to ~0.67 m/s.
  EXPECT_NEAR(c.positive[0].speed, terminalSpeed(0.6, 300.0 / 350.0), 0.01);  // ~1 % as ahead; measured 2.1e-3
  EXPECT_LT(c.positive[0].speed, c.negative[0].speed);
  // The limiting inputs: back thrusters in X, the lateral thruster in Y, the vertical ones in Z.
  EXPECT_TRUE(c.negative[0].limiting_input == 0 || c.negative[0].limiting_input == 1);
  EXPECT_EQ(c.negative[1].limiting_input, 2);
  EXPECT_EQ(c.negative[2].limiting_input, 3);
}

TEST(Capacity, SurgeSwayModelCapacityIsExactlyTheClosedForm) {
  const SurgeSwayModel model(test::angusReducedParams());
  const CurrentCapacity c = currentCapacity(model, {.resolution = 1e-7, .hold = {}});
  EXPECT_NEAR(c.negative[0].speed, terminalSpeed(0.6, 700.0 / 350.0), 1e-6);
  EXPECT_NEAR(c.positive[0].speed, terminalSpeed(0.6, 300.0 / 350.0), 1e-6);
  EXPECT_NEAR(c.negative[1].speed, terminalSpeed(0.6, 250.0 / 680.0), 1e-6);
  EXPECT_NEAR(c.positive[1].speed, terminalSpeed(0.6, 250.0 / 680.0), 1e-6);
  EXPECT_FALSE(c.negative[2].limited);  // no heave in this model
}

}  // namespace
}  // namespace seahold::vehicle
