#include "seahold/experiments/ch7.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "seahold/io/atomic_file.hpp"
#include "seahold/io/scenario.hpp"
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
  md += "Command: `seahold reproduce ch7 --out docs`. Surge/sway model of table 7.1 (R1.4); the visual runs close "
        "the loop through rendered 512 x 512 images of gravel 1.1 m below the camera, the tracker (20 features, "
        "13 x 13, one level, X84 on), a RANSAC homography for Z_g = Z_g* det H (7.7), the centre-of-gravity law "
        "(7.6) with the restoring sign (A10), one period of delay, and the rig of chapter 3 carrying the camera. "
        "Errors are the mean over the last 100 s, minus the start; settling counts only if the error then stays under "
        "1 cm for 30 s (A4); a lost run has neither (`-`).\n\n";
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
  md += "\nT11: with saturated thrusters the ground-truth PID cannot hold (0.2, 0.5) m/s: the sway drag "
        "680 x 0.5 x 1.1 = 374 N exceeds a3 = 250 N of thrust (A5), so the vehicle is carried away; without "
        "saturation it holds, but its integral poles have time constants of about 100 s (surge) and 200 s (sway) "
        "(A15), so it settles to 1 cm more slowly than the thesis's 80 / 95 s. T12: the visual runs hold; their "
        "residuals come from the centre of gravity moving when features are lost and dropped from both sets "
        "(R5.4) and from the tracker's sub-pixel noise. Under (-0.5, -0.1) m/s the vehicle moves about 14 px per frame "
        "in the first seconds, beyond the one-level tracker's reach (T2): it loses its features at once; the same "
        "run with a 3-level pyramid (R4.5, `ch7-vs-4-pyramid`) holds. T13: the failure case uses a bottom textured only in the "
        "outer few centimetres of the image (`seabed.clear_half_width`), so the features start near the sway-wise "
        "edges and leave as the vehicle sways; the servo stops cleanly when fewer than 4 remain, with the time "
        "and the tracker's loss reason. Its time depends on how far the transient carries the vehicle, not on "
        "anything the thesis gives, so it differs from 146.8 s.\n\n";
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
