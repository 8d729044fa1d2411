#include "seahold/scene/render_scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "seahold/core/error.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/io/image_file.hpp"
#include "seahold/io/yaml_file.hpp"

namespace seahold::scene {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void allowOnly(const YAML::Node& node, const std::string& path, const std::set<std::string>& keys) const {
    if (!node) return;
    if (!node.IsMap()) throw InputError(file_, path, YAML::Dump(node), "a map");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!keys.count(key)) {
        std::string list;
        for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
        throw InputError(file_, path.empty() ? key : path + "." + key, key, "one of: " + list);
      }
    }
  }

  template <typename T>
  void get(const YAML::Node& node, const std::string& path, const std::string& key, T& value) const {
    if (!node || !node[key]) return;
    const YAML::Node v = node[key];
    try {
      if (!v.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
      value = v.as<T>();
    } catch (const YAML::Exception&) {
      throw InputError(file_, path + "." + key, YAML::Dump(v), expected<T>());
    }
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(value)) throw InputError(file_, path + "." + key, YAML::Dump(v), "a finite number");
  }

  void getVec3(const YAML::Node& node, const std::string& path, const std::string& key, Vec3& value) const {
    if (!node || !node[key]) return;
    const YAML::Node v = node[key];
    if (!v.IsSequence() || v.size() != 3) throw InputError(file_, path + "." + key, YAML::Dump(v), "[x, y, z] metres");
    for (int i = 0; i < 3; ++i) {
      try {
        if (!v[i].IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
        value[i] = v[i].as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(file_, path + "." + key, YAML::Dump(v), "three numbers");
      }
      if (!std::isfinite(value[i])) throw InputError(file_, path + "." + key, YAML::Dump(v), "three finite numbers");
    }
  }

  void check(const std::optional<std::string>& problem, const std::string& path, const std::string& value) const {
    if (problem) throw InputError(file_, path, value, *problem);
  }

  const std::string& file() const { return file_; }

 private:
  template <typename T>
  static std::string expected() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    else if constexpr (std::is_integral_v<T>) return "an integer";
    else if constexpr (std::is_floating_point_v<T>) return "a number";
    else return "a string";
  }
  std::string file_;
};

std::string resolveImage(const std::string& image, const std::string& scenario_file) {
  namespace fs = std::filesystem;
  const fs::path p(image);
  if (p.is_absolute()) return image;
  if (!scenario_file.empty()) {
    const fs::path beside = fs::path(scenario_file).parent_path() / p;
    std::error_code ec;
    if (fs::exists(fs::symlink_status(beside, ec))) return beside.string();
  }
  return (fs::path(dataDirectory()) / p).string();
}

}  // namespace

std::string dataDirectory() {
  if (const char* env = std::getenv("SEAHOLD_DATA_DIR"); env && *env) return env;
  return SEAHOLD_DATA_DIR;
}

std::optional<std::string> CameraTrajectory::validate() const {
  if (!isRotation(wMc_start.R, 1e-6) || !wMc_start.t.allFinite()) return "start pose must be a finite rigid transform";
  if (!(speed_m_s >= 0.0 && speed_m_s <= 10.0)) return "speed must lie in [0, 10] m/s";
  if (!std::isfinite(angle_rad)) return "angle must be finite";
  if (!(amplitude_m >= 0.0 && amplitude_m <= 100.0)) return "amplitude must lie in [0, 100] m";
  if (!(frames >= 1 && frames <= 1000000)) return "frames must lie in [1, 1000000]";
  if (!(frame_rate_hz > 0.0 && frame_rate_hz <= 1000.0)) return "frame rate must lie in (0, 1000] Hz";
  return std::nullopt;
}

Pose CameraTrajectory::poseAt(int frame) const {
  const double travelled = speed_m_s * timeAt(frame);
  double s = travelled;
  if (amplitude_m > 0.0) {
    const double phase = std::fmod(travelled / amplitude_m, 2.0);
    s = amplitude_m * (phase <= 1.0 ? phase : 2.0 - phase);
  }
  Pose wMc = wMc_start;
  wMc.t += s * Vec3(std::cos(angle_rad), std::sin(angle_rad), 0.0);
  return wMc;
}

