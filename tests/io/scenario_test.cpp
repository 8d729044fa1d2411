#include "seahold/io/scenario.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "seahold/core/error.hpp"
#include "temp_file.hpp"

namespace seahold::io {
namespace {

namespace fs = std::filesystem;

fs::path writeTemp(const std::string& name, const std::string& text) {
  return seahold::testing::writeTempFile("scenario-test", name, text);
}

/// Loads a scenario text and returns the InputError it raises.
InputError refusal(const std::string& text, std::vector<std::string> sets = {}) {
  const fs::path p = writeTemp("bad.yaml", text);
  try {
    loadScenario({.file = p, .sets = std::move(sets)});
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "scenario was accepted: " << text;
  return InputError("", "", "", "");
}

TEST(Scenario, DefaultsAreTheThesisChapter6Setup) {
  const Scenario sc = loadScenario({});
  ASSERT_EQ(sc.target_points.size(), 5u);
  EXPECT_DOUBLE_EQ(sc.target_points[4].x(), 0.5);
  EXPECT_DOUBLE_EQ(sc.control.Ts, 0.2);
  EXPECT_DOUBLE_EQ(sc.control.Kp[0], 6.0);
  EXPECT_DOUBLE_EQ(sc.control.Ki[5], 0.01);
  EXPECT_DOUBLE_EQ(sc.camera.alpha_x, 801.6);
  EXPECT_TRUE(fs::exists(sc.vehicle_file));
}

TEST(Scenario, PresetChainAndSetOverridesApplyInOrder) {
  const Scenario sc = loadScenario({.preset = "ch6-slow-pid-bounded", .sets = {"current.0=-0.45", "control.Ts=0.1"}});
  EXPECT_TRUE(sc.image_bounded);               // from ch6-slow-pid-bounded
  EXPECT_DOUBLE_EQ(sc.control.Kp[0], 0.1);     // from ch6-slow-pid
  EXPECT_DOUBLE_EQ(sc.current_W.y(), -0.1);    // from ch6-run1
  EXPECT_DOUBLE_EQ(sc.current_W.x(), -0.45);   // from --set, by index
  EXPECT_DOUBLE_EQ(sc.control.Ts, 0.1);
  const Scenario whole = loadScenario({.sets = {"current=[-0.45,-0.15,-0.05]"}});
  EXPECT_DOUBLE_EQ(whole.current_W.z(), -0.05);
}

TEST(Scenario, FileGivesOnlyWhatItChanges) {
  const fs::path p = writeTemp("run2-short.yaml", "preset: ch6-run2\nduration: 50\n");
  const Scenario sc = loadScenario({.file = p});
  EXPECT_DOUBLE_EQ(sc.current_W.x(), -0.6);
  EXPECT_DOUBLE_EQ(sc.duration, 50.0);
  EXPECT_NE(sc.resolved_yaml.find("duration: 50"), std::string::npos);
}

TEST(Scenario, UnknownKeyIsRefusedWithItsName) {
  const InputError e = refusal("controll:\n  Ts: 0.1\n");
  EXPECT_EQ(e.key(), "controll");
  EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
  EXPECT_EQ(refusal("control:\n  Tss: 0.1\n").key(), "control.Tss");
}

TEST(Scenario, WrongTypesNaNAndNegativePeriodAreRefused) {
  EXPECT_EQ(refusal("control:\n  Ts: fast\n").key(), "control.Ts");
  EXPECT_EQ(refusal("control:\n  Ts: -0.2\n").key(), "control.Ts");
  EXPECT_EQ(refusal("control:\n  Kp: [1, .nan, 1, 0, 0, 1]\n").key(), "control.Kp.1");
  EXPECT_EQ(refusal("current: [0, 0]\n").key(), "current");
  EXPECT_EQ(refusal("current: -0.2\n").key(), "current");
  EXPECT_EQ(refusal("control:\n  lambda: .inf\n").key(), "control.lambda");
  EXPECT_EQ(refusal("control:\n  scheme: 3d\n").key(), "control.scheme");
  EXPECT_EQ(refusal("duration: 0\n").key(), "duration");
  EXPECT_EQ(refusal("control:\n  Kd: [1, 1, 1, 0, 0, -3]\n").key(), "control.Kd");
}

TEST(Scenario, SettleDwellIsNonNegativeAndLimitCyclePositive) {
  const Scenario sc = loadScenario({});
  EXPECT_DOUBLE_EQ(sc.settle_dwell, 30.0);
  EXPECT_DOUBLE_EQ(sc.max_limit_cycle, 0.10);
  EXPECT_DOUBLE_EQ(loadScenario({.sets = {"settle_dwell=12", "max_limit_cycle=0.5"}}).settle_dwell, 12.0);
  EXPECT_DOUBLE_EQ(loadScenario({.sets = {"settle_dwell=0"}}).settle_dwell, 0.0);  // no dwell asked
  EXPECT_EQ(refusal("settle_dwell: -1\n").key(), "settle_dwell");
  EXPECT_EQ(refusal("settle_dwell: .inf\n").key(), "settle_dwell");
  EXPECT_EQ(refusal("max_limit_cycle: -0.1\n").key(), "max_limit_cycle");
  EXPECT_EQ(refusal("max_limit_cycle: .nan\n").key(), "max_limit_cycle");
}

TEST(Scenario, TimeLimitsAreCheckedAtLoad) {
  // duration shorter than one control period: no period would run.
  EXPECT_EQ(refusal("duration: 0.1\n").key(), "duration");
  EXPECT_NO_THROW(loadScenario({.sets = {"duration=0.2"}}));
  EXPECT_EQ(refusal("integration_step: 1.0e-6\n").key(), "integration_step");
  // 1e-5 s is allowed by itself, but 0.2 s / 1e-5 s = 2e4 RK4 steps a period is not.
  const InputError steps = refusal("integration_step: 1.0e-5\n");
  EXPECT_EQ(steps.key(), "integration_step");
  EXPECT_NE(steps.expected().find("10^4"), std::string::npos);
  EXPECT_NO_THROW(loadScenario({.sets = {"integration_step=2e-5"}}));  // exactly 1e4 steps
  EXPECT_EQ(refusal("integration_step: 0.3\n").key(), "integration_step");  // longer than Ts
}

TEST(Scenario, ImageOnlyFaultsOnThePointSensorAreRefused) {
  for (const char* type : {"lamp", "occluder", "marine_snow"}) {
    const InputError e = refusal(std::string("faults:\n  - {type: ") + type + ", start: 1, duration: 1, severity: 0.5}\n");
    EXPECT_EQ(e.key(), "faults.0.type") << type;
    EXPECT_NE(e.expected().find("sensor: images"), std::string::npos) << type;
  }
  EXPECT_NO_THROW(loadScenario({.sets = {"sensor=images", "faults=[{type: lamp, start: 1, duration: 1, severity: 0.5}]"}}));
  EXPECT_NO_THROW(loadScenario({.sets = {"faults=[{type: dropped_frames, start: 1, duration: 1}]"}}));
}

TEST(Scenario, RendererOptionsAreRangeCheckedByKey) {
  EXPECT_EQ(refusal("seabed:\n  distance: 20000\n").key(), "seabed.distance");
  EXPECT_EQ(refusal("seabed:\n  exposure_gain: 1.0e9\n").key(), "seabed.exposure_gain");
  EXPECT_EQ(refusal("seabed:\n  texture_size: 500\n").key(), "seabed.texture_size");
  EXPECT_EQ(refusal("seabed:\n  clear_half_width: 1.0e6\n").key(), "seabed.clear_half_width");
  EXPECT_EQ(refusal("seabed:\n  type: image\n  texture_image: /nonexistent.png\n").key(), "seabed.texture_image");
}

TEST(Scenario, TrackerSelectionKeysAreCheckedByKey) {
  const Scenario sc = loadScenario({.sets = {"tracker.selection_block=5", "tracker.min_distance=12.5", "tracker.grid=4"}});
  EXPECT_EQ(sc.tracker.selection_block, 5);
  EXPECT_DOUBLE_EQ(sc.tracker.min_distance, 12.5);
  EXPECT_EQ(sc.tracker.grid, 4);
  EXPECT_EQ(refusal("tracker:\n  selection_block: 4\n").key(), "tracker.selection_block");   // even
  EXPECT_EQ(refusal("tracker:\n  selection_block: 1\n").key(), "tracker.selection_block");   // too small
  EXPECT_EQ(refusal("tracker:\n  window: 13\n  selection_block: 15\n").key(), "tracker.selection_block");  // > window
  EXPECT_EQ(refusal("tracker:\n  selection_block: 3.5\n").key(), "tracker.selection_block");
  EXPECT_EQ(refusal("tracker:\n  min_distance: -1\n").key(), "tracker.min_distance");
  EXPECT_EQ(refusal("tracker:\n  min_distance: .nan\n").key(), "tracker.min_distance");
  EXPECT_EQ(refusal("tracker:\n  grid: -2\n").key(), "tracker.grid");
  EXPECT_EQ(refusal("tracker:\n  features: 0\n").key(), "tracker.features");
}

TEST(Scenario, AttitudeHoldIsAnOptionalMapCheckedByKey) {
  EXPECT_FALSE(loadScenario({}).control.attitude_hold.has_value());
  const Scenario sc = loadScenario({.sets = {"control.attitude_hold={rate_hz: 50, Kp: [13, 12], Kd: [3, 2]}",
                                             "control.attitude_hold.rate_hz=25"}});
  ASSERT_TRUE(sc.control.attitude_hold.has_value());
  EXPECT_DOUBLE_EQ(sc.control.attitude_hold->rate_hz, 25.0);
  EXPECT_EQ(sc.control.attitude_hold->Kp, Vec2(13, 12));
  EXPECT_EQ(sc.control.attitude_hold->Kd, Vec2(3, 2));
  EXPECT_EQ(sc.control.attitude_hold->Ki, Vec2(0, 0));  // optional
  EXPECT_EQ(loadScenario({.sets = {"control.attitude_hold={rate_hz: 50, Kp: [1, 1], Kd: [1, 1], Ki: [4, 5]}"}})
                .control.attitude_hold->Ki,
            Vec2(4, 5));
  EXPECT_EQ(refusal("control:\n  attitude_hold: {rate_hz: 50, Kp: [1, 1], Kd: [1, 1], Ki: [-1, 1]}\n").key(),
            "control.attitude_hold.Ki");
  const std::string ok = "control:\n  attitude_hold: {rate_hz: 50, Kp: [13, 13], Kd: [3, 3]}\n";
  EXPECT_NO_THROW(loadScenario({.file = writeTemp("ok.yaml", ok)}));
  EXPECT_EQ(refusal("control:\n  attitude_hold: 50\n").key(), "control.attitude_hold");
  EXPECT_EQ(refusal("control:\n  attitude_hold: {rate: 50, Kp: [1, 1], Kd: [1, 1]}\n").key(), "control.attitude_hold.rate");
  EXPECT_EQ(refusal("control:\n  attitude_hold: {Kp: [1, 1], Kd: [1, 1]}\n").key(), "control.attitude_hold.rate_hz");
  EXPECT_EQ(refusal("control:\n  attitude_hold: {rate_hz: 2, Kp: [1, 1], Kd: [1, 1]}\n").key(),
            "control.attitude_hold.rate_hz");  // under one step per 0.2 s period
  EXPECT_EQ(refusal("control:\n  attitude_hold: {rate_hz: 1000, Kp: [1, 1], Kd: [1, 1]}\n").key(),
            "control.attitude_hold.rate_hz");  // steps shorter than the 20 ms integration step
  EXPECT_EQ(refusal("control:\n  attitude_hold: {rate_hz: 50, Kp: [1, -1], Kd: [1, 1]}\n").key(),
            "control.attitude_hold.Kp");
  EXPECT_EQ(refusal("control:\n  attitude_hold: {rate_hz: 50, Kp: [1, 1], Kd: [.nan, 1]}\n").key(),
            "control.attitude_hold.Kd.0");
  EXPECT_EQ(refusal("control:\n  attitude_hold: {rate_hz: 50, Kp: [1, 1, 1], Kd: [1, 1]}\n").key(),
            "control.attitude_hold.Kp");
}

TEST(Scenario, RelocaliseAfterIsANonNegativeTime) {
  EXPECT_DOUBLE_EQ(loadScenario({}).tracker.relocalise_after, 1.0);
  EXPECT_DOUBLE_EQ(loadScenario({.sets = {"tracker.relocalise_after=0"}}).tracker.relocalise_after, 0.0);
  EXPECT_EQ(refusal("tracker:\n  relocalise_after: -1\n").key(), "tracker.relocalise_after");
  EXPECT_EQ(refusal("tracker:\n  relocalise_after: .nan\n").key(), "tracker.relocalise_after");
  EXPECT_EQ(refusal("tracker:\n  relocalise_after: soon\n").key(), "tracker.relocalise_after");
}

TEST(Scenario, CameraImageSizeIsBounded) {
  for (const char* size : {"10", "100000", "15", "8193"}) {
    const fs::path cam = writeTemp(std::string("cam") + size + ".yaml",
                                   std::string("alpha_x: 800\nalpha_y: 800\nskew: 0\nx0: 8\ny0: 8\nwidth: ") + size +
                                       "\nheight: 64\n");
    try {
      loadCameraFile(cam);
      ADD_FAILURE() << size << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "width");
      EXPECT_EQ(e.file(), cam.string());
    }
  }
  const fs::path ok = writeTemp("cam-ok.yaml", "alpha_x: 800\nalpha_y: 800\nskew: 0\nx0: 8\ny0: 8\nwidth: 16\nheight: 8192\n");
  EXPECT_EQ(loadCameraFile(ok).height, 8192);
  const fs::path missing = writeTemp("cam-missing.yaml", "alpha_x: 800\n");
  try {
    loadCameraFile(missing);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string());  // a missing key names the camera file
  }
}

TEST(Scenario, DuplicateKeysInAnyLayerAreRefused) {
  EXPECT_EQ(refusal("control:\n  Ts: 0.1\n  Ts: 0.2\n").key(), "control.Ts");
  EXPECT_EQ(refusal("{}\n", {"faults=[{type: jitter, type: lamp, start: 0, duration: 1}]"}).key(), "faults.0.type");
}

TEST(Scenario, TooFewTargetPointsAreRefused) {
  const InputError e = refusal("target:\n  points: [[0, 0, 3], [1, 0, 3], [0, 1, 3]]\n");
  EXPECT_EQ(e.key(), "target.points");
  EXPECT_NE(e.expected().find("at least 4"), std::string::npos);
  EXPECT_EQ(refusal("target:\n  points: [[0, 0, 3], [1, 0, 3], [0, 1, 3], [1, 1, -3]]\n").key(), "target.points.3");
}

TEST(Scenario, MissingVehicleAndPresetFilesAreRefused) {
  EXPECT_EQ(refusal("vehicle: /nonexistent/boat.yaml\n").key(), "vehicle");
  EXPECT_EQ(refusal("preset: no-such-preset\n").key(), "preset");
  EXPECT_THROW(loadScenario({.file = fs::path("/nonexistent/scenario.yaml")}), InputError);
}

TEST(Scenario, MalformedYamlNamesTheLine) {
  const InputError e = refusal("control:\n  Ts: [0.2\n");
  EXPECT_NE(std::string(e.what()).find("line"), std::string::npos);
}

TEST(Scenario, SetUsesTheSameValidation) {
  EXPECT_EQ(refusal("{}\n", {"control.Ts=-1"}).key(), "control.Ts");
  EXPECT_EQ(refusal("{}\n", {"control.nope=1"}).key(), "control.nope");
  EXPECT_EQ(refusal("{}\n", {"current.7=1"}).key(), "current.7");
  EXPECT_EQ(refusal("{}\n", {"noequals"}).key(), "noequals");
  EXPECT_EQ(refusal("{}\n", {"control.Kp=[1,2]"}).key(), "control.Kp");
}

TEST(Scenario, EveryPresetLoads) {
  const auto presets = listPresets();
  ASSERT_GE(presets.size(), 8u);
  for (const auto& [name, description] : presets) {
    EXPECT_NO_THROW(loadScenario({.preset = name})) << name;
    EXPECT_FALSE(description.empty()) << name;
  }
}

TEST(Scenario, FaultsDefaultToNoneAndLoadInOrder) {
  EXPECT_TRUE(loadScenario({}).faults.empty());
  const Scenario sc = loadScenario({.file = writeTemp("faults.yaml",
                                                      "faults:\n"
                                                      "  - {type: dropped_frames, start: 60, duration: 10}\n"
                                                      "  - {type: thruster_stuck, start: 0, duration: 5, severity: -0.5}\n")});
  ASSERT_EQ(sc.faults.size(), 2u);
  EXPECT_EQ(sc.faults[0].type, FaultType::DroppedFrames);
  EXPECT_DOUBLE_EQ(sc.faults[0].severity, 1.0);
  EXPECT_TRUE(sc.faults[0].activeAt(60.0));
  EXPECT_FALSE(sc.faults[0].activeAt(70.0));
  EXPECT_EQ(sc.faults[1].type, FaultType::ThrusterStuck);
  EXPECT_DOUBLE_EQ(sc.faults[1].severity, -0.5);
  for (const char* name : {"dropped_frames", "frozen_camera", "jitter", "lamp", "occluder", "marine_snow",
                           "thruster_stuck", "calibration", "dstar"})
    EXPECT_EQ(toString(*faultTypeFromName(name)), name);
}

TEST(Scenario, MalformedFaultsAreRefusedWithTheirKey) {
  auto key = [](const std::string& fault) { return refusal("faults:\n  - " + fault + "\n").key(); };
  EXPECT_EQ(key("{type: dropped_frame, start: 1, duration: 1}"), "faults.0.type");
  EXPECT_EQ(key("{type: jitter, start: 1, duration: -1, severity: 0.5}"), "faults.0.duration");
  EXPECT_EQ(key("{type: jitter, start: .nan, duration: 1}"), "faults.0.start");
  EXPECT_EQ(key("{type: jitter, start: 1, duration: 1, severity: .nan}"), "faults.0.severity");
  EXPECT_EQ(key("{type: jitter, start: 1, duration: 1, severity: 11}"), "faults.0.severity");
  EXPECT_EQ(key("{type: jitter, start: 1, duration: 1, colour: red}"), "faults.0.colour");
  EXPECT_EQ(key("{type: thruster_stuck, start: 1, duration: 1, severity: 2}"), "faults.0.severity");
  EXPECT_EQ(refusal("sensor: images\nfaults:\n  - {type: occluder, start: 1, duration: 1, severity: 0}\n").key(),
            "faults.0.severity");
  EXPECT_EQ(key("{start: 1, duration: 1}"), "faults.0.type");
  EXPECT_EQ(key("{type: jitter, start: 1}"), "faults.0.duration");
  EXPECT_EQ(key("[1, 2]"), "faults.0");
  EXPECT_EQ(refusal("faults:\n  - {type: jitter, start: 1, duration: 1}\n  - {type: x, start: 1, duration: 1}\n").key(),
            "faults.1.type");
  EXPECT_EQ(refusal("faults: {type: lamp}\n").key(), "faults");
  EXPECT_EQ(refusal("{}\n", {"faults=[{type: jitter, start: 0, duration: -2}]"}).key(), "faults.0.duration");
}

}  // namespace
}  // namespace seahold::io

