#include "seahold/sim/fault_schedule.hpp"

namespace seahold::sim {

ActiveFaults FaultSchedule::at(double t_s) const {
  ActiveFaults a;
  for (const io::Fault& f : faults_) {
    if (!f.activeAt(t_s)) continue;
    a.any = true;
    switch (f.type) {
      case io::FaultType::DroppedFrames: a.dropped_frame = true; break;
      case io::FaultType::FrozenCamera: a.frozen_camera = true; break;
      case io::FaultType::MarineSnow: a.marine_snow = f.severity; break;
      case io::FaultType::Jitter: a.jitter = f.severity; break;
      case io::FaultType::Lamp: a.lamp = f.severity; break;
      case io::FaultType::Occluder:
        a.occluder_area = f.severity;
        a.occluder_phase = f.duration_s > 0 ? (t_s - f.start_s) / f.duration_s : 0.0;
        break;
      case io::FaultType::ThrusterStuck: a.thruster_stuck = f.severity; break;
      case io::FaultType::Calibration: a.calibration = f.severity; break;
      case io::FaultType::Dstar: a.dstar_factor = f.severity; break;
    }
  }
  return a;
}

camera::Intrinsics miscalibrated(const camera::Intrinsics& K, double e) {
  camera::Intrinsics out = K;
  out.alpha_x *= 1.0 + e;
  out.alpha_y *= 1.0 + e;
  out.x0 *= 1.0 + e;
  out.y0 *= 1.0 + e;
  return out;
}

}  // namespace seahold::sim
