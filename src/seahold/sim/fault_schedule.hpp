#pragma once
// The faults of a scenario (io::Fault, `faults:`) as the loop sees them at one instant: which
// are active at time t and with what severity. Faults of the same type that overlap: the later
// one in the list wins.
//
// Frame faults (images only): lamp power x severity, marine snow on at density x severity, and a dark occluder disc of
// area severity x W x H (radius sqrt(severity W H / pi) px) whose centre crosses the image from
// left to right over the fault's duration, x_c = -r + (W + 2 r) phase, y_c = H (0.35 + 0.3 phase),
// phase = (t - start) / duration in [0, 1).
#include <optional>
#include <vector>

#include "seahold/camera/pinhole.hpp"
#include "seahold/io/scenario.hpp"

namespace seahold::sim {

struct ActiveFaults {
  bool any = false;
  bool dropped_frame = false;
  bool frozen_camera = false;
  std::optional<double> jitter;          ///< severity: s.d. factor on 115 ms
  std::optional<double> lamp;            ///< lamp power factor
  std::optional<double> marine_snow;     ///< snow density factor
  std::optional<double> occluder_area;   ///< fraction of the image area
  double occluder_phase = 0.0;           ///< 0 at the fault's start, -> 1 at its end
  std::optional<double> thruster_stuck;  ///< port thruster value
  std::optional<double> calibration;     ///< fractional error of the estimator's intrinsics
  double dstar_factor = 1.0;             ///< on the law's d* / Z_g*
};

class FaultSchedule {
 public:
  explicit FaultSchedule(std::vector<io::Fault> faults) : faults_(std::move(faults)) {}
  ActiveFaults at(double t_s) const;
  bool empty() const { return faults_.empty(); }

 private:
  std::vector<io::Fault> faults_;
};

/// The intrinsics the estimator believes under a calibration error e: alpha_x, alpha_y, x0, y0
/// each multiplied by (1 + e); skew and size unchanged.
camera::Intrinsics miscalibrated(const camera::Intrinsics& K, double e);

}  // namespace seahold::sim
