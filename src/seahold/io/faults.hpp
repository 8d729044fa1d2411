#pragma once
// Faults injected into the loop (`faults:` in a scenario) and their parsing.
#include <optional>
#include <string>
#include <vector>

namespace seahold::io {

class ScenarioReader;

/// A fault injected into the loop (`faults:`), active for start <= t < start + duration.
/// The meaning of severity depends on the type (data/scenarios/defaults.yaml):
///   dropped_frames  no image: the sensor gives nothing (severity unused)
///   frozen_camera   the last frame (and its correspondences) repeated (severity unused)
///   jitter          control period ~ max(h, N(0.213 s, (0.115 s severity)^2)) (R2.4), severity in [0, 10]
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
/// Lamp, occluder and marine snow act on rendered images only.
bool needsImages(FaultType f);

struct Fault {
  FaultType type = FaultType::DroppedFrames;
  double start_s = 0.0;
  double duration_s = 0.0;
  double severity = 1.0;
  bool activeAt(double t_s) const { return t_s >= start_s && t_s < start_s + duration_s; }
};

/// The scenario's `faults` list, every element checked; a fault that needs images is refused
/// when image_sensor is false (it could not act on the ideal-point sensor).
std::vector<Fault> parseFaults(const ScenarioReader& r, bool image_sensor);

}  // namespace seahold::io