namespace seahold::io {
namespace {

TEST(Scenario, SitlChannelsAreAFreeMapOfThrusterNamesToChannels) {
  EXPECT_TRUE(loadScenario({}).sitl_channels.empty());
  const fs::path p = writeTemp("sitl.yaml", "sitl:\n  channels: {port: 3, starboard: 4, gamma: 1, alpha: 2}\n");
  const Scenario sc = loadScenario({.file = p});
  ASSERT_EQ(sc.sitl_channels.size(), 4u);
  EXPECT_EQ(sc.sitl_channels[0], (std::pair<std::string, int>{"port", 3}));
  EXPECT_EQ(sc.sitl_channels[3], (std::pair<std::string, int>{"alpha", 2}));
  // --set replaces the whole map.
  EXPECT_EQ(loadScenario({.sets = {"sitl.channels={bow: 7}"}}).sitl_channels,
            (std::vector<std::pair<std::string, int>>{{"bow", 7}}));
  EXPECT_EQ(refusal("sitl:\n  channels: {port: 1.5}\n").key(), "sitl.channels.port");
  EXPECT_EQ(refusal("sitl:\n  channels: {port: 40}\n").key(), "sitl.channels.port");
  EXPECT_EQ(refusal("sitl:\n  channels: {port: [1, 2]}\n").key(), "sitl.channels.port");
  EXPECT_EQ(refusal("sitl:\n  channels: [1, 2]\n").key(), "sitl.channels");
}

}  // namespace
}  // namespace seahold::io
