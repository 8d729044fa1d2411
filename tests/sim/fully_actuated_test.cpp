// The BlueROV2 Heavy held by its camera: the fully actuated 2 1/2 D law (2.5d-6dof) through the
// wrench allocator, on ideal points and on rendered images.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "../io/temp_file.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/sim/attitude_hold.hpp"
#include "seahold/sim/run.hpp"
#include "seahold/vehicle/fossen_capacity.hpp"

namespace seahold::sim {
namespace {

io::Scenario preset(const std::string& name, std::vector<std::string> sets = {}) {
  return io::loadScenario({.preset = name, .sets = std::move(sets)});
}

// Ideal points, the preset's current (-0.2, -0.1, -0.1) m/s: the integral holds the drag, and
// roll and pitch are controlled, so the station is held without the A9 offset: on station
// (A4: the final-window mean within 1 cm) and level.
TEST(FullyActuated, BlueRov2HoldsOnPointsUnderTheDefaultCurrent) {
  const Outcome o = runScenario(preset("bluerov2-points"));
  ASSERT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_TRUE(o.on_station);
  EXPECT_LT(o.final_position_error_m.value().norm(), 0.01);
  EXPECT_LT(o.final_orientation_error_deg.value().norm(), 0.5);
}

/// The BlueROV2's static surge capacity against the nose (vehicle/fossen_capacity.hpp), m/s.
double surgeCapacity() {
  const auto model = io::loadScenarioVehicle(preset("bluerov2-points"));
  const auto capacity = vehicle::fossenCurrentCapacity(dynamic_cast<const vehicle::FossenModel&>(*model).params());
  EXPECT_TRUE(capacity.has_value());
  double surge = 0.0;
  for (const auto& c : capacity.value())
    if (c.dof == 0 && c.sign < 0) surge = c.speed_mps;
  return surge;
}

std::string surgeCurrent(double speed) { return fmt::format("current=[{},0,0]", -speed); }

// Half the static surge capacity, against the nose: held on station.
TEST(FullyActuated, BlueRov2HoldsOnPointsAtHalfItsSurgeCapacity) {
  const double surge = surgeCapacity();
  ASSERT_GT(surge, 0.3);
  const Outcome o = runScenario(preset("bluerov2-points", {surgeCurrent(0.5 * surge)}));
  ASSERT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_TRUE(o.on_station);
}

// The inner loop's moments: the law's force and yaw moment pass through; roll and pitch are
// -Kp (angle - target) - Ki (integral so far) - Kd rate, the integral advancing by error x h.
TEST(AttitudeHold, ReplacesOnlyTheRollAndPitchMoments) {
  AttitudeHoldLoop hold({.rate_hz = 50, .Kp = Vec2(13, 11), .Kd = Vec2(3, 2), .Ki = Vec2(5, 4)}, Vec2(0.02, 0.0));
  vehicle::VehicleState s;
  s.eta << 1, 2, 3, 0.1, -0.2, 0.3;
  s.nu << 0.1, 0.2, 0.3, 0.05, -0.04, 0.5;
  Vec6 tau;
  tau << 10, -5, 2, 0.7, -0.6, 0.4;
  const Vec6 first = hold.apply(tau, s, 0.02);
  EXPECT_EQ(first.head<3>(), tau.head<3>());
  EXPECT_EQ(first(5), tau(5));
  EXPECT_NEAR(first(3), -13 * (0.1 - 0.02) - 3 * 0.05, 1e-15);  // no integral yet
  EXPECT_NEAR(first(4), -11 * -0.2 - 2 * -0.04, 1e-15);
  const Vec6 second = hold.apply(tau, s, 0.02);
  EXPECT_NEAR(second(3), first(3) - 5 * 0.02 * (0.1 - 0.02), 1e-15);
  EXPECT_NEAR(second(4), first(4) - 4 * 0.02 * -0.2, 1e-15);
  EXPECT_NEAR(hold.integral()(0), 2 * 0.02 * 0.08, 1e-15);
  EXPECT_EQ(hold.steps(0.2), 10);
  EXPECT_EQ(AttitudeHoldLoop({.rate_hz = 4.0}, Vec2::Zero()).steps(0.2), 1);
}

// At 0.9 of the surge capacity the relative flow is far above the pitch divergence speed of the
// visual-rate law (vehicle::munkDivergenceSpeed with its K_P: 0.38 m/s), and the vehicle is lost
// in pitch; the 50 Hz attitude hold (K_P = 13 N m/rad: divergence above 1.08 m/s) keeps it level
// and the station is held.
TEST(FullyActuated, AnAttitudeHoldKeepsTheBlueRov2OnStationNearItsSurgeCapacity) {
  const double surge = surgeCapacity();
  const Outcome visual = runScenario(preset("bluerov2-points", {surgeCurrent(0.9 * surge)}));
  EXPECT_NE(visual.status, Status::Held);
  const Outcome held = runScenario(preset("bluerov2-points-attitude-hold", {surgeCurrent(0.9 * surge)}));
  ASSERT_EQ(held.status, Status::Held) << held.stop_reason;
  EXPECT_TRUE(held.on_station);
  EXPECT_LT(std::abs(held.final_orientation_error_deg.value()(1)), 1.0);
}

// Rendered gravel and the tracker in the loop, cut to 120 s and judged over its last 40 s
// (the settling takes about 45 s): held on station, the tracker keeping its features.
TEST(FullyActuated, BlueRov2HoldsOnImagesInAShortRun) {
  const Outcome o = runScenario(preset("bluerov2-2.5d-images", {"duration=120", "settle_window=40"}));
  ASSERT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_TRUE(o.on_station);
  EXPECT_GE(o.min_features, 20);
}

// In an oblique flow (-0.45, -0.3, -0.2) m/s the Munk moments (m_A,33 - m_A,11) u_r w_r and
// (m_A,22 - m_A,33) v_r w_r are steady, about 1.1 and 0.7 N m: the hold's K_P alone leaves a
// tilt of several degrees (moment / (K_P + z_B B), 14.3 N m/rad), its integral takes it out.
TEST(FullyActuated, TheAttitudeHoldsIntegralTakesOutTheTiltOfAnObliqueFlow) {
  const std::string oblique = "current=[-0.45,-0.3,-0.2]";
  const Outcome p_only = runScenario(preset("bluerov2-points-attitude-hold", {oblique, "control.attitude_hold.Ki=[0,0]"}));
  ASSERT_EQ(p_only.status, Status::Held) << p_only.stop_reason;
  EXPECT_GT(p_only.final_orientation_error_deg.value().head<2>().norm(), 2.0);
  const Outcome pi = runScenario(preset("bluerov2-points-attitude-hold", {oblique}));
  ASSERT_EQ(pi.status, Status::Held) << pi.stop_reason;
  EXPECT_LT(pi.final_orientation_error_deg.value().head<2>().norm(), 0.05);
  EXPECT_TRUE(pi.on_station);
}

// A third vehicle is a data file only: the README's example, a standard (6-thruster) BlueROV2
// whose two side-mounted vertical thrusters cannot pitch it (`underactuated: [pitch]`), is held
// by the same 2.5d-6dof law through its own allocation; its pitch is left to its hydrostatic
// stiffness.
TEST(FullyActuated, AThirdVehicleFromAFileIsHeldWithItsPitchUnactuated) {
  const std::string file = R"(model: fossen
name: BlueROV2
mass_kg: 11.5
volume_m3: 0.0115
rho_kgpm3: 1000
g_mps2: 9.82
inertia_kgm2: [0.21, 0.245, 0.245]
r_G_m: [0, 0, 0]
r_B_m: [0, 0, -0.02]
added_mass: [5.5, 12.7, 14.57, 0.12, 0.12, 0.12]
linear_damping: [4.03, 6.22, 5.18, 0.07, 0.07, 0.07]
quadratic_damping: [18.18, 21.66, 36.99, 1.55, 1.55, 1.55]
thruster_curves:
  t200: {odd_polynomial: [8.9, 176.0, -404.1, 389.9, -140.3], command_range: [-0.97, 0.97], samples: 195}
thrusters:
  - {name: front_right, position_m: [ 0.156,  0.111, 0], direction: [1, -1, 0], curve: t200}
  - {name: front_left,  position_m: [ 0.156, -0.111, 0], direction: [1,  1, 0], curve: t200}
  - {name: rear_right,  position_m: [-0.156,  0.111, 0], direction: [-1, -1, 0], curve: t200}
  - {name: rear_left,   position_m: [-0.156, -0.111, 0], direction: [-1,  1, 0], curve: t200}
  - {name: vert_right,  position_m: [0,  0.111, 0], direction: [0, 0, -1], curve: t200}
  - {name: vert_left,   position_m: [0, -0.111, 0], direction: [0, 0, -1], curve: t200}
underactuated: [pitch]
)";
  const auto path = testing::writeTempFile("fully-actuated", "bluerov2-standard.yaml", file);
  const Outcome o = runScenario(preset("bluerov2-points", {"vehicle=" + path.string()}));
  ASSERT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_LT(o.final_position_error_m.value().norm(), 0.05);
  EXPECT_LT(std::abs(o.final_orientation_error_deg.value()(0)), 0.5);  // roll is actuated
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
}  // namespace seahold::sim
