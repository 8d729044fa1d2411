#include "seahold/io/faults.hpp"

#include <array>
#include <cmath>
#include <set>

#include "seahold/io/scenario_reader.hpp"

namespace seahold::io {

namespace {

constexpr std::array<std::pair<FaultType, const char*>, 9> kFaultNames{{
    {FaultType::DroppedFrames, "dropped_frames"},
    {FaultType::FrozenCamera, "frozen_camera"},
    {FaultType::Jitter, "jitter"},
    {FaultType::Lamp, "lamp"},
    {FaultType::Occluder, "occluder"},
    {FaultType::MarineSnow, "marine_snow"},
    {FaultType::ThrusterStuck, "thruster_stuck"},
    {FaultType::Calibration, "calibration"},
    {FaultType::Dstar, "dstar"},
}};

}  // namespace

std::string toString(FaultType f) {
  for (const auto& [type, name] : kFaultNames)
    if (type == f) return name;
  return "?";
}

std::optional<FaultType> faultTypeFromName(const std::string& name) {
  for (const auto& [type, n] : kFaultNames)
    if (n == name) return type;
  return std::nullopt;
}

bool needsImages(FaultType f) {
  return f == FaultType::Lamp || f == FaultType::Occluder || f == FaultType::MarineSnow;
}

/// faults: a list of {type, start, duration, severity} maps; the schema checks only that it is a
/// list, so every element is checked here.
std::vector<Fault> parseFaults(const ScenarioReader& r, bool image_sensor) {
  const YAML::Node n = r.node("faults");
  if (!n.IsSequence()) r.fail("faults", "(not a list)", "a list of {type, start, duration, severity}");
  std::string names;
  for (const auto& [type, name] : kFaultNames) names += (names.empty() ? "" : ", ") + std::string(name);
  static const std::set<std::string> kKeys{"type", "start", "duration", "severity"};
  std::vector<Fault> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = "faults." + std::to_string(i);
    const YAML::Node f = n[i];
    if (!f.IsMap()) r.fail(key, ScenarioReader::scalarText(f), "a map {type, start, duration, severity}");
    for (const auto& kv : f) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "(not a name)";
      if (!kKeys.count(k)) r.fail(key + "." + k, "(unknown key)", "one of the keys [type, start, duration, severity]");
    }
    Fault fault;
    const YAML::Node type = f["type"];
    if (!type.IsDefined()) r.fail(key + ".type", "(missing)", "one of " + names);
    if (!type.IsScalar()) r.fail(key + ".type", "(not a name)", "one of " + names);
    const auto t = faultTypeFromName(type.Scalar());
    if (!t) r.fail(key + ".type", type.Scalar(), "one of " + names);
    fault.type = *t;
    if (needsImages(fault.type) && !image_sensor)
      r.fail(key + ".type", type.Scalar(),
             "a fault that can act on the sensor: " + type.Scalar() +
                 " changes rendered images, so it needs `sensor: images` (this scenario has `sensor: points`)");
    auto number = [&](const char* name, bool required, double fallback) {
      const YAML::Node v = f[name];
      if (!v.IsDefined()) {
        if (required) r.fail(key + "." + name, "(missing)", "a number");
        return fallback;
      }
      return r.numberOf(v, key + "." + name);
    };
    fault.start_s = number("start", true, 0.0);
    if (fault.start_s < 0) r.fail(key + ".start", f["start"].Scalar(), "a time >= 0 s");
    fault.duration_s = number("duration", true, 0.0);
    if (fault.duration_s < 0) r.fail(key + ".duration", f["duration"].Scalar(), "a duration >= 0 s");
    fault.severity = number("severity", false, 1.0);
    const std::string sev = f["severity"].IsDefined() ? f["severity"].Scalar() : "1";
    const double s = fault.severity;
    switch (fault.type) {
      case FaultType::Jitter:
        if (!(s >= 0 && s <= 10)) r.fail(key + ".severity", sev, "a factor in [0, 10]");
        break;
      case FaultType::Lamp:
        if (s < 0) r.fail(key + ".severity", sev, "a factor >= 0");
        break;
      case FaultType::Occluder:
        if (!(s > 0 && s <= 1)) r.fail(key + ".severity", sev, "a fraction of the image area in (0, 1]");
        break;
      case FaultType::ThrusterStuck:
        if (std::abs(s) > 1) r.fail(key + ".severity", sev, "a thruster value in [-1, 1]");
        break;
      case FaultType::Calibration:
        if (!(std::abs(s) < 0.5)) r.fail(key + ".severity", sev, "a fraction in (-0.5, 0.5)");
        break;
      case FaultType::MarineSnow:
        if (!(s > 0 && s <= 10)) r.fail(key + ".severity", sev, "a density factor in (0, 10]");
        break;
      case FaultType::Dstar:
        if (!(s > 0)) r.fail(key + ".severity", sev, "a factor > 0");
        break;
      default: break;
    }
    out.push_back(fault);
  }
  return out;
}

}  // namespace seahold::io
