#include "seahold/experiments/ch7.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "seahold/io/atomic_file.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/vehicle/surge_sway_model.hpp"
#include "seahold/sim/run.hpp"

namespace seahold::experiments {

namespace fs = std::filesystem;

namespace {

struct Ch7Run {
  std::string preset;
  const char* thesis;  ///< the thesis's figure for this run
  sim::Outcome outcome;
  sim::Trajectory traj;
  std::vector<std::string> sets;  ///< overrides of the preset
  std::string label;              ///< the run folder and table name (the preset's when empty)
};

/// Time after which |axis k - start| stays below 1 cm (the thesis's settling of fig. 7.1) for at
/// least the settle dwell (A4).
std::optional<double> settlingToStart(const sim::Trajectory& tr, int k, double dwell) {
  if (tr.t.empty()) return std::nullopt;
  return sim::settlingTime(tr, tr.position.front(), 0.01, k, dwell);
}

std::string seconds(const std::optional<double>& s) { return s ? fmt::format("{:.0f} s", *s) : "never"; }

/// (t, n) at each change of the n_features column of a run folder's timeseries.csv.
std::vector<std::pair<double, int>> featureLosses(const fs::path& folder) {
  std::vector<std::pair<double, int>> out;
  std::ifstream in(folder / "timeseries.csv");
  std::string line;
  if (!std::getline(in, line)) return out;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  const auto header = split(line);
  const auto col = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  const std::size_t it = col("t_s"), in_ = col("n_features");
  if (it >= header.size() || in_ >= header.size()) return out;
  while (std::getline(in, line)) {
    const auto c = split(line);
    if (c.size() <= std::max(it, in_)) continue;
    const int n = std::stoi(c[in_]);
    if (out.empty() || out.back().second != n) out.emplace_back(std::stod(c[it]), n);
  }
  return out;
}

/// One run of the T12 study: the visual run's preset, with images or with ideal points.
struct LongRun {
  int vs = 1;
  bool points = false;
  double duration = 0;
  sim::Outcome outcome;
  sim::Trajectory traj;
};

}  // namespace

Ch7Report reproduceCh7(const Ch7Options& opt) {
  std::vector<Ch7Run> runs = {
      {"ch7-gt-pid", "settling (error < 1 cm) 80 s surge, 95 s sway (fig. 7.1)", {}, {}, {}, {}},
      {"ch7-gt-pid-unsaturated", "(A5: the thesis's fig. 7.1 needs more sway thrust than a3 = 250 N)", {}, {}, {}, {}},
      {"ch7-vs-1", "steady-state errors 5 mm X, 2.5 mm Y", {}, {}, {}, {}},
      {"ch7-vs-2", "1.0 cm X, 0.4 cm Y", {}, {}, {}, {}},
      {"ch7-vs-3", "about 5 cm in Y", {}, {}, {}, {}},
      {"ch7-vs-4", "3.5 cm X, 2.2 cm Y", {}, {}, {}, {}},
      {"ch7-vs-4", "3.5 cm X, 2.2 cm Y", {}, {}, {"tracker.levels=3"}, "ch7-vs-4-pyramid"},
      {"ch7-fail", "features leave the view; servoing stops at t = 146.8 s (fewer than 4)", {}, {}, {}, {}},
  };
  tbb::task_arena arena(opt.jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
      if (runs[i].label.empty()) runs[i].label = runs[i].preset;
      io::ScenarioRequest req{.preset = runs[i].preset, .sets = runs[i].sets};
      if (opt.quick) req.sets.insert(req.sets.end(), {"duration=60", "settle_window=30"});
      const io::Scenario sc = io::loadScenario(req);
      const fs::path folder = opt.out_dir / "runs" / runs[i].label;
      fs::create_directories(folder);
      runs[i].outcome = sim::runScenario(sc, {.out_dir = folder, .stop = opt.stop, .trajectory_out = &runs[i].traj});
    });
  });

  std::string md = "## Chapter 7: 2-D visual servoing on the emulated rig\n\n";
  const io::Scenario vs1 = io::loadScenario({.preset = "ch7-vs-1"});
  md += fmt::format("Command: `seahold reproduce ch7 --out docs`. Surge/sway model of table 7.1 (R1.4); the visual runs "
                    "close the loop through rendered 512 x 512 images of gravel {:.1f} m below the camera, the tracker "
                    "({} features, {} x {}, {} level(s), X84 {}), ",
                    vs1.seabed.distance, vs1.tracker.features, vs1.tracker.window, vs1.tracker.window,
                    vs1.tracker.levels, vs1.tracker.x84 ? "on" : "off");
  md += "a RANSAC homography for Z_g = Z_g* det H (7.7), the centre-of-gravity law "
        "(7.6) with the restoring sign (A10), one period of delay, and the rig of chapter 3 carrying the camera. "
        "Errors are the mean over the final window, minus the start; settling counts only if the error then stays "
        "under 1 cm for the settle dwell (A4); a lost run has neither (`-`).\n\n";
  md += "| run | current (m/s) | thesis | status | settling x / y (error < 1 cm) | steady-state error x, y | "
        "limit cycle | fewest features | stop reason |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string brief;
  for (const auto& r : runs) {
    const io::Scenario sc = io::loadScenario({.preset = r.preset});
    const auto& o = r.outcome;
    // A lost, diverged or interrupted run has neither a settling time nor a steady-state error.
    std::string settling = "-", error = "-";
    if (const auto& e = o.final_position_error_m) {
      settling = seconds(settlingToStart(r.traj, 0, sc.settle_dwell)) + " / " +
                 seconds(settlingToStart(r.traj, 1, sc.settle_dwell));
      error = fmt::format("{:+.1f} mm, {:+.1f} mm", e->x() * 1e3, e->y() * 1e3);
    }
    md += fmt::format("| {} | ({:.1f}, {:.1f}) | {} | {} | {} | {} | {:.1f} mm | {} | {} |\n", r.label,
                      sc.current_W.x(), sc.current_W.y(), r.thesis, sim::toString(o.status), settling, error,
                      o.limit_cycle_m * 1e3, o.min_features, o.stop_reason);
    brief += fmt::format("{}: {}\n", r.label, sim::toString(o.status));
  }
  // T12: the visual runs' residual against time, with images and with ideal points at the seabed's depth.
  const double long_s = opt.quick ? 600.0 : 1500.0;
  std::vector<LongRun> study;
  for (int vs = 1; vs <= 3; ++vs)
    for (bool points : {false, true})
      for (double d : {300.0, long_s}) study.push_back({.vs = vs, .points = points, .duration = d});
  // Ideal points 1.1 m below the camera (the gravel's depth), inside the image for the runs' offsets.
  const std::string seabed_points =
      "target.points=[[0.1,0.1,1.1],[0.1,-0.1,1.1],[-0.1,-0.1,1.1],[-0.1,0.1,1.1],[0.05,0.02,1.1]]";
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, study.size(), [&](std::size_t i) {
      LongRun& l = study[i];
      io::ScenarioRequest req{.preset = fmt::format("ch7-vs-{}", l.vs), .sets = {fmt::format("duration={}", l.duration)}};
      if (l.points) req.sets.insert(req.sets.end(), {"sensor=points", seabed_points});
      l.outcome = sim::runScenario(io::loadScenario(req), {.stop = opt.stop, .trajectory_out = &l.traj});
    });
  });
  auto sway = [](const LongRun& l) {
    return l.outcome.final_position_error_m ? fmt::format("{:+.1f} mm", l.outcome.final_position_error_m->y() * 1e3)
                                            : std::string(sim::toString(l.outcome.status));
  };
  const Vec6 Kp = io::loadScenario({.preset = "ch7-vs-1"}).control.Kp;
  const Vec6 Ki = io::loadScenario({.preset = "ch7-vs-1"}).control.Ki;
  md += fmt::format("\n### T12: the visual runs' sway residual against run length\n\n"
                    "Sway residual (mean over the final 100 s, minus the start) of each run ended at 300 s and at "
                    "{:.0f} s, with the rendered images and tracker and with ideal points 1.1 m below (the gravel's "
                    "depth, `sensor: points`; the 2d-cog law takes the points' homography as it takes the tracker's); "
                    "last column: when the ideal-point run's sway comes within 1 mm of the start for the dwell.\n\n",
                    long_s);
  md += fmt::format("| run | images, 300 s | images, {0:.0f} s | ideal points, 300 s | ideal points, {0:.0f} s | "
                    "points: sway within 1 mm from |\n|---|---|---|---|---|---|\n",
                    long_s);
  const double dwell = io::loadScenario({.preset = "ch7-vs-1"}).settle_dwell;
  double worst_gap = 0, worst_long = 0;
  std::string not_held;
  for (int vs = 1; vs <= 3; ++vs) {
    const LongRun* r[4];
    for (const auto& l : study)
      if (l.vs == vs) r[(l.points ? 2 : 0) + (l.duration == 300.0 ? 0 : 1)] = &l;
    const auto& pl = *r[3];
    const auto within = pl.traj.t.empty() ? std::nullopt
                                          : sim::settlingTime(pl.traj, pl.traj.position.front(), 0.001, 1, dwell);
    md += fmt::format("| ch7-vs-{} | {} | {} | {} | {} | {} |\n", vs, sway(*r[0]), sway(*r[1]), sway(*r[2]),
                      sway(*r[3]), seconds(within));
    if (r[0]->outcome.final_position_error_m && r[2]->outcome.final_position_error_m)
      worst_gap = std::max(worst_gap, std::abs(r[0]->outcome.final_position_error_m->y() -
                                               r[2]->outcome.final_position_error_m->y()));
    for (int k : {1, 3})
      if (r[k]->outcome.final_position_error_m)
        worst_long = std::max(worst_long, std::abs(r[k]->outcome.final_position_error_m->y()));
      else
        not_held += fmt::format("; the {}-s ch7-vs-{} run with {} is {} ({})", long_s, vs, k == 1 ? "images" : "points",
                                sim::toString(r[k]->outcome.status), r[k]->outcome.stop_reason);
  }
  md += fmt::format(
      "\nThe residuals are an unconverged sway integral, not the tracker: at 300 s the ideal points leave the same "
      "sway residual as the images (within {:.1f} mm), and both fall to at most {:.1f} mm by {:.0f} s{}. With Kp_y = "
      "{:.1f} and Ki_y = {:.2f} the integral's time constant is about Kp_y / Ki_y = {:.0f} s, so a 300 s run "
      "ends before it has removed the current's offset.\n\n",
      worst_gap * 1e3, worst_long * 1e3, long_s, not_held, Kp[1], Ki[1], Kp[1] / Ki[1]);

  // T13: when the failure case lost its features (timeseries.csv).
  const auto fail = std::find_if(runs.begin(), runs.end(), [](const Ch7Run& r) { return r.preset == "ch7-fail"; });
  const auto losses = featureLosses(opt.out_dir / "runs" / fail->label);
  std::string lost_at;
  for (std::size_t i = 1; i < losses.size(); ++i)
    lost_at += fmt::format("{}{} at {:.1f} s", i > 1 ? ", " : "", losses[i].second, losses[i].first);
  md += fmt::format("T13, features in view in `ch7-fail` after each loss: {} ({}).\n\n",
                    lost_at.empty() ? "none lost" : lost_at, fail->outcome.stop_reason);

  // T11 from the reduced model and the ground-truth PID's preset; the rest from the runs above.
  const io::Scenario gt = io::loadScenario({.preset = "ch7-gt-pid"});
  const auto model = io::loadVehicleFile(gt.vehicle_file);
  const auto* ss = dynamic_cast<const vehicle::SurgeSwayModel*>(model.get());
  const auto find = [&](const char* label) {
    return std::find_if(runs.begin(), runs.end(), [&](const Ch7Run& r) { return r.label == label; });
  };
  if (ss) {
    const auto& pm = ss->params();
    const double vc = std::abs(gt.current_W.y());
    const double drag = -pm.B22 * vc * (vc + pm.D_v);
    md += fmt::format(
        "T11: with saturated thrusters the ground-truth PID cannot hold ({:.1f}, {:.1f}) m/s: the sway drag "
        "{:.0f} x {:.1f} x {:.1f} = {:.0f} N {} a3 = {:.0f} N of thrust (A5), and the run is {}; without "
        "saturation the run is {} (table above), and its integral poles are slow (A15), so it settles to 1 cm more "
        "slowly than the thesis's 80 / 95 s. ",
        gt.current_W.x(), gt.current_W.y(), -pm.B22, vc, vc + pm.D_v, drag, drag > pm.a3 ? "exceeds" : "is within",
        pm.a3, sim::toString(find("ch7-gt-pid")->outcome.status),
        sim::toString(find("ch7-gt-pid-unsaturated")->outcome.status));
  }
  const auto& v4 = find("ch7-vs-4")->outcome;
  const auto& v4p = find("ch7-vs-4-pyramid")->outcome;
  const io::Scenario s4 = io::loadScenario({.preset = "ch7-vs-4"});
  md += fmt::format(
      "T12: the visual runs' residuals are the sway integral still converging (table above). Under ({:.1f}, "
      "{:.1f}) m/s, `ch7-vs-4` with the one-level tracker is {} ({}); the same run with a 3-level pyramid (R4.5, "
      "`ch7-vs-4-pyramid`) is {}. T13: `ch7-fail` holds the sway on proportional action alone at half the visual "
      "runs' gain, too weak for the current: the vehicle is carried sideways, the features leave by the image edge "
      "one after another, and the servo stops cleanly when fewer than 4 remain ({}). Its time follows from this "
      "configuration's drift, not from anything the thesis gives, so it differs from 146.8 s.\n\n",
      s4.current_W.x(), s4.current_W.y(), sim::toString(v4.status), v4.stop_reason, sim::toString(v4p.status),
      fail->outcome.stop_reason);
  md += "Figures (as figs. 7.3-7.9): ";
  for (const auto& r : runs)
    md += fmt::format("[{0}](runs/{0}/figures/position_error.png) ", r.label);
  md += "\n\n![ch7-vs-1 position](runs/ch7-vs-1/figures/position_error.png)\n"
        "![ch7-vs-1 features](runs/ch7-vs-1/figures/feature_trajectories.png)\n"
        "![ch7-fail features](runs/ch7-fail/figures/feature_trajectories.png)\n\n";
  io::writeFileAtomically(opt.out_dir / "reproduction-ch7.md", md);
  return {md, brief};
}

}  // namespace seahold::experiments
