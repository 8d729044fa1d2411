#pragma once
// How a closed-loop run ended, and its figures of merit (SPEC A4).
//
//  held      the run reached its duration and, over the final window (settle_window, 100 s by
//            default), the mean position drifts less than 1 mm/s (least-squares slope of each
//            axis), with the target in view and at least 4 features. A limit cycle is allowed
//            and reported as limit_cycle_m (largest peak-to-peak position over that window).
//  lost      the target left the view, fewer than 4 features remained, the vehicle was carried
//            beyond the hold radius, or it was still drifting at the end.
//  diverged  non-finite or unbounded state.
//  interrupted  the user stopped the run (SIGINT / SIGTERM); the figures cover what ran.
#include <optional>
#include <string>
#include <vector>

#include "seahold/core/types.hpp"

namespace seahold::sim {

enum class Status { Held, Lost, Diverged, Interrupted };
std::string toString(Status s);

/// Why the loop stopped before its duration (nullopt: it ran to the end).
struct StopEvent {
  Status status = Status::Lost;
  std::string reason;
};

/// Position and attitude of every control period, for the figures of merit.
struct Trajectory {
  std::vector<double> t;
  std::vector<Vec3> position;  ///< Earth frame, m
  std::vector<Vec3> attitude;  ///< roll pitch yaw, rad
  int min_features = 0;
  void add(double time, const Vec6& eta) {
    t.push_back(time);
    position.push_back(eta.head<3>());
    attitude.push_back(eta.tail<3>());
  }
};

struct OutcomeCriteria {
  double settle_window_s = 100.0;
  double max_drift_mps = 1e-3;
  double settle_band_m = 0.01;     ///< settling: stays within 1 cm of its final value
  double on_station_m = 0.01;      ///< on_station: residual under 1 cm
};

struct Outcome {
  Status status = Status::Held;
  std::string stop_reason;
  bool on_station = false;
  std::optional<double> settling_time_s;
  Vec3 final_position_error_m = Vec3::Zero();     ///< mean over the final window, minus start
  Vec3 final_orientation_error_deg = Vec3::Zero();
  double max_excursion_m = 0.0;
  double limit_cycle_m = 0.0;
  double drift_mps = 0.0;        ///< largest |slope| of position over the final window
  int min_features = 0;
  long steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;

  /// One line for a terminal: status, residual, settling time, excursion.
  std::string briefReport() const;
};

/// The time after which the position stays within `band` of `reference`, along one axis (0, 1, 2)
/// or in norm (axis < 0): the first sample after the last one outside the band; nullopt when the
/// last sample is outside, the first sample's time when none is.
std::optional<double> settlingTime(const Trajectory& traj, const Vec3& reference, double band, int axis = -1);

/// Classifies a finished (or stopped) run. start_eta is the station to hold.
Outcome assessOutcome(const Trajectory& traj, const Vec6& start_eta, const std::optional<StopEvent>& stop,
                      const OutcomeCriteria& criteria);

/// JSON text of summary.json (keys of the run-folder contract).
std::string summaryJson(const Outcome& o, const std::string& scenario_name);

}  // namespace seahold::sim
