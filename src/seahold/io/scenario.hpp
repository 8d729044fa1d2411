#pragma once
// A scenario: everything one closed-loop run needs, resolved and validated.
//
// Layers, each overriding the one before (data/scenarios/defaults.yaml lists every key):
//   defaults.yaml <- the preset chain (`preset: NAME`) <- the scenario file <- --set key=value.
// Every value is checked at this boundary; a bad one throws InputError naming the file it came
// from, the key, the value and what was expected.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/types.hpp"

namespace seahold::io {

/// The control scheme (`control.scheme`).
enum class Scheme {
  TwoHalfD,                ///< "2.5d": the thesis's reduced 2 1/2 D law (6.26)
  TwoHalfDTiltCompensated, ///< "2.5d-tilt-compensated": A9's virtual level camera + ln det H heave
  TwoHalfDFull,            ///< "2.5d-full": the 6-d.o.f. proportional law (6.19)-(6.21), roll/pitch dropped
  Cog2D,                   ///< "2d-cog": chapter 7's centre-of-gravity law (7.6)/(7.7), restoring sign (A10)
  GroundTruthPid,          ///< "gt-pid": the ground-truth PID (7.1) on true position and velocity (A10)
  ImageBased,              ///< "ibvs": the image-based point law (1.9)/(7.4)
};

enum class Plant { Vehicle, Rig };
enum class Sensor { Points, Images };
std::string toString(Scheme s);

enum class Estimator { Dlt, Ransac };

struct ControlConfig {
  Scheme scheme = Scheme::TwoHalfD;
  double Ts = 0.2;
  int delay = 1;
  double lambda = 1.0;
  Vec6 Kp = Vec6::Zero(), Kd = Vec6::Zero(), Ki = Vec6::Zero();
  double dstar = 3.0;
  double Zg_star = 1.1;
  int controlled_point = 0;
  bool saturation = true;
  std::optional<double> integral_limit;
  Estimator estimator = Estimator::Dlt;
};

struct NoiseConfig {
  double sigma_pix = 0.0;
  bool per_point = false;
  bool quantise_px = false;
};

/// The rendered scene and the tracker (sensor: images).
struct SeabedConfig {
  std::string type = "gravel";
  std::uint64_t seed = 7;
  double distance = 3.0;
  double slope_deg = 0.0;
  double lamp_percent = 50.0;
  double exposure_gain = 1.0;
  bool sensor_noise = true;
  bool marine_snow = false;
  std::filesystem::path texture_image;
  double texture_size = 0.6;
  double clear_half_width = 0.0;
};

struct TrackerConfig {
  int features = 20;
  int window = 21;
  int levels = 1;
  bool x84 = true;
  bool photometric = false;
};

/// A fault injected into the loop (`faults:`), active for start <= t < start + duration.
/// The meaning of severity depends on the type (data/scenarios/defaults.yaml):
///   dropped_frames  no image: the sensor gives nothing (severity unused)
///   frozen_camera   the last frame (and its correspondences) repeated (severity unused)
///   jitter          control period ~ max(h, N(0.213 s, (0.115 s severity)^2)) (R2.4), severity >= 0
///   lamp            lamp power multiplied by severity >= 0 (images only)
///   occluder        a dark disc of area severity x the image area, drifting across (images only), (0, 1]
///   marine_snow     marine snow on, its density x severity in (0, 10] (images only)
///   thruster_stuck  the port thruster held at severity in [-1, 1]
///   calibration     the estimator's focal lengths and principal point scaled by 1 + severity, |severity| < 0.5
///   dstar           the law's d* and Z_g* multiplied by severity > 0
enum class FaultType {
  DroppedFrames,
  FrozenCamera,
  Jitter,
  Lamp,
  Occluder,
  MarineSnow,
  ThrusterStuck,
  Calibration,
  Dstar,
};
std::string toString(FaultType f);
std::optional<FaultType> faultTypeFromName(const std::string& name);

struct Fault {
  FaultType type = FaultType::DroppedFrames;
  double start_s = 0.0;
  double duration_s = 0.0;
  double severity = 1.0;
  bool activeAt(double t_s) const { return t_s >= start_s && t_s < start_s + duration_s; }
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path vehicle_file;
  std::filesystem::path camera_file;
  camera::Intrinsics camera;
  Plant plant = Plant::Vehicle;
  std::filesystem::path rig_file;
  bool rig_jitter = false;
  Sensor sensor = Sensor::Points;
  SeabedConfig seabed;
  TrackerConfig tracker;
  bool video = false;
  bool image_bounded = false;
  double image_margin_px = 0.0;
  std::vector<Vec3> target_points;  ///< in the desired camera frame, m
  double slope_deg = 0.0;
  double slope_centre_z = 3.0;
  Vec3 current_W = Vec3::Zero();
  Vec6 eta0 = Vec6::Zero();  ///< radians inside (degrees in the file)
  Vec6 nu0 = Vec6::Zero();
  ControlConfig control;
  NoiseConfig noise;
  double duration = 600.0;
  double integration_step = 0.01;
  double hold_radius = 2.0;
  double settle_window = 100.0;
  double settle_dwell = 30.0;      ///< s in the band after the settling time for it to count
  double max_limit_cycle = 0.10;   ///< m peak to peak over the final window: above it, "oscillating"
  std::uint64_t seed = 1;
  std::vector<Fault> faults;  ///< in file order

  std::string resolved_yaml;  ///< the fully merged scenario, written to the run folder
};

struct ScenarioRequest {
  std::optional<std::filesystem::path> file;  ///< a scenario file, or
  std::optional<std::string> preset;          ///< a preset name (used when file is absent)
  std::vector<std::string> sets;              ///< --set key=value, applied last
};

/// Loads, merges and validates. Throws InputError.
Scenario loadScenario(const ScenarioRequest& request);

/// Built-in presets: (name, description), from data/scenarios.
std::vector<std::pair<std::string, std::string>> listPresets();

/// The camera file format (alpha_x, alpha_y, skew, x0, y0, width, height). Throws InputError.
camera::Intrinsics loadCameraFile(const std::filesystem::path& file);

}  // namespace seahold::io
