#include "seahold/experiments/ch6.hpp"

#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "seahold/io/atomic_file.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/experiments/sweep.hpp"
#include "seahold/sim/run.hpp"
#include "seahold/vehicle/capacity.hpp"

namespace seahold::experiments {

namespace fs = std::filesystem;

namespace {

struct RunRecord {
  sim::Outcome outcome;
  sim::Trajectory traj;
  double settle_window = 0.0, settle_dwell = 0.0;  ///< of the scenario run (A4)
  Vec3 current_W = Vec3::Zero();
  double dstar = 0.0;
};

RunRecord runPreset(const std::string& preset, const std::vector<std::string>& sets, const fs::path& folder,
                    const Ch6Options& opt) {
  io::ScenarioRequest req{.preset = preset, .sets = sets};
  if (opt.quick) req.sets.push_back("duration=200");
  const io::Scenario sc = io::loadScenario(req);
  RunRecord r{.settle_window = sc.settle_window, .settle_dwell = sc.settle_dwell, .current_W = sc.current_W,
              .dstar = sc.control.dstar};
  sim::RunOptions ro{.stop = opt.stop, .trajectory_out = &r.traj};
  if (!folder.empty()) {
    fs::create_directories(folder);
    ro.out_dir = folder;
  }
  r.outcome = sim::runScenario(sc, ro);
  return r;
}

/// Time after which axis k stays within band of its mean over the final window, for at least the
/// settle dwell (A4); none for a run without a steady state.
std::optional<double> axisSettling(const RunRecord& r, int k, double window, double dwell, double band = 0.01) {
  const sim::Trajectory& tr = r.traj;
  if (tr.t.empty() || !r.outcome.final_position_error_m) return std::nullopt;
  Vec3 mean = Vec3::Zero();
  int n = 0;
  for (std::size_t i = 0; i < tr.t.size(); ++i)
    if (tr.t[i] >= tr.t.back() - window) mean += tr.position[i], ++n;
  return sim::settlingTime(tr, mean / n, band, k, dwell);
}

std::string seconds(const std::optional<double>& s) { return s ? fmt::format("{:.0f} s", *s) : "never"; }
std::string mm(double m) { return fmt::format("{:+.1f} mm", m * 1e3); }
/// A steady-state component, or "-" for a run that has none (lost, diverged, interrupted).
std::string mm(const std::optional<Vec3>& v, int k) { return v ? mm((*v)[k]) : "-"; }

/// Mean and s.d. of each axis error and of the heading, from sample `from` on (T10).
struct Deviation {
  Vec3 mean = Vec3::Zero(), sd = Vec3::Zero();
  double mean_radius = 0, max_radius = 0, yaw_mean_deg = 0, yaw_sd_deg = 0;
  double beyond_1deg = 0;  ///< fraction of samples with |heading| > 1 deg
};
Deviation deviation(const sim::Trajectory& tr, std::size_t from) {
  Deviation d;
  const std::size_t n = tr.t.size() > from ? tr.t.size() - from : 0;
  if (n == 0) return d;
  for (std::size_t i = from; i < tr.t.size(); ++i) {
    d.mean += tr.position[i] / double(n);
    d.yaw_mean_deg += tr.attitude[i].z() * 180 / M_PI / double(n);
    const double r = tr.position[i].norm();
    d.mean_radius += r / double(n);
    d.max_radius = std::max(d.max_radius, r);
    if (std::abs(tr.attitude[i].z()) * 180 / M_PI > 1.0) d.beyond_1deg += 1.0 / double(n);
  }
  for (std::size_t i = from; i < tr.t.size(); ++i) {
    d.sd += (tr.position[i] - d.mean).cwiseAbs2() / double(n);
    d.yaw_sd_deg += std::pow(tr.attitude[i].z() * 180 / M_PI - d.yaw_mean_deg, 2) / double(n);
  }
  d.sd = d.sd.cwiseSqrt();
  d.yaw_sd_deg = std::sqrt(d.yaw_sd_deg);
  return d;
}

}  // namespace

Ch6Report reproduceCh6(const Ch6Options& opt) {
  const fs::path runs = opt.out_dir / "runs";
  std::string md = "## Chapter 6: 2 1/2 D station keeping of the 6-d.o.f. ANGUS model\n\n";
  md += "Command: `seahold reproduce ch6 --out docs` (figures by `scripts/plot_ch6.py`). Ideal points, "
        "T_s = 0.2 s, one period of delay, RK4 at 20 ms; the outcome rules are those of SPEC A4.\n\n";
  std::string brief;

  // (a) the 176-run sweep, then the capacity limits.
  SweepSpec sweep;
  sweep.base.preset = "ch6-run1";
  if (opt.quick) sweep.base.sets.push_back("duration=200");
  sweep.axes = {parseGridAxis(opt.quick ? "current.0=0:-1.0:-0.5" : "current.0=0:-1.0:-0.1"),
                parseGridAxis(opt.quick ? "current.1=0:-0.3:-0.3" : "current.1=0:-0.3:-0.1"),
                parseGridAxis(opt.quick ? "current.2=0:-0.3:-0.3" : "current.2=0:-0.3:-0.1")};
  sweep.jobs = opt.jobs;
  sweep.stop = opt.stop;
  fs::create_directories(opt.out_dir / "sweep-ch6");
  const SweepResult swept = runSweep(sweep, opt.out_dir / "sweep-ch6");
  int held = 0, on_station = 0, never_settled = 0;
  double worst_settle = 0, worst_residual = 0;
  std::string failures;
  for (const auto& r : swept.runs) {
    if (!r.finished) continue;
    if (r.outcome.status == sim::Status::Held) ++held;
    else failures += fmt::format(" ({:.1f}, {:.1f}, {:.1f}) {}: {};", r.values[0], r.values[1], r.values[2],
                                 sim::toString(r.outcome.status), r.outcome.stop_reason);
    if (r.outcome.status == sim::Status::Held && !r.outcome.settling_time_s) ++never_settled;
    if (r.outcome.on_station) ++on_station;
    if (r.outcome.settling_time_s) worst_settle = std::max(worst_settle, *r.outcome.settling_time_s);
    if (r.outcome.final_position_error_m)
      worst_residual = std::max(worst_residual, r.outcome.final_position_error_m->norm());
  }
  const auto model = io::loadVehicleFile(io::loadScenario({.preset = "ch6-run1"}).vehicle_file);
  const vehicle::CurrentCapacity cap = vehicle::currentCapacity(*model);
  // Each capacity edge with the other two currents explicitly zero: 0.1 m/s steps from the sweep's
  // edge until a run is not held, then 0.01 m/s steps between the last held and that value.
  struct Edge {
    std::optional<double> first_failing;  ///< to 0.01 m/s
    std::string status;                   ///< of the run at first_failing
  };
  auto findEdge = [&](int axis, double start) {
    SweepSpec probe;
    probe.base.preset = "ch6-run1";
    if (opt.quick) probe.base.sets.push_back("duration=200");
    for (int k = 0; k < 3; ++k)
      if (k != axis) probe.base.sets.push_back(fmt::format("current.{}=0", k));
    probe.jobs = opt.jobs;
    probe.stop = opt.stop;
    const std::string key = fmt::format("current.{}", axis);
    auto firstFail = [](const SweepResult& s) -> const SweepRun* {
      for (const auto& r : s.runs)
        if (r.finished && r.outcome.status != sim::Status::Held) return &r;
      return nullptr;
    };
    probe.axes = {parseGridAxis(fmt::format("{}={:.2f}:{:.2f}:-0.1", key, start, start - 1.5))};
    const SweepResult coarse_runs = runSweep(probe, {});
    const SweepRun* coarse = firstFail(coarse_runs);
    Edge e;
    if (!coarse) return e;
    const double held = coarse->values[0] + 0.1;
    probe.axes = {parseGridAxis(fmt::format("{}={:.2f}:{:.2f}:-0.01", key, held - 0.01, coarse->values[0] + 0.005))};
    const SweepResult fine = runSweep(probe, {});
    const SweepRun* f = firstFail(fine);
    if (!f) f = coarse;
    e.first_failing = f->values[0];
    e.status = sim::toString(f->outcome.status);
    return e;
  };
  const Edge ex = findEdge(0, -1.0), ey = findEdge(1, -0.3), ez = findEdge(2, -0.3);
  auto edgeCell = [](const Edge& e, double capacity) {
    return fmt::format("{} (static capacity {:.2f} m/s)",
                       e.first_failing ? fmt::format("{:.2f} m/s, {}", *e.first_failing, e.status)
                                       : std::string("none failed down to 1.5 m/s beyond"),
                       -capacity);
  };

  md += "### T6: the current sweep (R6.3 a)\n\n";
  md += fmt::format("{} runs over X_c = 0..-1.0, Y_c = 0..-0.3, Z_c = 0..-0.3 m/s (`sweep-ch6/results.csv`, "
                    "{:.1f} s wall with -j {}).\n\n",
                    swept.runs.size(), swept.wall_time_s, opt.jobs);
  md += "| | thesis | seahold |\n|---|---|---|\n";
  md += fmt::format("| runs held | all 176 return and stay | {} of {} held, {} within 1 cm of the start |\n", held,
                    swept.runs.size(), on_station);
  md += fmt::format("| slowest settling (to 1 cm of final, for 30 s) | up to ~150 s | {:.0f} s ({} held runs never "
                    "settle) |\n",
                    worst_settle, never_settled);
  md += fmt::format("| largest residual offset | millimetres | {:.1f} mm (A9) |\n", worst_residual * 1e3);
  md += fmt::format("| first failing X_c (Y_c = Z_c = 0) | below -1 m/s | {} |\n", edgeCell(ex, cap.negative[0].speed));
  md += fmt::format("| first failing Y_c (X_c = Z_c = 0) | below -0.3 m/s | {} |\n", edgeCell(ey, cap.negative[1].speed));
  md += fmt::format("| first failing Z_c (X_c = Y_c = 0) | below -0.3 m/s | {} |\n\n", edgeCell(ez, cap.negative[2].speed));
  md += "Each edge: 0.1 m/s steps from the sweep's limit with the other two currents zero, then 0.01 m/s steps "
        "between the last held value and the first that is not held; the static capacity is the largest current "
        "the thrusters can balance at equilibrium (`vehicle/capacity`).\n\n";
  if (!failures.empty()) md += "Runs not held:" + failures + "\n\n";
  brief += fmt::format("ch6 sweep: {}/{} held, {} on station\n", held, swept.runs.size(), on_station);

  // (b) runs 1-3, thesis scheme and tilt-compensated variant.
  md += "### T7: runs 1-3 (R6.3 b)\n\n";
  md += "Residuals are the mean over the last 100 s, minus the start; tilt is the equilibrium roll/pitch; a "
        "lost run has neither settling nor residual (`-`).\n\n";
  md += "| run | current (m/s) | scheme | status | settling | settling x / y / z | limit cycle | residual x, y, z | roll, pitch | d* tan(tilt) x, y |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  const char* axis_name[] = {"x (surge)", "y (sway)", "z (heave)"};
  std::array<int, 3> slowest_count{};  // runs in which each axis settles last (never counts as last)
  int runs_with_settling = 0;
  for (int run = 1; run <= 3; ++run) {
    for (const std::string scheme : {"2.5d", "2.5d-tilt-compensated"}) {
      const std::string name = fmt::format("ch6-run{}", run);
      const std::string folder = scheme == "2.5d" ? name : name + "-tilt-compensated";
      const RunRecord r = runPreset(name, {"control.scheme=" + scheme}, runs / folder, opt);
      const auto& o = r.outcome;
      std::string tilt = "-", offset = "-";
      if (const auto& att = o.final_orientation_error_deg) {
        const double roll = att->x() * M_PI / 180, pitch = att->y() * M_PI / 180;
        tilt = fmt::format("{:+.2f}, {:+.2f} deg", att->x(), att->y());
        offset = mm(-r.dstar * std::tan(pitch)) + ", " + mm(r.dstar * std::tan(roll));
      }
      std::string per_axis = "-";
      if (o.final_position_error_m) {
        std::array<std::optional<double>, 3> ax;
        for (int k = 0; k < 3; ++k) ax[k] = axisSettling(r, k, r.settle_window, r.settle_dwell);
        per_axis = seconds(ax[0]) + " / " + seconds(ax[1]) + " / " + seconds(ax[2]);
        int last = 0;
        for (int k = 1; k < 3; ++k)
          if (!ax[k] || (ax[last] && *ax[k] > *ax[last])) last = k;
        if (ax[0] || ax[1] || ax[2]) ++slowest_count[last], ++runs_with_settling;
      }
      md += fmt::format("| {} | ({:.1f}, {:.1f}, {:.1f}) | {} | {} | {} | {} | {:.1f} mm | {}, {}, {} | {} | {} |\n", run,
                        r.current_W.x(), r.current_W.y(), r.current_W.z(),
                        scheme, sim::toString(o.status), o.final_position_error_m ? seconds(o.settling_time_s) : "-",
                        per_axis, o.limit_cycle_m * 1e3,
                        mm(o.final_position_error_m, 0), mm(o.final_position_error_m, 1),
                        mm(o.final_position_error_m, 2), tilt, offset);
      brief += fmt::format("run {} {}: {}\n", run, scheme, sim::toString(o.status));
    }
  }
  {
    int slow = 0;
    for (int k = 1; k < 3; ++k)
      if (slowest_count[k] > slowest_count[slow]) slow = k;
    const io::Scenario s1 = io::loadScenario({.preset = "ch6-run1"});
    const Vec6& Kp = s1.control.Kp;
    const Vec6& Ki = s1.control.Ki;
    md += fmt::format("\nPer axis (each axis to 1 cm of its own final mean, for the dwell): {} is the last to settle "
                      "in {} of the {} runs that settle at all. ",
                      axis_name[slow], slowest_count[slow], runs_with_settling);
    md += fmt::format(
        "{}: the proportional gains are Kp = {:.1f} / {:.1f} / {:.1f} (x / y / z), so heave's is {:.0f}x smaller "
        "than surge's, and with Ki_z = {:.2f} its integral time Kp_z / Ki_z is {:.0f} s (surge {:.0f} s, sway {:.0f} s): "
        "heave is the weakest loop and removes its current's offset last.\n",
        slow == 2 ? "The gains explain it" : "Heave is not the slowest here, although", Kp[0], Kp[1], Kp[2],
        Kp[0] / Kp[2], Ki[2], Kp[2] / Ki[2], Kp[0] / Ki[0], Kp[1] / Ki[1]);
  }
  {
    const io::Scenario s1 = io::loadScenario({.preset = "ch6-run1"});
    md += "\nThesis: settling about 50 s (run 1) to 150 s (run 3); run 2 residual 0.8 mm X, -2.5 mm Y, -0.05 deg "
          "roll, -0.02 deg pitch. With the printed model the vehicle tilts by degrees under the current (A9), the "
          "integral action zeroes the controlled point's image error, and the station offset follows d* tan(tilt) "
          "(last column: x = -d* tan(pitch), y = +d* tan(roll)). The tilt-compensated task removes it.\n\n";
    md += fmt::format(
        "Settling is the time after which the position stays within 1 cm of its final mean (A4), counted only if "
        "it then stays there for the settle dwell ({:.0f} s): an in-band last sample alone is `never`. The high surge "
        "gains make the thrusters ring (the thesis's figs. 6.6 and 6.23); where that limit cycle is 2 cm or more "
        "peak to peak the position never stays in the 1 cm band, and the settling time is `never`. A limit cycle "
        "over {:.0f} cm peak to peak makes the run `oscillating` rather than `held`. The thesis read its 50-150 s "
        "from the plots' envelopes.\n\n",
        s1.settle_dwell, s1.max_limit_cycle * 100);
  }

  md += "Figures (as figs. 6.2-6.8): ";
  for (const char* fig : {"position_error", "orientation_error", "task_translation", "task_rotation", "thrusters",
                          "pixel_errors", "feature_trajectories"})
    md += fmt::format("[{0}](runs/ch6-run1/figures/{0}.png) ", fig);
  md += "of run 1; the same names under `runs/ch6-run2/`, `runs/ch6-run3/` and the `-tilt-compensated` folders.\n\n"
        "![run 2 position error](runs/ch6-run2/figures/position_error.png)\n"
        "![run 2 tilt-compensated position error](runs/ch6-run2-tilt-compensated/figures/position_error.png)\n\n";

  // (c) slow PID.
  const RunRecord fast = runPreset("ch6-run1", {}, {}, opt);
  const RunRecord slow = runPreset("ch6-slow-pid", {}, runs / "ch6-slow-pid", opt);
  const RunRecord bounded = runPreset("ch6-slow-pid-bounded", {}, runs / "ch6-slow-pid-bounded", opt);
  md += "### T8: slow PID (R6.3 c)\n\n| | thesis | seahold |\n|---|---|---|\n";
  const double window = fast.settle_window, dwell = fast.settle_dwell;
  md += fmt::format("| settling of X, fast PID | 75 s | {} |\n", seconds(axisSettling(fast, 0, window, dwell)));
  md += fmt::format("| settling of X, slow PID | 160 s | {} |\n", seconds(axisSettling(slow, 0, window, dwell)));
  md += fmt::format("| largest excursion fast / slow | - | {:.3f} / {:.3f} m |\n", fast.outcome.max_excursion_m,
                    slow.outcome.max_excursion_m);
  md += fmt::format("| slow PID on a 512 x 512 image | two features leave the view | {}: {} |\n\n",
                    sim::toString(bounded.outcome.status), bounded.outcome.stop_reason);
  md += fmt::format("Fewest target points in view with the slow PID on a 512 x 512 image: {} of 5 "
                    "(![trajectories](runs/ch6-slow-pid-bounded/figures/feature_trajectories.png)).\n\n",
                    bounded.outcome.min_features);

  // (d) target slope, exact points then with image quantisation (A6).
  md += "### T9: target orientation (R6.3 d)\n\n";
  md += "| slope | exact points: status, residual x, y, z | points rounded to whole pixels: status, residual x, y, z |\n|---|---|---|\n";
  std::map<int, sim::Outcome> quantised;
  for (int slope : {30, 45, 60, 75, 80, 85}) {
    std::vector<std::string> sets{fmt::format("target.slope_deg={}", slope)};
    const RunRecord exact = runPreset("ch6-run1", sets, slope <= 80 ? runs / fmt::format("ch6-slope-{}", slope) : fs::path(), opt);
    sets.push_back("noise.quantise_px=true");
    const RunRecord quant = runPreset("ch6-run1", sets, {}, opt);
    auto cell = [](const sim::Outcome& o) {
      if (o.status == sim::Status::Held)
        return fmt::format("held, {}, {}, {}", mm(o.final_position_error_m, 0), mm(o.final_position_error_m, 1),
                           mm(o.final_position_error_m, 2));
      return fmt::format("{} ({})", sim::toString(o.status), o.stop_reason);
    };
    md += fmt::format("| {} deg | {} | {} |\n", slope, cell(exact.outcome), cell(quant.outcome));
    quantised[slope] = quant.outcome;
  }
  // The noise at which the slope limit appears (A6): a ladder of tracking noise on exact points.
  md += "\nNoise at which each steep slope stops being held (exact points plus `noise.sigma_pix`, seed fixed):\n\n";
  const std::array<double, 6> ladder{0.0, 0.1, 0.25, 0.5, 1.0, 2.0};
  md += "| slope | status at sigma = 0 / 0.1 / 0.25 / 0.5 / 1 / 2 px | smallest sigma not held |\n|---|---|---|\n";
  for (int slope : {75, 80, 85}) {
    std::string statuses, first = "none up to 2 px";
    bool found = false;
    for (double sigma : ladder) {
      const RunRecord r = runPreset(
          "ch6-run1", {fmt::format("target.slope_deg={}", slope), fmt::format("noise.sigma_pix={}", sigma)}, {}, opt);
      statuses += (statuses.empty() ? "" : " / ") + sim::toString(r.outcome.status);
      if (!found && r.outcome.status != sim::Status::Held) {
        first = fmt::format("{:g} px ({})", sigma, sim::toString(r.outcome.status));
        found = true;
      }
    }
    md += fmt::format("| {} deg | {} | {} |\n", slope, statuses, first);
  }
  // Is 80 deg special? The same quantised run at every whole degree from 76 to 86.
  std::string lost_slopes, kept_slopes;
  for (int slope = 76; slope <= 86; ++slope) {
    const RunRecord q = runPreset("ch6-run1", {fmt::format("target.slope_deg={}", slope), "noise.quantise_px=true"},
                                  {}, opt);
    std::string& list = q.outcome.status == sim::Status::Lost ? lost_slopes : kept_slopes;
    list += fmt::format("{}{} ({})", list.empty() ? "" : ", ", slope,
                        q.outcome.status == sim::Status::Lost ? fmt::format("t = {:.1f} s", q.outcome.sim_time_s)
                                                              : std::string(sim::toString(q.outcome.status)));
  }
  md += fmt::format(
      "\nRounded to whole pixels, 80 deg is {} ({}) while 85 deg is {}. 80 deg is not a special geometry: over "
      "every whole degree from 76 to 86 the quantised run is lost at {} and runs to its end at {}. Every loss is the "
      "same event: the plane is nearly edge-on, the rounding tilts the estimated normal until no decomposition keeps "
      "every point in front of both cameras, and A11 refuses them all; whether a given slope meets it depends on "
      "where the rounding falls along its trajectory, so from about 80 deg on, lost and kept slopes interleave.\n",
      sim::toString(quantised[80].status), quantised[80].stop_reason, sim::toString(quantised[85].status),
      lost_slopes.empty() ? "none" : lost_slopes, kept_slopes.empty() ? "none" : kept_slopes);
  md += "\n![slopes](figures/ch6_slopes.png)\n";
  md += "\nThesis: converges up to 75 deg (2 mm Z error), 6.5 cm X / 4.5 cm Y / 40 cm Z errors at 80 deg, unstable "
        "beyond. A6: with exact points the homography is exact in double precision, so the slope only changes the "
        "conditioning; rounding the image points to whole pixels (a tracker's quantisation) shows where it matters.\n\n";

  // (e) tracking noise.
  md += "### T10: tracking noise (R6.3 e)\n\n";
  {
    const io::Scenario n5 = io::loadScenario({.preset = "ch6-noise-5px", .sets = opt.quick ? std::vector<std::string>{"duration=200"} : std::vector<std::string>{}});
    md += fmt::format("Current ({:.1f}, {:.1f}, {:.1f}) m/s, {:.0f} periods, statistics from period 500 on.\n\n",
                      n5.current_W.x(), n5.current_W.y(), n5.current_W.z(), n5.duration / n5.control.Ts);
  }
  md += "| sigma (px) | status | mean x, y, z (mm) | s.d. x, y, z (mm) | mean / max distance (m) | heading mean +- s.d. (deg) | samples with abs(heading) > 1 deg |\n";
  md += "|---|---|---|---|---|---|---|\n";
  std::vector<std::string> bound_met, bound_missed;  // noise levels where |heading| stays within 1 deg, or not
  double beyond_first = 0, beyond_last = 0;
  for (int px = 0; px <= 8; ++px) {
    const RunRecord r = runPreset("ch6-noise-5px", {fmt::format("noise.sigma_pix={}", px)},
                                  px == 5 ? runs / "ch6-noise-5px" : fs::path(), opt);
    const Deviation d = deviation(r.traj, 500);
    md += fmt::format("| {} | {} | {:+.1f}, {:+.1f}, {:+.1f} | {:.1f}, {:.1f}, {:.1f} | {:.3f} / {:.3f} | {:+.2f} +- {:.2f} | {:.1f} % |\n",
                      px, sim::toString(r.outcome.status), d.mean.x() * 1e3, d.mean.y() * 1e3, d.mean.z() * 1e3,
                      d.sd.x() * 1e3, d.sd.y() * 1e3, d.sd.z() * 1e3, d.mean_radius, d.max_radius, d.yaw_mean_deg,
                      d.yaw_sd_deg, d.beyond_1deg * 100);
    (d.beyond_1deg == 0 ? bound_met : bound_missed).push_back(std::to_string(px));
    (px == 0 ? beyond_first : beyond_last) = d.beyond_1deg;
  }
  md += "\nThesis: within a 50 cm radius at 5 px, heading within +-1 deg. ";
  if (bound_met.empty())
    md += fmt::format("The +-1 deg heading bound is not met at any noise level: {:.1f} % of the samples lie beyond it "
                      "without noise, {:.1f} % at 8 px (last column).\n\n",
                      beyond_first * 100, beyond_last * 100);
  else
    md += fmt::format("The +-1 deg heading bound holds for every sample at sigma = {} px{} (last column).\n\n",
                      fmt::join(bound_met, ", "),
                      bound_missed.empty() ? "" : fmt::format(" and is exceeded at {} px", fmt::join(bound_missed, ", ")));

  io::writeFileAtomically(opt.out_dir / "reproduction-ch6.md", md);
  return {md, brief};
}

}  // namespace seahold::experiments
