#include "seahold/io/rig_file.hpp"

#include <cmath>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "seahold/core/error.hpp"
#include "seahold/io/yaml_file.hpp"

namespace seahold::io {

using rig::AxisParams;
using rig::InnerStepMode;
using rig::RigParams;

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& expected) const {
    throw InputError(file_, key, value, expected);
  }

  static std::string text(const YAML::Node& n) { return describeNode(n); }

  void allowOnly(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& keys) const {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar())
        fail(prefix + text(kv.first), text(kv.second), "a plain key name (not a list or a map)");
      const std::string key = kv.first.Scalar();
      if (!keys.count(key)) {
        std::string list;
        for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
        fail(prefix + key, text(kv.second), "one of the keys " + list);
      }
    }
  }

  YAML::Node required(const YAML::Node& map, const std::string& prefix, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(prefix + key, "", "a value (the key is required)");
    return n;
  }

  YAML::Node map(const YAML::Node& parent, const std::string& prefix, const std::string& key) const {
    const YAML::Node n = required(parent, prefix, key);
    if (!n.IsMap()) fail(prefix + key, text(n), "a map");
    return n;
  }

  double number(const YAML::Node& n, const std::string& key) const { return finiteNumber(n, file_, key); }

  double number(const YAML::Node& map, const std::string& prefix, const std::string& key) const {
    return number(required(map, prefix, key), prefix + key);
  }

  int integer(const YAML::Node& map, const std::string& prefix, const std::string& key) const {
    const double x = number(map, prefix, key);
    if (x != std::floor(x) || std::abs(x) > 1e9) fail(prefix + key, text(map[key]), "an integer");
    return static_cast<int>(x);
  }

  bool boolean(const YAML::Node& map, const std::string& prefix, const std::string& key) const {
    const YAML::Node n = required(map, prefix, key);
    if (!n.IsScalar()) fail(prefix + key, text(n), "true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(prefix + key, n.Scalar(), "true or false");
    }
  }

  std::string string(const YAML::Node& map, const std::string& key, bool is_required) const {
    const YAML::Node n = map[key];
    if (!n) {
      if (is_required) fail(key, "", "a value (the key is required)");
      return {};
    }
    if (!n.IsScalar()) fail(key, text(n), "a string");
    return n.Scalar();
  }

  AxisParams axis(const YAML::Node& axes, const std::string& key, const std::string& name) const {
    const std::string p = "axes." + key + ".";
    const YAML::Node n = map(axes, "axes.", key);
    allowOnly(n, p,
              {"stroke_m", "step_m", "travel_per_rev_m", "encoder_counts_per_rev", "max_speed_mps",
               "acceleration_mps2", "deceleration_mps2", "natural_frequency_radps", "damping_ratio", "slack_m",
               "free_damping_per_s", "miss_probability", "max_missed_steps"});
    AxisParams a;
    a.name = name;
    a.stroke_m = number(n, p, "stroke_m");
    a.step_m = number(n, p, "step_m");
    a.travel_per_rev_m = number(n, p, "travel_per_rev_m");
    a.encoder_counts_per_rev = integer(n, p, "encoder_counts_per_rev");
    a.max_speed_mps = number(n, p, "max_speed_mps");
    a.acceleration_mps2 = number(n, p, "acceleration_mps2");
    a.deceleration_mps2 = number(n, p, "deceleration_mps2");
    a.natural_frequency_radps = number(n, p, "natural_frequency_radps");
    a.damping_ratio = number(n, p, "damping_ratio");
    a.slack_m = number(n, p, "slack_m");
    a.free_damping_per_s = number(n, p, "free_damping_per_s");
    a.miss_probability = number(n, p, "miss_probability");
    a.max_missed_steps = integer(n, p, "max_missed_steps");
    return a;
  }

 private:
  std::string file_;
};

}  // namespace

RigParams loadRigFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const Reader r(file);
  const YAML::Node root = loadYamlFile(path);
  r.allowOnly(root, "", {"name", "description", "physics_step_s", "axes", "emulation"});

  RigParams p;
  p.name = r.string(root, "name", true);
  if (root["physics_step_s"]) p.physics_step_s = r.number(root, "", "physics_step_s");

  const YAML::Node axes = r.map(root, "", "axes");
  r.allowOnly(axes, "axes.", {"x", "y", "z"});
  p.x = r.axis(axes, "x", "X");
  p.y = r.axis(axes, "y", "Y");
  p.z = r.axis(axes, "z", "Z");

  const std::string ep = "emulation.";
  const YAML::Node em = r.map(root, "", "emulation");
  r.allowOnly(em, ep, {"T_vs_s", "inner_steps", "inner_step", "inner_step_s", "K_ix", "K_iy", "start_m", "jitter"});
  auto& e = p.emulation;
  e.T_vs_s = r.number(em, ep, "T_vs_s");
  e.inner_steps = r.integer(em, ep, "inner_steps");
  const YAML::Node mode = r.required(em, ep, "inner_step");
  if (mode.IsScalar() && mode.Scalar() == "divide") e.inner_step_mode = InnerStepMode::divide;
  else if (mode.IsScalar() && mode.Scalar() == "fixed") e.inner_step_mode = InnerStepMode::fixed;
  else r.fail(ep + "inner_step", Reader::text(mode), "divide or fixed");
  e.inner_step_s = r.number(em, ep, "inner_step_s");
  e.K_ix = r.number(em, ep, "K_ix");
  e.K_iy = r.number(em, ep, "K_iy");
  const YAML::Node start = r.required(em, ep, "start_m");
  if (!start.IsSequence() || start.size() != 3) r.fail(ep + "start_m", Reader::text(start), "a list of 3 numbers [X, Y, Z]");
  for (int i = 0; i < 3; ++i) e.start_R[i] = r.number(start[i], ep + "start_m");
  if (const YAML::Node j = em["jitter"]) {
    const std::string jp = ep + "jitter.";
    if (!j.IsMap()) r.fail(ep + "jitter", Reader::text(j), "a map");
    r.allowOnly(j, jp, {"enabled", "mean_s", "sd_s"});
    e.jitter.enabled = r.boolean(j, jp, "enabled");
    e.jitter.mean_s = r.number(j, jp, "mean_s");
    e.jitter.sd_s = r.number(j, jp, "sd_s");
  }
  if (const auto problem = p.validate()) r.fail(problem->key, problem->value, problem->expected);
  return p;
}

}  // namespace seahold::io
