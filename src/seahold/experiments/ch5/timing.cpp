// Chapter 5, T14: wall-clock time of Tracker::track() per frame (std::chrono::steady_clock), with
// the renderer's for scale.
#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "seahold/experiments/ch5/ch5_studies.hpp"
#include "seahold/io/csv_writer.hpp"

namespace seahold::experiments::ch5 {

void runTiming(const Context& ctx, const std::vector<double>& track_s, const std::vector<double>& track3_s,
               const std::vector<double>& render_s, Ch5Report& report) {
  const fs::path& csv_dir = ctx.csv_dir;
  Ch5Timing& tm = report.timing;
  tm.frames = static_cast<int>(track_s.size());
  tm.track_ms_mean = 1e3 * mean(track_s);
  tm.track_ms_median = 1e3 * median(track_s);
  tm.track_ms_max = 1e3 * maximum(track_s);
  tm.track3_ms_mean = 1e3 * mean(track3_s);
  tm.render_ms_mean = 1e3 * mean(render_s);
  io::CsvWriter csv(csv_dir / "timing.csv", {"what", "frames", "mean_ms", "median_ms", "max_ms"});
  const auto timed = [&](const std::string& what, const std::vector<double>& seconds) {
    csv.rowText(std::vector<std::string>{what, io::formatNumber(double(seconds.size())),
                                         io::formatNumber(1e3 * mean(seconds)), io::formatNumber(1e3 * median(seconds)),
                                         io::formatNumber(1e3 * maximum(seconds))});
  };
  timed("track_1_level_13px_20_features", track_s);
  timed("track_3_levels_13px", track3_s);
  timed("render_512x512", render_s);
  csv.close();
}

std::string timingSection(const Ch5Report& report, bool three_levels_timed) {
  const Ch5Timing& tm = report.timing;
  std::string md;
  md += "### Computing time (T14)\n\n";
  md += "| | per frame (ms) | thesis |\n|---|---|---|\n";
  md += fmt::format("| track, 1 level, 13 x 13, 20 features, 512 x 512 (mean / median / max of {} frames) | "
                    "{} / {} / {} | 180 ms average processing of an image (7.4), 200 ms on 512 x 512 (5.4) |\n",
                    tm.frames, num(tm.track_ms_mean, 3), num(tm.track_ms_median, 3), num(tm.track_ms_max, 3));
  if (three_levels_timed) md += fmt::format("| track, 3 levels (moving runs) | {} | - |\n", num(tm.track3_ms_mean, 3));
  md += fmt::format("| render one frame (for scale) | {} | - |\n", num(tm.render_ms_mean, 2));
  md += fmt::format(
      "\nThe thesis's figure is the processing of an image on a circa-2000 PC; ours is the tracker alone on frames "
      "already in memory, on a current CPU, about {:.0f} times faster on the median. The maximum reflects the "
      "scheduling of a non-real-time operating system (the thesis's footnote 5) as much as the tracker. The 5 Hz "
      "rate of the loop does not come from the tracker here.\n\n",
      180.0 / std::max(tm.track_ms_median, 1e-9));
  return md;
}

std::string timingBrief(const Ch5Report& report) {
  const Ch5Timing& tm = report.timing;
  return fmt::format("ch5 T14 track {} ms/frame (thesis 180-200)\n", num(tm.track_ms_mean, 3));
}

}  // namespace seahold::experiments::ch5
