// The `fossen` kind on the shipped BlueROV2 Heavy file: every expected number is derived by hand
// from the file's parameters (von Benzon et al. 2022, Table A1) and the closed forms below.
#include "seahold/vehicle/fossen_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "angus_fixture.hpp"
#include "seahold/core/random.hpp"
#include "seahold/vehicle/fossen_capacity.hpp"
#include "seahold/vehicle/propagator.hpp"

namespace seahold::vehicle {
namespace {

FossenParams bluerov() { return std::get<FossenParams>(io::readVehicleFile(test::vehicleDataFile("bluerov2-heavy")).params); }

// Table A1: m = 13.5 kg, V = 0.0134 m^3, rho = 1000, g = 9.82, r_B = (0, 0, -0.01) m.
constexpr double kW = 13.5 * 9.82, kB = 1000 * 9.82 * 0.0134;
// The paper's T200 fit at the end of its monotonic range (the file's command_range).
double t200Fit(double V) {
  const double V2 = V * V;
  return V * (8.9 + V2 * (176.0 + V2 * (-404.1 + V2 * (389.9 - 140.3 * V2))));
}

TEST(FossenModel, ReadsTheBlueRov2HeavyFile) {
  const FossenParams p = bluerov();
  EXPECT_NEAR(p.W, 132.57, 1e-9);
  EXPECT_NEAR(p.B, 131.588, 1e-9);
  EXPECT_EQ(p.thrusters.size(), 8);
  const Mat6 M = p.massMatrix();
  EXPECT_NEAR(M(0, 0), 13.5 + 6.36, 1e-12);
  EXPECT_NEAR(M(5, 5), 0.37 + 0.222, 1e-12);
  // The paper's allocation matrix, from the positions and directions.
  const AllocationMatrix T = p.thrusters.allocationMatrix();
  const double c = std::sqrt(0.5);
  EXPECT_NEAR(T(0, 0), c, 1e-12);
  EXPECT_NEAR(T(1, 0), -c, 1e-12);
  EXPECT_NEAR(T(5, 0), -(0.156 + 0.111) * c, 1e-12);  // -0.1888
  EXPECT_NEAR(T(5, 1), (0.156 + 0.111) * c, 1e-12);
  EXPECT_NEAR(T(2, 4), -1.0, 1e-12);
  EXPECT_NEAR(T(3, 4), 0.218, 1e-12);
  EXPECT_NEAR(T(4, 4), 0.12, 1e-12);
  EXPECT_NEAR(T(4, 5), -0.12, 1e-12);
  EXPECT_NEAR(T(3, 6), -0.218, 1e-12);
  EXPECT_NEAR(T.block(3, 0, 2, 4).norm(), 0.0, 1e-15);
  EXPECT_NEAR(T.block(0, 4, 2, 4).norm(), 0.0, 1e-15);
  // Both ends of the sampled fit.
  EXPECT_NEAR(p.thrusters.thrusters[0].curve.maxThrust(), t200Fit(0.97), 1e-12);
  EXPECT_NEAR(p.thrusters.thrusters[0].curve.minThrust(), -t200Fit(0.97), 1e-12);
}

// The rigid-body and added-mass Coriolis forces do no work: nu^T C(nu) nu = 0 (skew-symmetric C).
TEST(FossenModel, CoriolisForcesDoNoWork) {
  const FossenParams p = bluerov();
  Rng rng(7);
  for (int k = 0; k < 20; ++k) {
    Vec6 nu;
    for (int i = 0; i < 6; ++i) nu[i] = rng.normal(0.0, 0.5);
    EXPECT_NEAR(nu.dot(coriolisTimesVelocity(p.rigidBodyMass(), nu)), 0.0, 1e-12);
    EXPECT_NEAR(nu.dot(coriolisTimesVelocity(p.added_mass, nu)), 0.0, 1e-12);
  }
}

// Hover: at rest with no thrust the vehicle sinks with (W - B) / (m + Z_wdot); the four vertical
// thrusters each giving (W - B) / 4 upwards hold it; without thrust it settles at the heave speed
// where the drag balances W - B: 33.0 w + 190 w^2 = W - B.
TEST(FossenModel, HoverBalancesWeightMinusBuoyancy) {
  const FossenModel model(bluerov());
  const Vec6 rest = Vec6::Zero();
  Eigen::VectorXd U = Eigen::VectorXd::Zero(8);
  EXPECT_NEAR(model.nuDot(rest, rest, Vec3::Zero(), U)[2], (kW - kB) / (13.5 + 18.68), 1e-12);
  const ThrustCurve& curve = model.params().thrusters.thrusters[4].curve;
  for (int i = 4; i < 8; ++i) U[i] = curve.commandFor((kW - kB) / 4.0);
  EXPECT_NEAR(model.nuDot(rest, rest, Vec3::Zero(), U).norm(), 0.0, 1e-12);

  VehicleState s;
  ASSERT_TRUE(propagate(model, s, Vec3::Zero(), Eigen::VectorXd::Zero(8), 20.0));
  const double w = (-33.0 + std::sqrt(33.0 * 33.0 + 4 * 190.0 * (kW - kB))) / (2 * 190.0);  // 0.0258 m/s
  EXPECT_NEAR(s.nu[2], w, 1e-6 * w);
  EXPECT_NEAR(s.eta[3], 0.0, 1e-12);
  EXPECT_NEAR(s.eta[4], 0.0, 1e-12);
}

// Full surge: the front thrusters forward, the rear ones reversed (their directions point aft),
// all saturated: X = 4 F(0.97) cos 45 deg with no sway force or yaw moment; the speed settles
// where 13.7 u + 141 u^2 = X.
TEST(FossenModel, SurgeSpeedAtFullThrustBalancesDamping) {
  const FossenModel model(bluerov());
  Eigen::VectorXd U = Eigen::VectorXd::Zero(8);
  U << 1, 1, -1, -1, 0, 0, 0, 0;  // saturate at +-0.97
  const double X = 4 * t200Fit(0.97) * std::sqrt(0.5);  // 86.6 N
  const Vec6 tau = model.params().thrusters.wrench(U);
  EXPECT_NEAR(tau[0], X, 1e-9);
  EXPECT_NEAR(tau.tail<5>().norm(), 0.0, 1e-9);
  VehicleState s;
  // Hold the depth so that only surge moves: the hover command on the vertical thrusters.
  const ThrustCurve& curve = model.params().thrusters.thrusters[4].curve;
  for (int i = 4; i < 8; ++i) U[i] = curve.commandFor((kW - kB) / 4.0);
  ASSERT_TRUE(propagate(model, s, Vec3::Zero(), U, 15.0));
  const double u = (-13.7 + std::sqrt(13.7 * 13.7 + 4 * 141.0 * X)) / (2 * 141.0);  // 0.736 m/s
  EXPECT_NEAR(s.nu[0], u, 1e-6);
  EXPECT_NEAR(s.nu.tail<5>().norm(), 0.0, 1e-9);

  // In a current the same thrust holds the vehicle still against a head current of speed u.
  VehicleState held;
  ASSERT_TRUE(propagate(model, held, Vec3(-u, 0, 0), U, 15.0));
  EXPECT_NEAR(held.nu[0], 0.0, 1e-6);
}

// Small roll and pitch oscillations: stiffness k = z_G W - z_B B = 0.01 B (Fossen 4.6), inertia
// I + added; roll has no linear damping (period 2 pi sqrt(I/k) = 3.67 s), pitch has
// D_lin = 0.8: zeta = 0.8 / (2 sqrt(k I)) = 0.577 and zero crossings pi / omega_d apart.
double firstHalfPeriod(const FossenModel& model, int axis) {
  VehicleState s;
  s.eta[axis] = 0.005;
  std::vector<double> crossings;
  double t = 0.0, prev = s.eta[axis];
  const double h = 0.005;
  Eigen::VectorXd U = Eigen::VectorXd::Zero(8);
  while (crossings.size() < 2 && t < 20.0) {
    EXPECT_TRUE(propagate(model, s, Vec3::Zero(), U, h));
    t += h;
    const double now = s.eta[axis];
    if ((prev > 0) != (now > 0)) crossings.push_back(t - h * now / (now - prev));
    prev = now;
  }
  return crossings.size() == 2 ? crossings[1] - crossings[0] : 0.0;
}

TEST(FossenModel, FreeRollAndPitchPeriods) {
  const FossenModel model(bluerov());
  const double k = 0.01 * kB;
  const double T_roll = 2 * std::numbers::pi * std::sqrt((0.26 + 0.189) / k);  // 3.670 s
  EXPECT_NEAR(2 * firstHalfPeriod(model, 3), T_roll, 0.01 * T_roll);
  const double I = 0.23 + 0.135, w0 = std::sqrt(k / I), zeta = 0.8 / (2 * std::sqrt(k * I));
  const double T_pitch = 2 * std::numbers::pi / (w0 * std::sqrt(1 - zeta * zeta));  // 4.05 s
  EXPECT_NEAR(2 * firstHalfPeriod(model, 4), T_pitch, 0.01 * T_pitch);
}

// The added-mass (Munk) moment: in a relative flow U along x the added-mass Coriolis terms give
// a pitch moment (m_A,33 - m_A,11) u_r w_r and, in a flow along y, a roll moment
// -(m_A,33 - m_A,22) v_r w_r, which turn the flat vehicle broadside to the flow (Fossen 2011,
// 6.5). Linearised about level, the pitch stiffness is z_B B - (18.68 - 6.36) U^2 and the roll
// stiffness z_B B - (18.68 - 7.12) U^2: the free vehicle diverges in pitch above
// sqrt(1.316 / 12.32) = 0.327 m/s of relative flow, and in roll above 0.337 m/s.
TEST(FossenModel, MunkMomentOpposesTheRestoringMomentInAFlow) {
  const FossenParams p = bluerov();
  const FossenModel model(p);
  const Mat6 M = p.massMatrix();
  const double zB_B = 0.01 * kB, h = 1e-5;
  for (const double U : {0.0, 0.2, 0.5}) {
    for (const int axis : {0, 1}) {  // the flow along x (pitch) or along y (roll)
      const int dof = axis == 0 ? 4 : 3;
      auto moment = [&](double angle) {
        Vec6 eta = Vec6::Zero();
        eta(dof) = angle;
        Vec3 Vc_W = Vec3::Zero();
        Vc_W(axis) = U;  // the vehicle at rest in a current: nu_r = -R^T Vc
        return (M * model.nuDotForWrench(eta, Vec6::Zero(), Vc_W, Vec6::Zero()))(dof);
      };
      const double stiffness = -(moment(h) - moment(-h)) / (2 * h);
      const double munk = axis == 0 ? 18.68 - 6.36 : 18.68 - 7.12;
      EXPECT_NEAR(stiffness, zB_B - munk * U * U, 1e-6) << "U " << U << " axis " << axis;
    }
  }
  EXPECT_NEAR(munkDivergenceSpeed(p, 4), std::sqrt(zB_B / (18.68 - 6.36)), 1e-12);  // 0.327 m/s
  EXPECT_NEAR(munkDivergenceSpeed(p, 3), std::sqrt(zB_B / (18.68 - 7.12)), 1e-12);  // 0.337 m/s
  EXPECT_NEAR(munkDivergenceSpeed(p, 4, 0.5), std::sqrt((zB_B + 0.5) / (18.68 - 6.36)), 1e-12);
  // A vehicle whose heave added mass is the smaller does not diverge.
  FossenParams slender = p;
  slender.added_mass(0, 0) = 30.0;
  EXPECT_TRUE(std::isinf(munkDivergenceSpeed(slender, 4)));
}

// Static current capacity per axis, from the allocation module's attainable set: the Heavy's
// horizontal thrusters give 4 F(0.97) cos 45 deg in surge and in sway (the vertical ones hold the
// hover), the vertical ones 4 F(0.97) in heave, less W - B against a current pushing down (+z),
// plus it against one pushing up; the speed is where the drag equals that force.
TEST(FossenModel, StaticCurrentCapacityPerAxis) {
  const auto cap = fossenCurrentCapacity(bluerov());
  ASSERT_TRUE(cap) << cap.message();
  ASSERT_EQ(cap->size(), 6u);
  const double F = t200Fit(0.97), horizontal = 4 * F * std::sqrt(0.5), vertical = 4 * F;
  const double expected_force[3][2] = {{horizontal, horizontal}, {horizontal, horizontal},
                                       {vertical - (kW - kB), vertical + (kW - kB)}};
  const double D_lin[3] = {13.7, 0.0, 33.0}, D_quad[3] = {141.0, 217.0, 190.0};
  for (const AxisCurrentCapacity& c : *cap) {
    const double f = expected_force[c.dof][c.sign > 0 ? 0 : 1];
    EXPECT_NEAR(c.max_force_N, f, 1e-6 * f) << c.dof << " " << c.sign;
    const double v = (-D_lin[c.dof] + std::sqrt(D_lin[c.dof] * D_lin[c.dof] + 4 * D_quad[c.dof] * f)) / (2 * D_quad[c.dof]);
    EXPECT_NEAR(c.speed_mps, v, 1e-6) << c.dof << " " << c.sign;
  }
  // Surge: the speed at full thrust of SurgeSpeedAtFullThrustBalancesDamping, 0.736 m/s.
  EXPECT_NEAR((*cap)[0].speed_mps, 0.736, 0.001);
}

TEST(ThrustCurve, InterpolatesAndInvertsMonotonically) {
  ThrustCurve c{{-1.0, -0.1, 0.1, 1.0}, {-30.0, 0.0, 0.0, 40.0}};
  ASSERT_FALSE(c.validate("c"));
  EXPECT_DOUBLE_EQ(c.thrust(0.55), 20.0);
  EXPECT_DOUBLE_EQ(c.thrust(-0.55), -15.0);
  EXPECT_DOUBLE_EQ(c.thrust(2.0), 40.0);    // saturates
  EXPECT_DOUBLE_EQ(c.thrust(-2.0), -30.0);
  EXPECT_DOUBLE_EQ(c.commandFor(20.0), 0.55);
  EXPECT_DOUBLE_EQ(c.commandFor(0.0), 0.0);  // the dead band's midpoint
  EXPECT_DOUBLE_EQ(c.commandFor(99.0), 1.0);
  for (double f = -30.0; f <= 40.0; f += 0.7) EXPECT_NEAR(c.thrust(c.commandFor(f)), f, 1e-12);
  c.thrust_N[2] = -1.0;
  ASSERT_TRUE(c.validate("c"));
  EXPECT_EQ(c.validate("c")->key, "c.thrust[2]");
}

TEST(ThrustCurve, ThePublishedT200CurveAt14VIsAsymmetric) {
  const ThrustCurve c = io::readThrustCurveFile(test::vehicleDataFile("bluerov2-heavy").parent_path().parent_path() /
                                                "thrusters" / "t200-14v.yaml");
  EXPECT_DOUBLE_EQ(c.minCommand(), 1100.0);
  EXPECT_DOUBLE_EQ(c.maxCommand(), 1900.0);
  EXPECT_GT(c.maxThrust(), 1.25 * -c.minThrust());  // forward ~30 % stronger than reverse
  EXPECT_DOUBLE_EQ(c.thrust(1500.0), 0.0);
}

}  // namespace
}  // namespace seahold::vehicle
