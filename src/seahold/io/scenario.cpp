#include "seahold/io/scenario.hpp"

#include <cmath>
#include <set>

#include "seahold/core/error.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/io/data_paths.hpp"
#include "seahold/io/file_names.hpp"
#include "seahold/io/image_file.hpp"
#include "seahold/io/current_reader.hpp"
#include "seahold/io/scenario_reader.hpp"
#include "seahold/io/yaml_tree.hpp"

namespace seahold::io {

namespace fs = std::filesystem;

std::string toString(Scheme s) {
  switch (s) {
    case Scheme::TwoHalfD: return "2.5d";
    case Scheme::TwoHalfDTiltCompensated: return "2.5d-tilt-compensated";
    case Scheme::TwoHalfDFull: return "2.5d-full";
    case Scheme::Cog2D: return "2d-cog";
    case Scheme::GroundTruthPid: return "gt-pid";
    case Scheme::ImageBased: return "ibvs";
    case Scheme::TwoHalfD6Dof: return "2.5d-6dof";
  }
  return "?";
}

namespace {

constexpr int kMaxPresetDepth = 16;

using Reader = ScenarioReader;

YAML::Node schema() { return loadYamlFile(dataDir() / "scenarios" / "defaults.yaml"); }

fs::path presetFile(const std::string& name, const std::string& from) {
  const fs::path p = dataDir() / "scenarios" / (name + ".yaml");
  std::error_code ec;
  if (name == "defaults" || !isFileNameComponent(name) || !fs::is_regular_file(p, ec)) {
    std::string known;
    for (const auto& [n, d] : listPresets()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(from, "preset", name, "one of the presets [" + known + "]");
  }
  return p;
}

/// Applies a file and, first, the chain of presets it names.
void applyWithPresets(LayeredYaml& tree, const fs::path& file, const YAML::Node& schemaTree, int depth) {
  if (depth > kMaxPresetDepth)
    throw InputError(file.string(), "preset", "", "a preset chain shorter than 16 (is there a cycle?)");
  const YAML::Node layer = loadYamlFile(file);
  checkAgainstSchema(layer, schemaTree, file.string());
  if (const YAML::Node p = layer["preset"]; p.IsDefined() && !p.IsNull()) {
    if (!p.IsScalar()) throw InputError(file.string(), "preset", "(not a name)", "a preset name");
    applyWithPresets(tree, presetFile(p.Scalar(), file.string()), schemaTree, depth + 1);
  }
  mergeLayer(tree, layer, file.string());
}

Scheme parseScheme(const Reader& r) {
  const std::string s = r.text("control.scheme");
  for (Scheme c : {Scheme::TwoHalfD, Scheme::TwoHalfDTiltCompensated, Scheme::TwoHalfDFull, Scheme::Cog2D,
                   Scheme::GroundTruthPid, Scheme::ImageBased, Scheme::TwoHalfD6Dof})
    if (toString(c) == s) return c;
  r.fail("control.scheme", s, "one of 2.5d, 2.5d-tilt-compensated, 2.5d-full, 2d-cog, gt-pid, ibvs, 2.5d-6dof");
}

std::vector<Vec3> parsePoints(const Reader& r) {
  const YAML::Node n = r.node("target.points");
  if (!n.IsSequence()) r.fail("target.points", "(not a list)", "a list of [X, Y, Z] points");
  std::vector<Vec3> pts;
  for (std::size_t i = 0; i < n.size(); ++i) pts.push_back(r.vec3("target.points." + std::to_string(i)));
  if (pts.size() < 4)
    r.fail("target.points", std::to_string(pts.size()) + " points", "at least 4 points (a homography needs 4)");
  return pts;
}

void checkGains(const Reader& r, const std::string& key, const Vec6& g) {
  if ((g.array() < 0).any()) r.fail(key, "a negative gain", "gains >= 0 (positive diagonal matrices, (6.26))");
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> listPresets() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& name : listDataFiles("scenarios")) {
    if (name == "defaults") continue;
    std::string description;
    try {
      const YAML::Node n = loadYamlFile(dataDir() / "scenarios" / (name + ".yaml"));
      if (n["description"].IsScalar()) description = n["description"].Scalar();
    } catch (const InputError&) {
      description = "(unreadable preset file)";
    }
    out.emplace_back(name, description);
  }
  return out;
}

Scenario loadScenario(const ScenarioRequest& request) {
  const YAML::Node schemaTree = schema();
  LayeredYaml tree;
  mergeLayer(tree, schemaTree, (dataDir() / "scenarios" / "defaults.yaml").string());
  if (request.file) {
    applyWithPresets(tree, *request.file, schemaTree, 0);
  } else if (request.preset) {
    applyWithPresets(tree, presetFile(*request.preset, "command line"), schemaTree, 0);
  }
  for (const auto& s : request.sets) applySet(tree, s, schemaTree);

  const Reader r(tree);
  Scenario sc;
  sc.name = r.text("name");
  sc.description = r.text("description");
  sc.vehicle_file = resolveDataFile("vehicles", r.text("vehicle"), "vehicle", r.originOf("vehicle"));
  sc.camera_file = resolveDataFile("cameras", r.text("camera"), "camera", r.originOf("camera"));
  sc.camera = loadCameraFile(sc.camera_file);
  const std::string plant = r.text("plant");
  if (plant == "vehicle") sc.plant = Plant::Vehicle;
  else if (plant == "rig") sc.plant = Plant::Rig;
  else r.fail("plant", plant, "vehicle or rig");
  sc.rig_file = resolveDataFile("rigs", r.text("rig.file"), "rig.file", r.originOf("rig.file"));
  sc.rig_jitter = r.boolean("rig.jitter");
  const std::string sensor = r.text("sensor");
  if (sensor == "points") sc.sensor = Sensor::Points;
  else if (sensor == "images") sc.sensor = Sensor::Images;
  else r.fail("sensor", sensor, "points or images");
  SeabedConfig& sb = sc.seabed;
  sb.type = r.text("seabed.type");
  if (!std::set<std::string>{"gravel", "concrete_bottom", "concrete_block", "hose_pipe", "image"}.count(sb.type))
    r.fail("seabed.type", sb.type, "gravel, concrete_bottom, concrete_block, hose_pipe or image");
  sb.seed = static_cast<std::uint64_t>(r.integer("seabed.seed", 0, 1L << 53));
  sb.distance = r.inRange("seabed.distance", 0.0, 1000.0, true);
  sb.slope_deg = r.number("seabed.slope_deg");
  if (sb.slope_deg < 0 || sb.slope_deg > 80) r.fail("seabed.slope_deg", std::to_string(sb.slope_deg), "an angle in [0, 80] degrees");
  sb.lamp_percent = r.nonNegative("seabed.lamp_percent");
  if (sb.lamp_percent > 100) r.fail("seabed.lamp_percent", std::to_string(sb.lamp_percent), "a level in [0, 100] %");
  sb.exposure_gain = r.inRange("seabed.exposure_gain", 0.0, 1000.0, true);
  sb.sensor_noise = r.boolean("seabed.sensor_noise");
  sb.marine_snow = r.boolean("seabed.marine_snow");
  const std::string tex = r.text("seabed.texture_image");
  sb.texture_image = tex.empty() ? dataDir() / "textures" / "gravel.png" : fs::path(tex);
  if (sb.type == "image") {
    // The picture's header is read now, so a bad file is refused before a run starts.
    try {
      checkImageFile(sb.texture_image, "seabed.texture_image");
    } catch (const InputError& e) {
      r.fail("seabed.texture_image", sb.texture_image.string() + ": " + e.value(), e.expected());
    }
  }
  sb.texture_size = r.inRange("seabed.texture_size", 0.0, 100.0, true);
  sb.clear_half_width = r.inRange("seabed.clear_half_width", 0.0, 1000.0);
  TrackerConfig& tk = sc.tracker;
  tk.features = static_cast<int>(r.integer("tracker.features", 4, 1000));
  tk.window = static_cast<int>(r.integer("tracker.window", 7, 25));
  if (tk.window % 2 == 0) r.fail("tracker.window", std::to_string(tk.window), "an odd window size in [7, 25]");
  tk.levels = static_cast<int>(r.integer("tracker.levels", 1, 6));
  tk.selection_block = static_cast<int>(r.integer("tracker.selection_block", 3, 25));
  if (tk.selection_block % 2 == 0 || tk.selection_block > tk.window)
    r.fail("tracker.selection_block", std::to_string(tk.selection_block),
           "an odd block size from 3 to tracker.window (" + std::to_string(tk.window) + ")");
  tk.min_distance = r.inRange("tracker.min_distance", 0.0, 1000.0);
  tk.grid = static_cast<int>(r.integer("tracker.grid", 0, 64));
  tk.x84 = r.boolean("tracker.x84");
  tk.photometric = r.boolean("tracker.photometric");
  tk.reference = r.boolean("tracker.reference");
  tk.x84_frames = static_cast<int>(r.integer("tracker.x84_frames", 1, 1000));
  tk.reacquire = r.boolean("tracker.reacquire");
  tk.reacquire_below = static_cast<int>(r.integer("tracker.reacquire_below", 1, 1000));
  if (tk.reacquire && tk.reacquire_below > tk.features)
    r.fail("tracker.reacquire_below", std::to_string(tk.reacquire_below),
           "at most tracker.features (" + std::to_string(tk.features) + ")");
  tk.relocalise = r.boolean("tracker.relocalise");
  tk.relocalise_after = r.inRange("tracker.relocalise_after", 0.0, 1e6);
  tk.relocalise_method = r.text("tracker.relocalise_method");
  if (tk.relocalise_method != "sift" && tk.relocalise_method != "orb")
    r.fail("tracker.relocalise_method", tk.relocalise_method, "sift or orb");
  tk.min_inliers = static_cast<int>(r.integer("tracker.min_inliers", 4, 1000));
  tk.min_hull_fraction = r.inRange("tracker.min_hull_fraction", 0.0, 1.0, true);
  if (tk.min_hull_fraction >= 1.0) r.fail("tracker.min_hull_fraction", std::to_string(tk.min_hull_fraction), "a fraction in (0, 1)");
  tk.max_condition = r.number("tracker.max_condition");
  if (!(tk.max_condition > 1.0 && tk.max_condition <= 1e12))
    r.fail("tracker.max_condition", std::to_string(tk.max_condition), "a condition number in (1, 1e12]");
  sc.video = r.boolean("video");
  sc.image_bounded = r.boolean("image.bounded");
  sc.image_margin_px = r.nonNegative("image.margin_px");

  sc.target_points = parsePoints(r);
  sc.slope_deg = r.number("target.slope_deg");
  if (std::abs(sc.slope_deg) >= 90) r.fail("target.slope_deg", std::to_string(sc.slope_deg), "an angle in (-90, 90) degrees");
  sc.slope_centre_z = r.positive("target.slope_centre_z");

  if (const YAML::Node n = r.node("sign_velocity"); !n.IsNull()) {
    const std::string v = r.text("sign_velocity");
    if (v == "absolute") sc.sign_velocity = vehicle::SignVelocity::Absolute;
    else if (v == "relative") sc.sign_velocity = vehicle::SignVelocity::Relative;
    else r.fail("sign_velocity", v, "absolute, relative or null (the vehicle file's)");
  }
  if (!r.node("sign_smoothing_mps").IsNull()) sc.sign_smoothing_mps = r.nonNegative("sign_smoothing_mps");
  sc.current = parseCurrent(r);
  sc.current_W = sc.current.nominal();
  const Vec6 eta_file = r.vec6("initial.eta");
  sc.eta0 = eta_file;
  sc.eta0.tail<3>() *= M_PI / 180.0;
  sc.nu0 = r.vec6("initial.nu");
  sc.nu0.tail<3>() *= M_PI / 180.0;

  ControlConfig& c = sc.control;
  c.scheme = parseScheme(r);
  c.Ts = r.positive("control.Ts");
  c.delay = static_cast<int>(r.integer("control.delay", 0, 100));
  c.lambda = r.positive("control.lambda");
  c.Kp = r.vec6("control.Kp");
  c.Kd = r.vec6("control.Kd");
  c.Ki = r.vec6("control.Ki");
  checkGains(r, "control.Kp", c.Kp);
  checkGains(r, "control.Kd", c.Kd);
  checkGains(r, "control.Ki", c.Ki);
  c.dstar = r.positive("control.dstar");
  c.Zg_star = r.positive("control.Zg_star");
  c.controlled_point =
      static_cast<int>(r.integer("control.controlled_point", 0, static_cast<long>(sc.target_points.size()) - 1));
  c.saturation = r.boolean("control.saturation");
  if (!lookup(tree.root, "control.integral_limit").IsNull()) c.integral_limit = r.positive("control.integral_limit");
  if (const YAML::Node n = r.node("control.attitude_hold"); !n.IsNull()) {
    r.checkKeys(n, "control.attitude_hold", {"rate_hz", "Kp", "Kd", "Ki"});
    AttitudeHold& h = c.attitude_hold.emplace();
    h.rate_hz = r.positive("control.attitude_hold.rate_hz");
    // At least one sub-step per period, none shorter than the integration step (read below).
    if (h.rate_hz * c.Ts < 1.0 - 1e-9)
      r.fail("control.attitude_hold.rate_hz", numberText(h.rate_hz),
             "at least one inner step per control period (>= 1 / control.Ts = " + numberText(1.0 / c.Ts) + " Hz)");
    for (auto [gain, value] : {std::pair{"Kp", &h.Kp}, {"Kd", &h.Kd}, {"Ki", &h.Ki}}) {
      const std::string key = std::string("control.attitude_hold.") + gain;
      if (gain[1] == 'i' && !n["Ki"]) continue;  // optional
      const auto v = r.numbers(key, 2);
      if (!(v[0] >= 0.0 && v[1] >= 0.0)) r.fail(key, numberText(std::min(v[0], v[1])), "two gains >= 0 (roll, pitch)");
      *value = Vec2(v[0], v[1]);
    }
  }
  const std::string est = r.text("control.estimator");
  if (est == "dlt") c.estimator = Estimator::Dlt;
  else if (est == "ransac") c.estimator = Estimator::Ransac;
  else r.fail("control.estimator", est, "dlt or ransac");

  sc.noise.sigma_pix = r.nonNegative("noise.sigma_pix");
  sc.noise.per_point = r.boolean("noise.per_point");
  sc.noise.quantise_px = r.boolean("noise.quantise_px");

  sc.duration = r.positive("duration");
  if (sc.duration < c.Ts)
    r.fail("duration", numberText(sc.duration), "at least one control period (control.Ts = " + numberText(c.Ts) + " s)");
  sc.integration_step = r.positive("integration_step");
  if (sc.integration_step < kMinIntegrationStep)
    r.fail("integration_step", numberText(sc.integration_step), "an RK4 step of at least 1e-05 s");
  if (c.attitude_hold && c.attitude_hold->rate_hz * sc.integration_step > 1.0 + 1e-9)
    r.fail("control.attitude_hold.rate_hz", numberText(c.attitude_hold->rate_hz),
           "at most 1 / integration_step = " + numberText(1.0 / sc.integration_step) + " Hz");
  if (sc.integration_step > c.Ts)
    r.fail("integration_step", numberText(sc.integration_step), "a step no longer than control.Ts (" + numberText(c.Ts) + " s)");
  if (c.Ts / sc.integration_step > kMaxStepsPerPeriod)
    r.fail("integration_step", numberText(sc.integration_step),
           "at most 10^4 RK4 steps per control period (control.Ts / integration_step = " +
               numberText(c.Ts / sc.integration_step) + ")");
  if (sc.duration / c.Ts > 1e8) r.fail("duration", numberText(sc.duration), "at most 1e8 control periods");
  sc.hold_radius = r.positive("hold_radius");
  sc.settle_window = r.positive("settle_window");
  sc.settle_dwell = r.nonNegative("settle_dwell");
  sc.max_limit_cycle = r.positive("max_limit_cycle");
  sc.seed = static_cast<std::uint64_t>(r.integer("seed", 0, (1L << 53)));
  sc.faults = parseFaults(r, sc.sensor == Sensor::Images);
  for (const auto& kv : r.node("sitl.channels")) {
    const std::string thruster = kv.first.Scalar();
    sc.sitl_channels.emplace_back(thruster, static_cast<int>(r.integer("sitl.channels." + thruster, 1, 32)));
  }

  if (c.scheme == Scheme::GroundTruthPid && sc.plant == Plant::Rig)
    r.fail("control.scheme", "gt-pid", "the vehicle plant: the ground-truth PID of (7.1) runs on the model alone");

  // Geometry of the target: every point in front of the camera at the start.
  for (std::size_t i = 0; i < sc.target_points.size(); ++i)
    if (!(sc.target_points[i].z() > 0))
      r.fail("target.points." + std::to_string(i), "Z <= 0", "points in front of the camera (Z > 0)");

  sc.resolved_yaml = emit(tree.root);
  return sc;
}

}  // namespace seahold::io
