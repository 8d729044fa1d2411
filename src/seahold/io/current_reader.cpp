#include "seahold/io/current_reader.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "seahold/io/data_paths.hpp"

namespace seahold::io {

namespace {

constexpr double kDeg = M_PI / 180.0;

struct MapReader {
  const ScenarioReader& r;
  YAML::Node n;
  std::string key;
  YAML::Node at(const std::string& k) const {
    const YAML::Node v = n[k];
    if (!v.IsDefined()) r.fail(key + "." + k, "(missing)", "a value");
    return v;
  }
  bool has(const std::string& k) const { return n[k].IsDefined(); }
  double number(const std::string& k) const { return r.numberOf(at(k), key + "." + k); }
  double positive(const std::string& k) const {
    const double v = number(k);
    if (!(v > 0)) r.fail(key + "." + k, numberText(v), "a positive number");
    return v;
  }
  double nonNegative(const std::string& k) const {
    const double v = number(k);
    if (!(v >= 0)) r.fail(key + "." + k, numberText(v), "a number >= 0");
    return v;
  }
  Vec3 vec3(const std::string& k) const {
    const YAML::Node v = at(k);
    if (!v.IsSequence() || v.size() != 3) r.fail(key + "." + k, ScenarioReader::scalarText(v), "a list of 3 numbers");
    Vec3 out;
    for (int i = 0; i < 3; ++i) out(i) = r.numberOf(v[i], fmt::format("{}.{}.{}", key, k, i));
    return out;
  }
  std::string text(const std::string& k) const {
    const YAML::Node v = at(k);
    if (!v.IsScalar()) r.fail(key + "." + k, "(not a scalar)", "a name");
    return v.Scalar();
  }
};

environment::GaussMarkovOptions gaussMarkov(const MapReader& m, const std::string& k, double unit) {
  const MapReader g{m.r, m.at(k), m.key + "." + k};
  m.r.checkKeys(g.n, g.key, {"mean", "tau_s", "sd", "min", "max"});
  environment::GaussMarkovOptions o;
  o.mean = g.number("mean") * unit;
  o.tau_s = g.positive("tau_s");
  o.sd = g.nonNegative("sd") * unit;
  if (g.has("min")) o.min = g.number("min") * unit;
  if (g.has("max")) o.max = g.number("max") * unit;
  if (const auto problem = o.validate()) m.r.fail(g.key, "", *problem);
  return o;
}

std::filesystem::path profileFile(const MapReader& m) {
  const std::string name = m.text("file");
  std::error_code ec;
  if (std::filesystem::exists(name, ec)) return name;
  std::filesystem::path in_data = dataDir() / "currents" / name;
  if (in_data.extension() != ".csv") in_data += ".csv";
  if (std::filesystem::exists(in_data, ec)) return in_data;
  m.r.fail(m.key + ".file", name, "an existing CSV file or the name of one in " + (dataDir() / "currents").string());
}

void parseTide(const MapReader& m, environment::CurrentSpec& s) {
  const MapReader t{m.r, m.at("tide"), m.key + ".tide"};
  m.r.checkKeys(t.n, t.key, {"flood_azimuth_deg", "ebb_azimuth_deg", "constituents"});
  s.flood_azimuth_rad = t.number("flood_azimuth_deg") * kDeg;
  s.ebb_azimuth_rad = t.number("ebb_azimuth_deg") * kDeg;
  const YAML::Node list = t.at("constituents");
  if (!list.IsSequence() || list.size() == 0 || list.size() > 64)
    m.r.fail(t.key + ".constituents", ScenarioReader::scalarText(list), "a list of 1 to 64 {name, amplitude_mps, phase_deg, period_h}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const MapReader c{m.r, list[i], fmt::format("{}.constituents.{}", t.key, i)};
    m.r.checkKeys(c.n, c.key, {"name", "amplitude_mps", "phase_deg", "period_h"});
    s.tide.push_back({.name = c.text("name"),
                      .amplitude_mps = c.nonNegative("amplitude_mps"),
                      .phase_rad = c.number("phase_deg") * kDeg,
                      .period_s = c.positive("period_h") * 3600.0});
  }
}

}  // namespace

environment::CurrentSpec parseCurrent(const ScenarioReader& r) {
  using environment::CurrentModel;
  environment::CurrentSpec s;
  const YAML::Node n = r.node("current");
  if (n.IsSequence()) {
    s.value = r.vec3("current");
    return s;
  }
  const MapReader m{r, n, "current"};
  if (!n.IsMap()) r.fail("current", ScenarioReader::scalarText(n), "a list [X_c, Y_c, Z_c] or a map with `model:`");
  const std::string model = m.text("model");
  if (model == "constant") {
    r.checkKeys(n, "current", {"model", "value"});
    s.value = m.vec3("value");
  } else if (model == "step" || model == "ramp") {
    s.model = model == "step" ? CurrentModel::Step : CurrentModel::Ramp;
    r.checkKeys(n, "current", model == "step" ? std::set<std::string>{"model", "from", "to", "start"}
                                                : std::set<std::string>{"model", "from", "to", "start", "duration"});
    s.from = m.vec3("from");
    s.to = m.vec3("to");
    s.start_s = m.nonNegative("start");
    if (s.model == CurrentModel::Ramp) s.duration_s = m.positive("duration");
  } else if (model == "gauss-markov") {
    s.model = CurrentModel::GaussMarkov;
    r.checkKeys(n, "current", {"model", "speed", "azimuth_deg", "elevation_deg"});
    s.speed = gaussMarkov(m, "speed", 1.0);
    if (s.speed.min < 0.0) s.speed.min = 0.0;
    if (s.speed.mean < 0.0) r.fail("current.speed.mean", numberText(s.speed.mean), "a speed >= 0");
    s.azimuth_rad = gaussMarkov(m, "azimuth_deg", kDeg);
    s.elevation_rad = gaussMarkov(m, "elevation_deg", kDeg);
  } else if (model == "profile") {
    s.model = CurrentModel::Profile;
    r.checkKeys(n, "current", {"model", "file", "station_depth_m", "variation", "tide"});
    s.profile = std::make_shared<const environment::CurrentProfile>(environment::CurrentProfile::load(profileFile(m)));
    s.station_depth_m = m.nonNegative("station_depth_m");
    if (m.has("variation")) {
      const MapReader v{r, m.at("variation"), "current.variation"};
      r.checkKeys(v.n, v.key, {"tau_s", "sd"});
      environment::GaussMarkovOptions o;
      o.tau_s = v.positive("tau_s");
      o.sd = v.nonNegative("sd");
      s.row_variation = o;
    }
    if (m.has("tide")) parseTide(m, s);
  } else {
    r.fail("current.model", model, "constant, step, ramp, gauss-markov or profile");
  }
  return s;
}

}  // namespace seahold::io