RenderScenario parseRenderScenario(std::string_view yaml_text, const std::string& file) {
  const YAML::Node root = io::parseYaml(yaml_text, file);
  const Reader r(file);
  RenderScenario sc;
  if (!root || root.IsNull()) return sc;
  r.allowOnly(root, "", {"seabed", "lamp", "water", "sensor", "marine_snow", "trajectory"});
  auto& o = sc.options;

  const YAML::Node sb = root["seabed"];
  r.allowOnly(sb, "seabed", {"type", "seed", "distance_m", "slope_deg", "slope_azimuth_deg", "image", "image_size_m",
                             "texel_m", "tile_texels_log2", "max_image_mpixel"});
  std::string type = std::string(seabedTypeName(o.seabed.texture.type));
  r.get(sb, "seabed", "type", type);
  const auto t = seabedTypeFromName(type);
  if (!t) throw InputError(file, "seabed.type", type, "gravel, concrete_bottom, concrete_block, hose_pipe or image");
  o.seabed.texture.type = *t;
  r.get(sb, "seabed", "seed", o.seabed.texture.seed);
  r.get(sb, "seabed", "distance_m", o.seabed.distance_m);
  double slope_deg = 0.0, azimuth_deg = 0.0;
  r.get(sb, "seabed", "slope_deg", slope_deg);
  r.get(sb, "seabed", "slope_azimuth_deg", azimuth_deg);
  o.seabed.slope_rad = slope_deg * kDeg;
  o.seabed.slope_azimuth_rad = azimuth_deg * kDeg;
  std::string image = "textures/gravel.png";
  r.get(sb, "seabed", "image", image);
  if (*t == SeabedType::Image) o.seabed.texture.image_path = resolveImage(image, file);
  r.get(sb, "seabed", "image_size_m", o.seabed.texture.image_size_m);
  r.get(sb, "seabed", "texel_m", o.seabed.texture.texel_m);
  r.get(sb, "seabed", "tile_texels_log2", o.seabed.texture.tile_texels_log2);
  double max_mpixel = static_cast<double>(o.seabed.texture.max_image_pixels) / 1e6;
  r.get(sb, "seabed", "max_image_mpixel", max_mpixel);
  if (!(max_mpixel >= 1e-6 && max_mpixel <= 1024))
    throw InputError(file, "seabed.max_image_mpixel", std::to_string(max_mpixel), "a limit in [1e-6, 1024] Mpixel");
  o.seabed.texture.max_image_pixels = static_cast<std::uint64_t>(max_mpixel * 1e6);
  r.check(o.seabed.validate(), "seabed", "");
  // The picture's header is checked here, so a bad image is refused before anything renders.
  if (*t == SeabedType::Image)
    io::checkImageFile(o.seabed.texture.image_path, "seabed.image", o.seabed.texture.max_image_pixels);

  const YAML::Node lamp = root["lamp"];
  r.allowOnly(lamp, "lamp", {"level_percent", "power_w", "position_m", "beam_exponent"});
  r.get(lamp, "lamp", "level_percent", o.lamp.level_percent);
  r.get(lamp, "lamp", "power_w", o.lamp.power_w);
  r.getVec3(lamp, "lamp", "position_m", o.lamp.position_c);
  r.get(lamp, "lamp", "beam_exponent", o.lamp.beam_exponent);
  r.check(o.lamp.validate(), "lamp", "");

  const YAML::Node water = root["water"];
  r.allowOnly(water, "water", {"attenuation_per_m", "veiling_fraction"});
  r.get(water, "water", "attenuation_per_m", o.water.attenuation_per_m);
  r.get(water, "water", "veiling_fraction", o.water.veiling_fraction);
  r.check(o.water.validate(), "water", "");

  const YAML::Node sensor = root["sensor"];
  r.allowOnly(sensor, "sensor", {"noise", "seed", "gain_dn", "electrons_per_dn", "read_noise_dn", "vignetting_exponent"});
  r.get(sensor, "sensor", "noise", sc.noise);
  r.get(sensor, "sensor", "seed", sc.noise_seed);
  r.get(sensor, "sensor", "gain_dn", o.sensor.gain_dn);
  r.get(sensor, "sensor", "electrons_per_dn", o.sensor.electrons_per_dn);
  r.get(sensor, "sensor", "read_noise_dn", o.sensor.read_noise_dn);
  r.get(sensor, "sensor", "vignetting_exponent", o.sensor.vignetting_exponent);
  r.check(o.sensor.validate(), "sensor", "");

  const YAML::Node snow = root["marine_snow"];
  r.allowOnly(snow, "marine_snow", {"enabled", "seed", "density_per_m3", "radius_min_m", "radius_max_m", "drift_m_s"});
  r.get(snow, "marine_snow", "enabled", o.snow.enabled);
  r.get(snow, "marine_snow", "seed", o.snow.seed);
  r.get(snow, "marine_snow", "density_per_m3", o.snow.density_per_m3);
  r.get(snow, "marine_snow", "radius_min_m", o.snow.radius_min_m);
  r.get(snow, "marine_snow", "radius_max_m", o.snow.radius_max_m);
  r.getVec3(snow, "marine_snow", "drift_m_s", o.snow.drift_w);
  r.check(o.snow.validate(), "marine_snow", "");

  const YAML::Node traj = root["trajectory"];
  r.allowOnly(traj, "trajectory", {"start", "speed_m_s", "angle_deg", "amplitude_m", "frames", "frame_rate_hz"});
  auto& tr = sc.trajectory;
  if (traj) {
    const YAML::Node start = traj["start"];
    r.allowOnly(start, "trajectory.start", {"x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"});
    Vec3 rpy_deg = Vec3::Zero();
    r.get(start, "trajectory.start", "x_m", tr.wMc_start.t.x());
    r.get(start, "trajectory.start", "y_m", tr.wMc_start.t.y());
    r.get(start, "trajectory.start", "z_m", tr.wMc_start.t.z());
    r.get(start, "trajectory.start", "roll_deg", rpy_deg.x());
    r.get(start, "trajectory.start", "pitch_deg", rpy_deg.y());
    r.get(start, "trajectory.start", "yaw_deg", rpy_deg.z());
    tr.wMc_start.R = rotationFromRpy(rpy_deg * kDeg);
    double angle_deg = 0.0;
    r.get(traj, "trajectory", "speed_m_s", tr.speed_m_s);
    r.get(traj, "trajectory", "angle_deg", angle_deg);
    tr.angle_rad = angle_deg * kDeg;
    r.get(traj, "trajectory", "amplitude_m", tr.amplitude_m);
    r.get(traj, "trajectory", "frames", tr.frames);
    r.get(traj, "trajectory", "frame_rate_hz", tr.frame_rate_hz);
  }
  r.check(tr.validate(), "trajectory", "");
  const SeabedPlane plane = SeabedPlane::fromSlope(o.seabed.distance_m, o.seabed.slope_rad, o.seabed.slope_azimuth_rad);
  if (plane.heightAbove(tr.wMc_start.t) <= 0.0)
    throw InputError(file, "trajectory.start", "", "a camera start above the seabed (check seabed.distance_m)");
  // Every frame, not only the first: on a slope the path can run into the seabed.
  for (int k = 1; k < tr.frames; ++k)
    if (!(plane.heightAbove(tr.poseAt(k).t) > 0.0))
      throw InputError(file, "trajectory", "frame " + std::to_string(k) + " below the seabed",
                       "a camera path that stays above the seabed (check speed_m_s, angle_deg, amplitude_m, frames)");
  return sc;
}

RenderScenario loadRenderScenario(const std::string& path) {
  return parseRenderScenario(io::readInputFile(path, io::kMaxYamlBytes), path);
}

}  // namespace seahold::scene
