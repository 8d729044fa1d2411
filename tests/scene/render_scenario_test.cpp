#include "seahold/scene/render_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seahold/core/error.hpp"

namespace seahold::scene {
namespace {

TEST(RenderScenario, EmptyGivesChapter5Defaults) {
  const RenderScenario sc = parseRenderScenario("", "empty.yaml");
  EXPECT_EQ(sc.options.seabed.texture.type, SeabedType::Gravel);
  EXPECT_DOUBLE_EQ(sc.options.seabed.distance_m, 1.1);
  EXPECT_DOUBLE_EQ(sc.options.lamp.power_w, 150.0);
  EXPECT_DOUBLE_EQ(sc.trajectory.frame_rate_hz, 5.0);
  EXPECT_TRUE(sc.noise);
}

TEST(RenderScenario, ReadsEveryGroup) {
  const RenderScenario sc = parseRenderScenario(R"(
seabed: {type: hose_pipe, seed: 7, distance_m: 1.5, slope_deg: 10, slope_azimuth_deg: 90}
lamp: {level_percent: 35, position_m: [0.1, 0.2, 0.0]}
water: {attenuation_per_m: 0.4, veiling_fraction: 0.1}
sensor: {noise: false, seed: 3, read_noise_dn: 2}
marine_snow: {enabled: true, density_per_m3: 50, drift_m_s: [0, 0, 0.01]}
trajectory:
  start: {x_m: 0.1, z_m: -0.2, yaw_deg: 90}
  speed_m_s: 0.03
  angle_deg: 45
  amplitude_m: 0.15
  frames: 100
  frame_rate_hz: 5
)", "s.yaml");
  const auto& o = sc.options;
  EXPECT_EQ(o.seabed.texture.type, SeabedType::HosePipe);
  EXPECT_EQ(o.seabed.texture.seed, 7u);
  EXPECT_NEAR(o.seabed.slope_rad, 10 * M_PI / 180, 1e-15);
  EXPECT_DOUBLE_EQ(o.lamp.level_percent, 35);
  EXPECT_DOUBLE_EQ(o.lamp.position_c.y(), 0.2);
  EXPECT_DOUBLE_EQ(o.water.attenuation_per_m, 0.4);
  EXPECT_FALSE(sc.noise);
  EXPECT_EQ(sc.noise_seed, 3u);
  EXPECT_TRUE(o.snow.enabled);
  EXPECT_EQ(sc.trajectory.frames, 100);
  EXPECT_NEAR(sc.trajectory.wMc_start.R(1, 0), 1.0, 1e-12);  // yaw 90 deg
  // Back and forth: 0.15 m out after 5 s at 3 cm/s, back at the start after 10 s.
  const Vec3 dir(std::cos(M_PI / 4), std::sin(M_PI / 4), 0);
  EXPECT_TRUE((sc.trajectory.poseAt(25).t - sc.trajectory.wMc_start.t).isApprox(0.15 * dir, 1e-12));
  EXPECT_LT((sc.trajectory.poseAt(50).t - sc.trajectory.wMc_start.t).norm(), 1e-12);
  EXPECT_TRUE((sc.trajectory.poseAt(10).t - sc.trajectory.wMc_start.t).isApprox(0.06 * dir, 1e-12));
}

TEST(RenderScenario, ImagePathResolvesToDataFolder) {
  const RenderScenario sc = parseRenderScenario("seabed: {type: image}", "");
  EXPECT_NE(sc.options.seabed.texture.image_path.find("textures/gravel.png"), std::string::npos);
}

void expectRefused(const std::string& yaml, const std::string& key) {
  try {
    parseRenderScenario(yaml, "bad.yaml");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.file(), "bad.yaml");
  }
}

TEST(RenderScenario, RefusesBadInput) {
  expectRefused("sebed: {}", "sebed");
  expectRefused("seabed: {type: sand}", "seabed.type");
  expectRefused("seabed: {colour: red}", "seabed.colour");
  expectRefused("seabed: {distance_m: far}", "seabed.distance_m");
  expectRefused("seabed: {slope_deg: 85}", "seabed");
  expectRefused("lamp: {level_percent: 120}", "lamp");
  expectRefused("lamp: {position_m: [1, 2]}", "lamp.position_m");
  expectRefused("water: {attenuation_per_m: -1}", "water");
  expectRefused("sensor: {noise: maybe}", "sensor.noise");
  expectRefused("trajectory: {frames: 0}", "trajectory");
  expectRefused("trajectory: {start: {z_m: 2.0}}", "trajectory.start");
  expectRefused("trajectory: {start: {w_m: 2.0}}", "trajectory.start.w_m");
  expectRefused("seabed: [1, 2]", "seabed");
  expectRefused("seabed: {type: gravel", "");
  EXPECT_THROW(loadRenderScenario("/nonexistent/scene.yaml"), InputError);
}

}  // namespace
}  // namespace seahold::scene
