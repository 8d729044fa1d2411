// Chapter 5, T2 (5.3.2, fig. 5.8): features kept vs time as the camera goes back and forth at
// 1..10 cm/s, and the interframe displacement that brings; one and (full mode) three pyramid levels.
#include <algorithm>
#include <array>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "seahold/experiments/ch5/ch5_studies.hpp"
#include "seahold/io/csv_writer.hpp"

namespace seahold::experiments::ch5 {

namespace {

/// The runs of one speed and pyramid depth, over the directions.
struct SpeedSummary {
    double held_mean = 0, held_min = 1e9, disp = 0, expected = 0, lost_tracking = 0;
    int to_end = 0, runs = 0;
  };

/// Keyed by (levels, speed in cm/s).
std::map<std::pair<int, double>, SpeedSummary> speedSummaries(const std::vector<Ch5MotionRun>& motion) {
  std::map<std::pair<int, double>, SpeedSummary> by_speed;
  for (const auto& r : motion) {
    auto& s = by_speed[{r.levels, 1e2 * r.speed_m_s}];
    s.held_mean += r.held_s;
    s.held_min = std::min(s.held_min, r.held_s);
    s.disp += r.measured_displacement_px;
    s.expected = r.expected_displacement_px;
    s.lost_tracking += r.lost_tracking;
    s.to_end += r.held_to_end ? 1 : 0;
    ++s.runs;
  }
  for (auto& [key, s] : by_speed) {
    s.held_mean /= s.runs;
    s.disp /= s.runs;
    s.lost_tracking /= s.runs;
  }
  return by_speed;
}

}  // namespace

InterframeStudy runInterframe(const Context& ctx, Ch5Report& report) {
  const Ch5Options& options = ctx.options;
  const bool quick = ctx.quick;
  const fs::path& csv_dir = ctx.csv_dir;
  const scene::Renderer& gravel = ctx.gravel;
  const camera::Intrinsics& K = ctx.gravel_options.camera;
  const double Z = ctx.gravel_options.seabed.distance_m;
  const std::vector<int> levels_set = quick ? std::vector<int>{1} : std::vector<int>{1, 3};
  // 1..5 cm/s as the thesis; 6, 8 and 10 cm/s beyond it, to find where this tracker's limit lies.
  const std::vector<double> speeds_cm = quick ? std::vector<double>{1, 5, 10} : std::vector<double>{1, 2, 3, 4, 5, 6, 8, 10};
  const std::vector<double> angles_deg = quick ? std::vector<double>{45} : std::vector<double>{30, 45, 60, 135};
  const int motion_frames = quick ? 100 : 300;
  std::vector<double> track3_s;
  io::CsvWriter csv(csv_dir / "interframe.csv", {"levels", "speed_cm_s", "angle_deg", "frame", "t_s", "n_tracked"});
  std::vector<tracking::TrackerOptions> trackers;
  for (int levels : levels_set) trackers.push_back(thesisTracker(13, levels));
  for (double v_cm : speeds_cm)
    for (double a_deg : angles_deg) {
      const double v = 1e-2 * v_cm;
      const auto traj = trajectory(0.0, 0.0, v, a_deg * kDeg, motion_frames);
      const auto sequences = runSequences(gravel, trackers, traj,
                                          noiseSeed(options.seed, fmt::format("ch5/t2/{}/{}", v_cm, a_deg)),
                                          kStopBelow);
      for (std::size_t j = 0; j < levels_set.size(); ++j) {
        const int levels = levels_set[j];
        const Sequence& s = sequences[j];
        Ch5MotionRun r;
        r.levels = levels;
        r.speed_m_s = v;
        r.angle_rad = a_deg * kDeg;
        r.expected_displacement_px = v / kFrameRateHz * K.alpha_x / Z;
        r.measured_displacement_px = s.samples > 0 ? s.sum_norm / static_cast<double>(s.samples) : 0.0;
        r.frames = static_cast<int>(s.n_tracked.size());
        int last_held = -1;
        for (int k = 0; k < r.frames; ++k)
          if (s.n_tracked[static_cast<std::size_t>(k)] >= kStopBelow) last_held = k;
        r.held_s = last_held < 0 ? 0.0 : traj.timeAt(last_held);
        r.held_to_end = r.frames == motion_frames && s.n_tracked.back() >= kStopBelow;
        r.n_final = s.n_tracked.back();
        r.lost_left_image = s.lost_left_image;
        r.lost_tracking = s.lost_tracking;
        report.motion.push_back(r);
        if (levels == 3) track3_s.insert(track3_s.end(), s.track_s.begin(), s.track_s.end());
        for (int k = 0; k < r.frames; ++k)
          csv.row(std::array<double, 6>{double(levels), v_cm, a_deg, double(k), traj.timeAt(k),
                                        double(s.n_tracked[static_cast<std::size_t>(k)])});
      }
    }
  csv.close();
  io::CsvWriter sum(csv_dir / "interframe_summary.csv",
                    {"levels", "speed_cm_s", "angle_deg", "expected_displacement_px", "measured_displacement_px",
                     "frames", "held_s", "held_to_end", "n_final", "lost_left_image", "lost_tracking"});
  for (const auto& r : report.motion)
    sum.row(std::array<double, 11>{double(r.levels), 1e2 * r.speed_m_s, r.angle_rad / kDeg,
                                   r.expected_displacement_px, r.measured_displacement_px, double(r.frames),
                                   r.held_s, r.held_to_end ? 1.0 : 0.0, double(r.n_final),
                                   double(r.lost_left_image), double(r.lost_tracking)});
  sum.close();
  return {levels_set, speeds_cm, angles_deg, motion_frames, std::move(track3_s)};
}

std::string interframeSection(const Context& ctx, const InterframeStudy& study, const Ch5Report& report) {
  const camera::Intrinsics& K = ctx.gravel_options.camera;
  const double Z = ctx.gravel_options.seabed.distance_m;
  const auto& levels_set = study.levels_set;
  const auto& speeds_cm = study.speeds_cm;
  const auto& angles_deg = study.angles_deg;
  const int motion_frames = study.frames;
  std::string md;
  md += "### Interframe displacement (5.3.2, fig. 5.8, T2)\n\n";
  md += fmt::format(
      "The camera goes back and forth {:g} cm at each speed along {} deg; a run stops when fewer than {} "
      "features are left, or after {} frames ({:g} s). Expected displacement d = v / {:g} Hz x {:g} px / {:g} m; "
      "measured: mean |p_k - p_(k-1)| of the tracked features. Held: time of the last frame with at least {} "
      "features, mean (min) over the directions; runs that held to the end out of those made.\n\n",
      1e2 * kAmplitudeM, fmt::join(angles_deg, ", "), kStopBelow, motion_frames, motion_frames / kFrameRateHz,
      kFrameRateHz, K.alpha_x, Z, kStopBelow);
  md += "| speed (cm/s) | d expected (px) | d measured (px) | thesis (fig. 5.8) |";
  for (int levels : levels_set)
    md += fmt::format(" held, {0} level{1} (s) | to the end, {0} level{1} | lost to tracking, {0} level{1} |", levels,
                      levels > 1 ? "s" : "");
  md += "\n|---|---|---|---|";
  for (std::size_t i = 0; i < levels_set.size(); ++i) md += "---|---|---|";
  md += "\n";
  auto by_speed = speedSummaries(report.motion);
  for (double v_cm : speeds_cm) {
    const auto& s1 = by_speed[{1, v_cm}];
    const char* thesis = v_cm <= 3.0 ? "held (d < 4 px; best at 3 cm/s)" : v_cm <= 5.0 ? "marked drop" : "not studied";
    md += fmt::format("| {:g} | {} | {} | {} |", v_cm, num(s1.expected, 1), num(s1.disp, 2), thesis);
    for (int levels : levels_set) {
      const auto& s = by_speed[{levels, v_cm}];
      md += fmt::format(" {} ({}) | {}/{} | {} |", num(s.held_mean, 1), num(s.held_min, 1), s.to_end, s.runs,
                        num(s.lost_tracking, 1));
    }
    md += "\n";
  }
  // The largest displacement up to which every run kept 4 features to the end, the smallest at which one did not.
  const auto limits = [&](int levels) {
    double held_up_to = 0.0, fail_from = -1.0;
    for (double v_cm : speeds_cm) {
      const auto& s = by_speed[{levels, v_cm}];
      if (fail_from > 0.0) break;
      if (s.to_end == s.runs) held_up_to = s.expected;
      else fail_from = s.expected;
    }
    return std::pair{held_up_to, fail_from};
  };
  const auto [held1, fail1] = limits(1);
  md += "\nLost to tracking: mean number of features per run lost for any reason but leaving the image (the thesis "
        "left those out too). ";
  md += fail1 > 0.0
            ? fmt::format("With one level, every run kept {} features to the end up to d = {} px, and runs failed "
                          "from d = {} px; the thesis's limit was about 4 px (3 cm/s, fig. 5.8). ",
                          kStopBelow, num(held1, 1), num(fail1, 1))
            : fmt::format("With one level, every run kept {} features to the end up to the fastest speed studied "
                          "(d = {} px): the thesis's limit of about 4 px (fig. 5.8) is not reproduced. ",
                          kStopBelow, num(held1, 1));
  md += "Features are still lost to tracking more often as the speed rises, the trend of fig. 5.8, but at larger "
        "displacements than in the tank. A translational tracker converges while the displacement lies within the "
        "basin of its window's texture; the rendered gravel (pebbles of median 8 mm, about 6 px, shaded smoothly) "
        "likely makes that basin wide, and the tank's frames also carried dust, vibration of the camera on its "
        "pole, interlaced analogue video and grabber jitter, none of which the renderer models, so a higher limit "
        "than the tank's is to be expected.";
  if (levels_set.size() > 1) {
    const auto [held3, fail3] = limits(3);
    md += fail3 > 0.0 ? fmt::format(" With 3 pyramid levels (not in the thesis) runs held up to d = {} px and failed "
                                    "from d = {} px.",
                                    num(held3, 1), num(fail3, 1))
                      : fmt::format(" With 3 pyramid levels (not in the thesis) every run held to the end up to "
                                    "d = {} px.",
                                    num(held3, 1));
  }
  md += "\n\n";
  md += "![features kept vs time](figures/ch5_features_vs_time.png)\n\n";
  return md;
}

std::string interframeBrief(const InterframeStudy& study, const Ch5Report& report) {
  auto by_speed = speedSummaries(report.motion);
  std::string brief;
  for (double v_cm : study.speeds_cm) {
    const auto& s = by_speed[{1, v_cm}];
    brief += fmt::format("ch5 T2 {:g} cm/s (d {} px): held {} s, {}/{} runs to the end\n", v_cm,
                         num(s.expected, 1), num(s.held_mean, 1), s.to_end, s.runs);
  }
  return brief;
}

}  // namespace seahold::experiments::ch5
