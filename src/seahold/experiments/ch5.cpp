// Chapter 5 reproduced: runs the tracker studies of section 5.3 in order (experiments/ch5/*.cpp,
// one file each) and assembles their sections into <out>/reproduction-ch5.md.
#include "seahold/experiments/ch5.hpp"

#include <chrono>

#include <fmt/format.h>

#include "seahold/experiments/ch5/ch5_studies.hpp"
#include "seahold/io/atomic_file.hpp"

namespace seahold::experiments {

Ch5Report reproduceCh5(const Ch5Options& options) {
  using ch5::Clock;
  const auto start_time = Clock::now();
  ch5::Context ctx(options);
  Ch5Report report;

  const auto interframe = ch5::runInterframe(ctx, report);              // T2
  const auto window_size = ch5::runWindowSize(ctx, report);             // T3
  const auto consistency = ch5::runStaticConsistency(ctx, report);      // T4, timed for T14
  ch5::runIllumination(ctx, report);                                     // T5
  ch5::runTiming(ctx, consistency.track_s, interframe.track3_s, consistency.render_s, report);  // T14
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start_time).count();

  std::string md;
  md += "## Chapter 5: the feature tracker on rendered underwater scenes (T2-T5, T14)\n\n";
  md += fmt::format(
      "Rendered scenes (`seahold::scene::Renderer`): a level camera {:g} m above the seabed (table 5.1 "
      "intrinsics, 512 x 512), the 150 W lamp beside it, {:g} frames/s, sensor noise on. Tracker: {} features, "
      "13 x 13 window unless studied, one pyramid level unless stated, no consistency monitor (the thesis's "
      "tracker in 5.3 was the plain Shi-Tomasi-Kanade tracker, footnote 4). {} mode, seed {}, {:.0f} s of "
      "computing in all.\n\n",
      ctx.gravel_options.seabed.distance_m, ch5::kFrameRateHz, 20, ctx.quick ? "Quick" : "Full", options.seed,
      elapsed_s);
  md += ch5::interframeSection(ctx, interframe, report);
  md += ch5::windowSizeSection(window_size, report);
  md += ch5::staticConsistencySection(ctx, consistency, report);
  md += ch5::illuminationSection(ctx, report);
  md += ch5::timingSection(report, !interframe.track3_s.empty());
  md += "Figures: `scripts/plot_ch5.py " + options.out_dir.string() + "` from the CSV files in `" +
        ctx.csv_dir.string() + "`.\n";
  report.markdown = md;
  io::writeFileAtomically(options.out_dir / "reproduction-ch5.md", md);

  report.brief = ch5::interframeBrief(interframe, report) + ch5::staticConsistencyBrief(report) +
                 ch5::timingBrief(report);
  return report;
}

}  // namespace seahold::experiments
