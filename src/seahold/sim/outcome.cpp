#include "seahold/sim/outcome.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace seahold::sim {

std::string toString(Status s) {
  switch (s) {
    case Status::Held: return "held";
    case Status::Lost: return "lost";
    case Status::Diverged: return "diverged";
    case Status::Interrupted: return "interrupted";
  }
  return "?";
}

namespace {

/// Least-squares slope of y(t).
double slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  if (t.size() < 2) return 0.0;
  double st = 0, sy = 0;
  for (std::size_t i = 0; i < t.size(); ++i) st += t[i], sy += y[i];
  const double mt = st / n, my = sy / n;
  double stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) stt += (t[i] - mt) * (t[i] - mt), sty += (t[i] - mt) * (y[i] - my);
  return stt > 0 ? sty / stt : 0.0;
}

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

std::optional<double> settlingTime(const Trajectory& traj, const Vec3& reference, double band, int axis) {
  for (std::size_t i = traj.t.size(); i-- > 0;) {
    const Vec3 d = traj.position[i] - reference;
    if ((axis < 0 ? d.norm() : std::abs(d[axis])) > band)
      return i + 1 < traj.t.size() ? std::optional<double>(traj.t[i + 1]) : std::nullopt;
  }
  return traj.t.empty() ? std::nullopt : std::optional<double>(traj.t.front());
}

Outcome assessOutcome(const Trajectory& traj, const Vec6& start_eta, const std::optional<StopEvent>& stop,
                      const OutcomeCriteria& criteria) {
  Outcome o;
  o.min_features = traj.min_features;
  o.steps = static_cast<long>(traj.t.size());
  o.sim_time_s = traj.t.empty() ? 0.0 : traj.t.back();
  if (traj.t.empty()) {
    o.status = stop ? stop->status : Status::Lost;
    o.stop_reason = stop ? stop->reason : "the run produced no control period";
    return o;
  }
  const Vec3 p0 = start_eta.head<3>();
  for (const auto& p : traj.position)
    if (p.allFinite()) o.max_excursion_m = std::max(o.max_excursion_m, (p - p0).norm());

  // The final window: the last settle_window seconds (all of the run if it is shorter).
  const double t_end = traj.t.back();
  std::size_t first = 0;
  while (first + 1 < traj.t.size() && traj.t[first] < t_end - criteria.settle_window_s) ++first;
  const std::size_t n = traj.t.size() - first;
  std::vector<double> tw(traj.t.begin() + static_cast<long>(first), traj.t.end());
  Vec3 mean = Vec3::Zero(), mean_att = Vec3::Zero();
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  bool finite = true;
  for (std::size_t i = first; i < traj.t.size(); ++i) {
    finite = finite && traj.position[i].allFinite() && traj.attitude[i].allFinite();
    mean += traj.position[i] / static_cast<double>(n);
    for (int k = 0; k < 3; ++k) mean_att[k] += wrapAngle(traj.attitude[i][k] - start_eta[3 + k]) / static_cast<double>(n);
    lo = lo.cwiseMin(traj.position[i]);
    hi = hi.cwiseMax(traj.position[i]);
  }
  if (finite) {
    o.final_position_error_m = mean - p0;
    o.final_orientation_error_deg = mean_att * 180.0 / M_PI;
    o.limit_cycle_m = (hi - lo).maxCoeff();
    for (int k = 0; k < 3; ++k) {
      std::vector<double> y(n);
      for (std::size_t i = 0; i < n; ++i) y[i] = traj.position[first + i][k];
      o.drift_mps = std::max(o.drift_mps, std::abs(slope(tw, y)));
    }
    o.settling_time_s = settlingTime(traj, mean, criteria.settle_band_m);  // around the final value
  }
  o.on_station = finite && o.final_position_error_m.norm() < criteria.on_station_m;

  if (stop) {
    o.status = stop->status;
    o.stop_reason = stop->reason;
    if (o.status != Status::Held) o.on_station = false;
    if (o.status == Status::Diverged || o.status == Status::Lost) o.settling_time_s.reset();
    return o;
  }
  if (!finite) {
    o.status = Status::Diverged;
    o.stop_reason = "the state became non-finite";
    o.on_station = false;
  } else if (o.drift_mps > criteria.max_drift_mps) {
    o.status = Status::Lost;
    o.stop_reason = fmt::format(
        "not stationary: over the final {:.0f} s the mean position still drifts at {:.2f} mm/s (limit {:.1f} mm/s)",
        criteria.settle_window_s, o.drift_mps * 1e3, criteria.max_drift_mps * 1e3);
    o.on_station = false;
    o.settling_time_s.reset();
  } else {
    o.status = Status::Held;
    o.stop_reason = fmt::format("stationary over the final {:.0f} s with a residual of {:.1f} mm",
                                criteria.settle_window_s, o.final_position_error_m.norm() * 1e3);
  }
  return o;
}

std::string Outcome::briefReport() const {
  std::string s = fmt::format("{}: {}", toString(status), stop_reason);
  s += fmt::format("\n  residual [{:+.4f} {:+.4f} {:+.4f}] m, attitude [{:+.3f} {:+.3f} {:+.3f}] deg",
                   final_position_error_m.x(), final_position_error_m.y(), final_position_error_m.z(),
                   final_orientation_error_deg.x(), final_orientation_error_deg.y(),
                   final_orientation_error_deg.z());
  s += fmt::format("\n  settling {} s, max excursion {:.3f} m, limit cycle {:.4f} m, min features {}",
                   settling_time_s ? fmt::format("{:.1f}", *settling_time_s) : std::string("never"),
                   max_excursion_m, limit_cycle_m, min_features);
  s += fmt::format("\n  {} periods, {:.1f} s simulated in {:.3f} s ({:.0f}x real time)", steps, sim_time_s,
                   wall_time_s, realtime_factor);
  return s;
}

std::string summaryJson(const Outcome& o, const std::string& scenario_name) {
  auto vec = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  nlohmann::json j;
  j["scenario"] = scenario_name;
  j["status"] = toString(o.status);
  j["stop_reason"] = o.stop_reason;
  j["on_station"] = o.on_station;
  j["settling_time_s"] = o.settling_time_s ? nlohmann::json(*o.settling_time_s) : nlohmann::json(nullptr);
  j["final_position_error_m"] = vec(o.final_position_error_m);
  j["final_orientation_error_deg"] = vec(o.final_orientation_error_deg);
  j["max_excursion_m"] = o.max_excursion_m;
  j["limit_cycle_m"] = o.limit_cycle_m;
  j["drift_mps"] = o.drift_mps;
  j["min_features"] = o.min_features;
  j["steps"] = o.steps;
  j["sim_time_s"] = o.sim_time_s;
  j["wall_time_s"] = o.wall_time_s;
  j["realtime_factor"] = o.realtime_factor;
  return j.dump(2) + "\n";
}

}  // namespace seahold::sim
