#pragma once
// A scenario: everything one closed-loop run needs, resolved and validated.
//
// Layers, each overriding the one before (data/scenarios/defaults.yaml lists every key):
//   defaults.yaml <- the preset chain (`preset: NAME`) <- the scenario file <- --set key=value.
// Every value is checked at this boundary; a bad one throws InputError naming the file it came
// from, the key, the value and what was expected. The parts: yaml_file (reading a file safely),
// yaml_tree (layers, schema, --set), scenario_reader (typed access), faults, camera_file.
//
// Time (checked at load): control.Ts >= duration is refused (no period would run), as are an
// integration_step below kMinIntegrationStep or more than kMaxStepsPerPeriod RK4 steps in one
// control period.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/types.hpp"
#include "seahold/environment/current.hpp"
#include "seahold/vehicle/six_dof_model.hpp"
#include "seahold/io/camera_file.hpp"  // loadCameraFile
#include "seahold/io/faults.hpp"       // Fault, FaultType

namespace seahold::io {

/// The control scheme (`control.scheme`).
enum class Scheme {
  TwoHalfD,                ///< "2.5d": the thesis's reduced 2 1/2 D law (6.26)
  TwoHalfDTiltCompensated, ///< "2.5d-tilt-compensated": A9's virtual level camera + ln det H heave
  TwoHalfDFull,            ///< "2.5d-full": the 6-d.o.f. proportional law (6.19)-(6.21), roll/pitch dropped
  Cog2D,                   ///< "2d-cog": chapter 7's centre-of-gravity law (7.6)/(7.7), restoring sign (A10)
  GroundTruthPid,          ///< "gt-pid": the ground-truth PID (7.1) on true position and velocity (A10)
  ImageBased,              ///< "ibvs": the image-based point law (1.9)/(7.4)
  TwoHalfD6Dof,            ///< "2.5d-6dof": the full task (6.14) to a body wrench, for a fully actuated vehicle
};

enum class Plant { Vehicle, Rig };
enum class Sensor { Points, Images };
std::string toString(Scheme s);

enum class Estimator { Dlt, Ransac };

/// An autopilot's inner roll and pitch loop under a body-wrench law (control.attitude_hold;
/// sim/attitude_hold.hpp): at rate_hz from the vehicle's attitude and body rates.
struct AttitudeHold {
  double rate_hz = 50.0;
  Vec2 Kp = Vec2::Zero();  ///< roll, pitch: N m/rad
  Vec2 Kd = Vec2::Zero();  ///< roll, pitch: N m s/rad
  Vec2 Ki = Vec2::Zero();  ///< roll, pitch: N m/(rad s); optional, 0 by default
};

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
  std::optional<AttitudeHold> attitude_hold;  ///< none: the law's own roll and pitch moments act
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
  int levels = 3;
  int selection_block = 3;    ///< odd side of the Shi-Tomasi scoring block, 3..window
  double min_distance = 10.0; ///< px between two selected features
  int grid = 0;               ///< > 0: at most ceil(features / grid^2) features per cell of grid x grid
  bool x84 = true;
  bool photometric = true;
  bool reference = true;     ///< register against the reference window (tracking/tracker.hpp)
  int x84_frames = 3;        ///< consecutive outlier frames before X84 drops a feature
  bool reacquire = false;    ///< add features when fewer than reacquire_below are tracked
  int reacquire_below = 10;
  bool relocalise = true;               ///< descriptor relocalisation when tracking is lost
  /// s; with relocalise, also relocalise once no estimate has been accepted for this long (a
  /// drop-out, a frozen camera, refused periods); 0: only when tracking is lost
  double relocalise_after = 1.0;
  std::string relocalise_method = "sift";  ///< sift | orb
  int min_inliers = 6;                  ///< the homography quality gate (geometry/homography_quality.hpp)
  double min_hull_fraction = 0.005;
  double max_condition = 1e5;
};

inline constexpr double kMinIntegrationStep = 1e-5;  ///< s
inline constexpr double kMaxStepsPerPeriod = 1e4;    ///< control.Ts / integration_step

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
  std::optional<vehicle::SignVelocity> sign_velocity;  ///< overrides the vehicle file's (A13)
  std::optional<double> sign_smoothing_mps;             ///< overrides the vehicle file's
  environment::CurrentSpec current;  ///< the sea current model (environment/current.hpp)
  Vec3 current_W = Vec3::Zero();     ///< its nominal value: the constant, or the model at t = 0 at its means
  Vec6 eta0 = Vec6::Zero();  ///< radians inside (degrees in the file)
  Vec6 nu0 = Vec6::Zero();
  ControlConfig control;
  NoiseConfig noise;
  double duration = 600.0;
  double integration_step = 0.01;
  double hold_radius = 2.0;
  double settle_window = 100.0;
  double settle_dwell = 30.0;      ///< settling counts only if the band then holds this long, s
  double max_limit_cycle = 0.10;   ///< peak to peak over the final window beyond which a run oscillates, m
  std::uint64_t seed = 1;
  std::vector<Fault> faults;  ///< in file order
  /// `seahold sitl`: thruster name -> ArduPilot servo channel (1..32); empty: thruster i on
  /// channel i + 1 (sitl/channel_map.hpp checks the names against the vehicle).
  std::vector<std::pair<std::string, int>> sitl_channels;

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

}  // namespace seahold::io
