// Chapter 5, T3 (5.3.3, figs. 5.9-5.12): the window size, 9 x 9 to 25 x 25, at 0.3 and 0.5 cm/s;
// features kept, the integral (5.8) and the RMS error against the rendered truth.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "seahold/experiments/ch5/ch5_studies.hpp"
#include "seahold/io/csv_writer.hpp"

namespace seahold::experiments::ch5 {

WindowSizeStudy runWindowSize(const Context& ctx, Ch5Report& report) {
  const Ch5Options& options = ctx.options;
  const bool quick = ctx.quick;
  const fs::path& csv_dir = ctx.csv_dir;
  const scene::Renderer& gravel = ctx.gravel;
  const std::vector<int> windows = {9, 13, 17, 21, 25};
  const std::vector<double> slow_cm = {0.3, 0.5};
  const int window_frames = quick ? 50 : 200;
  const int window_repeats = quick ? 1 : 3;  // noise streams, for the spread of the RMS error
  io::CsvWriter csv(csv_dir / "window_size.csv",
                    {"speed_cm_s", "window_px", "frame", "t_s", "n_tracked", "rms_error_px"});
  for (double v_cm : slow_cm) {
    const std::size_t first = report.windows.size();
    std::vector<tracking::TrackerOptions> trackers;
    for (int w : windows) trackers.push_back(thesisTracker(w, 1));
    const auto traj = trajectory(0.0, 0.0, 1e-2 * v_cm, 45.0 * kDeg, window_frames);
    for (int rep = 0; rep < window_repeats; ++rep) {
      const auto sequences = runSequences(gravel, trackers, traj,
                                          noiseSeed(options.seed, fmt::format("ch5/t3/{}/{}", v_cm, rep)), kStopBelow);
      for (std::size_t j = 0; j < windows.size(); ++j) {
        const Sequence& s = sequences[j];
        const double rms = s.error_samples > 0 ? std::sqrt(s.sum_e2 / static_cast<double>(s.error_samples)) : 0.0;
        if (rep > 0) {
          Ch5WindowRun& r = report.windows[first + j];
          r.rms_error_px += rms / window_repeats;
          r.rms_error_min_px = std::min(r.rms_error_min_px, rms);
          r.rms_error_max_px = std::max(r.rms_error_max_px, rms);
          continue;
        }
        // Counts, (5.8) and the per-frame record from the first noise stream.
        const int w = windows[j];
        Ch5WindowRun r;
        r.window = w;
        r.speed_m_s = 1e-2 * v_cm;
        r.repeats = window_repeats;
        r.n_final = s.n_tracked.back();
        for (std::size_t k = 1; k < s.n_tracked.size(); ++k) r.integral += s.n_tracked[k];  // (5.8), k >= 1
        r.rms_error_px = rms / window_repeats;
        r.rms_error_min_px = r.rms_error_max_px = rms;
        r.final_rms_error_px = s.rms_error_px.back();
        r.lost_left_image = s.lost_left_image;
        r.lost_tracking = s.lost_tracking;
        report.windows.push_back(r);
        for (std::size_t k = 0; k < s.n_tracked.size(); ++k)
          csv.row(std::array<double, 6>{v_cm, double(w), double(k), traj.timeAt(static_cast<int>(k)),
                                        double(s.n_tracked[k]), s.rms_error_px[k]});
      }
    }
    double M = 0.0;
    for (std::size_t i = first; i < report.windows.size(); ++i) M = std::max(M, report.windows[i].integral);
    for (std::size_t i = first; i < report.windows.size(); ++i)
      report.windows[i].integral_normalised = M > 0.0 ? report.windows[i].integral / M : 0.0;
  }
  csv.close();
  io::CsvWriter sum(csv_dir / "window_size_summary.csv",
                    {"speed_cm_s", "window_px", "n_final", "lost_left_image", "lost_tracking", "integral_normalised",
                     "final_rms_error_px", "repeats", "rms_error_px", "rms_error_min_px", "rms_error_max_px"});
  for (const auto& r : report.windows)
    sum.row(std::array<double, 11>{1e2 * r.speed_m_s, double(r.window), double(r.n_final),
                                   double(r.lost_left_image), double(r.lost_tracking), r.integral_normalised,
                                   r.final_rms_error_px, double(r.repeats), r.rms_error_px, r.rms_error_min_px,
                                   r.rms_error_max_px});
  sum.close();
  return {windows, slow_cm, window_frames, window_repeats};
}

std::string windowSizeSection(const WindowSizeStudy& study, const Ch5Report& report) {
  const auto& windows = study.windows;
  const auto& slow_cm = study.speeds_cm;
  const int window_frames = study.frames;
  const int window_repeats = study.repeats;
  std::string md;
  md += "### Window size (5.3.3, figs. 5.9-5.12, T3)\n\n";
  md += fmt::format(
      "Back and forth along 45 deg at 0.3 and 0.5 cm/s, {} frames ({:g} s). N: the integral (5.8) at the last "
      "frame, normalised by the largest of the five windows; RMS error: tracked position against the truth "
      "(the first-frame seabed point of each feature projected into each frame) over every tracked feature "
      "and frame{}. The five windows track the same rendered frames.\n\n",
      window_frames, window_frames / kFrameRateHz,
      window_repeats > 1 ? fmt::format(", mean (range) over {} sensor-noise streams; counts and (5.8) from the first",
                                       window_repeats)
                         : std::string());
  md += "| window (px) | kept (left image / tracking), 0.3 cm/s | N (5.8), 0.3 | RMS error 0.3 (px) | "
        "kept (left image / tracking), 0.5 cm/s | N (5.8), 0.5 | RMS error 0.5 (px) |\n|---|---|---|---|---|---|---|\n";
  const auto windowRun = [&](double v_cm, int w) -> const Ch5WindowRun& {
    for (const auto& r : report.windows)
      if (r.window == w && std::abs(1e2 * r.speed_m_s - v_cm) < 1e-9) return r;
    return report.windows.front();
  };
  const auto rmsCell = [](const Ch5WindowRun& r) {
    return r.repeats > 1 ? fmt::format("{} ({}-{})", num(r.rms_error_px, 3), num(r.rms_error_min_px, 3),
                                       num(r.rms_error_max_px, 3))
                         : num(r.rms_error_px, 3);
  };
  int window_tracking_losses = 0, window_losses = 0;
  for (int w : windows) {
    const auto& a = windowRun(0.3, w);
    const auto& b = windowRun(0.5, w);
    window_tracking_losses += a.lost_tracking + b.lost_tracking;
    window_losses += a.lost_tracking + b.lost_tracking + a.lost_left_image + b.lost_left_image;
    md += fmt::format("| {0} x {0} | {1} ({2} / {3}) | {4} | {5} | {6} ({7} / {8}) | {9} | {10} |\n", w, a.n_final,
                      a.lost_left_image, a.lost_tracking, num(a.integral_normalised, 3), rmsCell(a), b.n_final,
                      b.lost_left_image, b.lost_tracking, num(b.integral_normalised, 3), rmsCell(b));
  }
  md += "\n| speed | thesis best (figs. 5.9-5.12) | ours, best by (5.8) | ours, lowest RMS error |\n|---|---|---|---|\n";
  bool interior_best = true;
  for (double v_cm : slow_cm) {
    std::vector<int> by_error = windows;
    std::sort(by_error.begin(), by_error.end(), [&](int x, int y) {
      return windowRun(v_cm, x).rms_error_px < windowRun(v_cm, y).rms_error_px;
    });
    const int best_e = by_error[0];
    const double e_min = windowRun(v_cm, best_e).rms_error_px;
    double n_max = -1.0;
    for (int w : windows) n_max = std::max(n_max, windowRun(v_cm, w).integral_normalised);
    std::string clear;
    if (window_repeats > 1) {
      const auto& best = windowRun(v_cm, by_error[0]);
      const auto& next = windowRun(v_cm, by_error[1]);
      clear = best.rms_error_max_px < next.rms_error_min_px
                  ? fmt::format("; its range is clear of the next, {0} x {0}", next.window)
                  : fmt::format("; its range overlaps that of the next, {0} x {0}", next.window);
    }
    std::vector<int> best_n;
    for (int w : windows)
      if (windowRun(v_cm, w).integral_normalised >= n_max - 1e-12) best_n.push_back(w);
    if (best_e == windows.front() || best_e == windows.back()) interior_best = false;
    md += fmt::format("| {:g} cm/s | {} | {} | {} x {} ({} px{}) |\n", v_cm, v_cm < 0.4 ? "21 x 21" : "17 x 17",
                      best_n.size() > 1 ? fmt::format("tie: {}", fmt::join(best_n, ", "))
                                        : fmt::format("{0} x {0}", best_n.front()),
                      best_e, best_e, num(e_min, 3), clear);
  }
  md += fmt::format(
      "\nAt 0.4 and 0.7 px a frame, {} of the {} features lost over the ten runs of the first noise stream were "
      "lost to tracking, the "
      "others left the image, which depends on where each window size selects its features: the count and (5.8) "
      "give a weak ranking, as the thesis itself concluded (the influence of the "
      "window was \"not quantifiable\" from its two experiments, in a tank clouded by dust). The error against "
      "the truth, which the tank could not give, ranks the windows more finely. In these runs it grows with the "
      "distance travelled and falls back as the camera returns (figure), so most of it is a bias that depends on "
      "where a feature is in the image rather than a random walk. {}\n\n",
      window_tracking_losses, window_losses,
      interior_best
          ? "It is smallest for a mid-size window: a small window averages fewer pixels against the sensor noise, "
            "while a large one spans more of the lamp's and the vignetting's brightness gradient, which stays "
            "with the camera as the seabed slides under it and so breaks brightness constancy more (a likely "
            "cause, not isolated here)."
          : "It is smallest at an end of the range studied, so the trade-off the thesis saw does not appear in "
            "this error on the rendered scene.");
  md += "![window size](figures/ch5_window_size.png)\n\n";
  return md;
}

}  // namespace seahold::experiments::ch5
