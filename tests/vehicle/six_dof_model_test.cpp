#include "seahold/vehicle/six_dof_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "angus_fixture.hpp"
#include "seahold/core/random.hpp"
#include "seahold/vehicle/kinematics.hpp"
#include "seahold/vehicle/propagator.hpp"

namespace seahold::vehicle {
namespace {

using test::angusParams;

const Vec3 kNoCurrent = Vec3::Zero();
const Vec4 kNoThrust = Vec4::Zero();

// Positive root of s (s + D) = c, c >= 0: the terminal speed of a drag b s (s + D) = thrust.
double terminalSpeed(double D, double c) { return 0.5 * (-D + std::sqrt(D * D + 4.0 * c)); }

Vec6 randomVec6(Rng& rng, double sd) {
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = rng.normal(0.0, sd);
  return v;
}

TEST(SixDofModel, AngusFileIsValidAndItsMassMatrixIsNotSymmetric) {
  const SixDofParams p = angusParams();
  EXPECT_FALSE(p.validate().has_value());
  EXPECT_GT((p.M - p.M.transpose()).norm(), 1.0);  // M(2,4) = -35, M(4,2) = -30 (app. A)
  EXPECT_DOUBLE_EQ(p.W, 6027.0);
  EXPECT_DOUBLE_EQ(p.B, 6031.0);
  EXPECT_DOUBLE_EQ(p.H, 0.165);
}

TEST(SixDofModel, NuDotSolvesTheNonSymmetricMassMatrix) {
  const SixDofModel model(angusParams());
  Rng rng(21);
  for (int i = 0; i < 50; ++i) {
    Vec6 eta = randomVec6(rng, 0.3);
    const Vec6 nu = randomVec6(rng, 0.5);
    const Vec3 Vc_W(rng.normal(0, 0.3), rng.normal(0, 0.3), rng.normal(0, 0.3));
    const Vec4 U(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec6 tau = model.forces(eta, nu, Vc_W, U).total();
    EXPECT_LT((model.params().M * model.nuDot(eta, nu, Vc_W, U) - tau).norm(), 1e-9 * (1.0 + tau.norm()));
  }
}

TEST(SixDofModel, CoriolisRowTwoIsFossensWpMinusUr) {
  const Mat6 M = angusParams().M;
  const Vec6 nu = (Vec6() << 0.3, -0.2, 0.5, 0.7, 0.11, -0.13).finished();
  const Vec6 C = coriolisVector(M, nu);
  EXPECT_DOUBLE_EQ(C[1], M(1, 1) * (nu[2] * nu[3] - nu[0] * nu[5]));  // (2.34) with A14
  EXPECT_DOUBLE_EQ(C[0], M(0, 0) * (nu[1] * nu[5] - nu[2] * nu[4]));
  EXPECT_DOUBLE_EQ(C[2], M(2, 2) * (nu[0] * nu[4] - nu[1] * nu[3]));
  // Pure translation: no centrifugal terms.
  const Vec6 translation = (Vec6() << 0.3, -0.2, 0.5, 0, 0, 0).finished();
  EXPECT_TRUE(coriolisVector(M, translation).isZero());
}

TEST(SixDofModel, RestoringMomentOpposesTiltAndNetBuoyancyLifts) {
  const SixDofParams p = angusParams();
  Vec6 eta = Vec6::Zero();
  const Vec6 g0 = restoringVector(eta, p.W, p.B, p.H);
  EXPECT_DOUBLE_EQ(g0[2], p.W - p.B);  // -4 N: upwards in NED
  EXPECT_LT(g0[2], 0.0);
  eta[4] = 0.1;  // nose up
  EXPECT_LT(restoringVector(eta, p.W, p.B, p.H)[4], 0.0);
  eta[4] = 0.0;
  eta[3] = 0.1;  // starboard down
  EXPECT_LT(restoringVector(eta, p.W, p.B, p.H)[3], 0.0);
  EXPECT_NEAR(restoringVector(eta, p.W, p.B, p.H)[3], -p.H * p.B * std::sin(0.1), 1e-12);
}

TEST(SixDofModel, HeaveDragTermSignFollowsAbsoluteSurgeAndVanishesAtZero) {
  const SixDofModel model(angusParams());
  const Vec6 eta = Vec6::Zero();
  const Vec3 Vc_W(-0.5, 0, 0);  // relative surge u~ = u + 0.5
  Vec6 nu = Vec6::Zero();
  // At u = 0, sgn(0) = 0: no heave force from B(3,1) although u~ = 0.5.
  EXPECT_NEAR(model.forces(eta, nu, Vc_W, kNoThrust).drag[2], 0.0, 1e-12);
  nu[0] = 0.1;
  const double f = 0.6 * (0.6 + 0.6);  // u~ (|u~| + D_u)
  EXPECT_NEAR(model.forces(eta, nu, Vc_W, kNoThrust).drag[2], 30.0 * f, 1e-9);
  nu[0] = -0.1;  // u~ = 0.4 > 0 but u < 0 flips the sign
  EXPECT_NEAR(model.forces(eta, nu, Vc_W, kNoThrust).drag[2], -30.0 * 0.4 * 1.0, 1e-9);
}

TEST(SixDofModel, HeaveDragTermCanFollowTheRelativeSurgeOrASmoothedSign) {
  SixDofParams p = angusParams();
  p.sign_velocity = SignVelocity::Relative;
  const Vec6 eta = Vec6::Zero();
  const Vec3 Vc_W(-0.5, 0, 0);  // u~ = u + 0.5
  Vec6 nu = Vec6::Zero();
  const double f = 0.5 * (0.5 + 0.6);  // u~ (|u~| + D_u) at u = 0
  // At u = 0 the flow through the thrusters is u~ = 0.5 > 0: the sign term acts in full.
  EXPECT_NEAR(SixDofModel(p).forces(eta, nu, Vc_W, kNoThrust).drag[2], 30.0 * f, 1e-9);
  nu[0] = -0.1;  // u < 0 but u~ = 0.4 > 0: no flip
  EXPECT_NEAR(SixDofModel(p).forces(eta, nu, Vc_W, kNoThrust).drag[2], 30.0 * 0.4 * 1.0, 1e-9);
  // Smoothed: tanh(u / eps) of the absolute surge, continuous through u = 0.
  p.sign_velocity = SignVelocity::Absolute;
  p.sign_smoothing_mps = 0.05;
  nu[0] = 0.02;
  const double g = 0.52 * (0.52 + 0.6);
  EXPECT_NEAR(SixDofModel(p).forces(eta, nu, Vc_W, kNoThrust).drag[2], 30.0 * std::tanh(0.4) * g, 1e-9);
  p.sign_smoothing_mps = -1.0;
  EXPECT_TRUE(p.validate().has_value());
}

// A vehicle drifting with the current has no velocity relative to the water: with zero
// rates and no thrust it feels exactly what a vehicle at rest in still water feels.
TEST(SixDofModel, CurrentActsOnlyThroughTheRelativeVelocity) {
  const SixDofModel model(angusParams());
  Rng rng(22);
  for (int i = 0; i < 50; ++i) {
    Vec6 eta = randomVec6(rng, 0.3);
    const Vec3 Vc_W(rng.normal(0, 0.5), rng.normal(0, 0.5), rng.normal(0, 0.5));
    Vec6 nu = Vec6::Zero();
    nu.head<3>() = bodyCurrent(eta, Vc_W);
    const Vec6 drifting = model.nuDot(eta, nu, Vc_W, kNoThrust);
    const Vec6 still = model.nuDot(eta, Vec6::Zero(), kNoCurrent, kNoThrust);
    EXPECT_LT((drifting - still).norm(), 1e-12);
  }
}

// No thrust, no current, level: the 4 N net buoyancy lifts the vehicle against the heave drag,
// -1300 w (|w| + 0.4) = W - B, so w -> -s with 1300 s (s + 0.4) = 4 N (about 7.5 mm/s up).
// Heave drag pitches the vehicle through B(5,3) (~1e-4 rad), whose restoring term couples
// back through (B - W) s(theta), far below the tolerance.
TEST(SixDofModel, RisesAtTheClosedFormTerminalHeaveSpeed) {
  const SixDofParams p = angusParams();
  const SixDofModel model(p);
  VehicleState s;
  ASSERT_TRUE(propagate(model, s, kNoCurrent, kNoThrust, 120.0).has_value());
  const double w_terminal = -terminalSpeed(p.D[2], (p.B - p.W) / -p.B0(2, 2));
  EXPECT_NEAR(w_terminal, -0.007546, 1e-5);
  EXPECT_NEAR(s.nu[2], w_terminal, 1e-3 * std::abs(w_terminal));
  EXPECT_LT(s.eta[2], 0.0);  // z down: it rose
}

// Full forward thrust port = starboard = 1: (250 + 100) x 2 = 700 N, no yaw or sway force.
// At steady state q = r = 0, so the M coupling and C vanish, and the surge row reads
// -350 u (u + 0.6) + 700 + (B - W) s(theta) = 0. With W = B the closed form is exact, whatever
// pitch (from B(5,1), E(5,1..2)) and heave (from B(3,1)) the motion induces.
TEST(SixDofModel, FullForwardThrustReachesTheClosedFormSurgeSpeed) {
  SixDofParams p = angusParams();
  const Vec4 full(1, 1, 0, 0);
  const double thrust = p.E0.row(0).head<2>().sum() + p.F0.row(0).head<2>().sum();
  ASSERT_DOUBLE_EQ(thrust, 700.0);
  const double u_terminal = terminalSpeed(p.D[0], thrust / -p.B0(0, 0));
  EXPECT_NEAR(u_terminal, 1.1456, 1e-4);

  {
    SixDofParams neutral = p;
    neutral.W = neutral.B;
    const SixDofModel model(neutral);
    VehicleState s;
    ASSERT_TRUE(propagate(model, s, kNoCurrent, full, 80.0).has_value());
    EXPECT_NEAR(s.nu[0], u_terminal, 1e-7);
    EXPECT_GT(s.eta[4], 0.05);  // it does pitch nose up, and that does not matter
    EXPECT_GT(s.nu[2], 0.0);    // B(3,1) u/|u| pushes it down
  }
  {
    // The printed W, B: (B - W) s(theta) ~ 4 x 0.13 = 0.5 N of 700, below 1e-3 in speed.
    const SixDofModel model(p);
    VehicleState s;
    ASSERT_TRUE(propagate(model, s, kNoCurrent, full, 80.0).has_value());
    EXPECT_NEAR(s.nu[0], u_terminal, 1e-3 * u_terminal);
  }
}

// With no thrust, no current and neutral buoyancy (W = B) the mechanical energy
// T + V = 1/2 nu^T sym(M) nu + H B (1 - cos(phi) cos(theta)) decays from a random start.
// The identified M and B are not exactly symmetric, so the decay is checked between samples
// 1 s apart and as a whole.
TEST(SixDofModel, EnergyDecaysWithoutThrustOrCurrent) {
  SixDofParams p = angusParams();
  p.W = p.B;
  const SixDofModel model(p);
  const Mat6 M_sym = 0.5 * (p.M + p.M.transpose());
  const auto energy = [&](const VehicleState& s) {
    return 0.5 * s.nu.dot(M_sym * s.nu) + p.H * p.B * (1.0 - std::cos(s.eta[3]) * std::cos(s.eta[4]));
  };
  Rng rng(23);
  for (int run = 0; run < 20; ++run) {
    VehicleState s;
    s.nu = randomVec6(rng, 0.4);
    s.eta.tail<3>() = Vec3(rng.normal(0, 0.2), rng.normal(0, 0.2), rng.normal(0, 1.0));
    const double e0 = energy(s);
    double e_prev = e0;
    for (int k = 0; k < 60; ++k) {
      ASSERT_TRUE(propagate(model, s, kNoCurrent, kNoThrust, 1.0).has_value());
      const double e = energy(s);
      EXPECT_LE(e, e_prev * (1.0 + 1e-9)) << "run " << run << " t " << k + 1;
      e_prev = e;
    }
    // Linearised, the slowest mode (surge) loses energy at 2 |B11| D_u / M11 = 0.233 /s, and the
    // quadratic drag only adds to it: after 60 s, e < e0 exp(-14.0) = 8.6e-7 e0 (measured <= 1.5e-7).
    EXPECT_LT(e_prev, e0 * std::exp(-2.0 * 350.0 * 0.6 / 1800.0 * 60.0));
  }
}

TEST(SixDofModel, ValidateNamesTheBadParameter) {
  const SixDofParams good = angusParams();
  {
    SixDofParams p = good;
    p.M(2, 2) = -1.0;
    ASSERT_TRUE(p.validate());
    EXPECT_EQ(p.validate()->key, "M[2][2]");
  }
  {
    SixDofParams p = good;
    p.E_u(0, 3) = std::nan("");
    ASSERT_TRUE(p.validate());
    EXPECT_EQ(p.validate()->key, "E_u[0][3]");
  }
  {
    SixDofParams p = good;
    p.W = -6027;
    EXPECT_EQ(p.validate()->key, "W");
  }
  {
    SixDofParams p = good;
    p.M.setConstant(1000.0);  // positive diagonal, rank 1
    ASSERT_TRUE(p.validate());
    EXPECT_EQ(p.validate()->key, "M");
  }
  EXPECT_THROW(SixDofModel{SixDofParams{}}, std::logic_error);
}

}  // namespace
}  // namespace seahold::vehicle
