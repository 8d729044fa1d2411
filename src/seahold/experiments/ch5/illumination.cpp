// Chapter 5, T5 (5.3.5, figs. 5.15-5.16): a static camera over gravel, lamp level 20..70 %; s.d. of
// the interframe displacement and features kept.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "seahold/experiments/ch5/ch5_studies.hpp"
#include "seahold/io/csv_writer.hpp"

namespace seahold::experiments::ch5 {

void runIllumination(Context& ctx, Ch5Report& report) {
  const Ch5Options& options = ctx.options;
  const bool quick = ctx.quick;
  const fs::path& csv_dir = ctx.csv_dir;
  Textures& textures = ctx.textures;
  const int static_frames = staticFrames(quick);
  const std::vector<double> lamp_levels = quick ? std::vector<double>{20, 50, 70}
                                                : std::vector<double>{20, 30, 40, 50, 60, 70};
  for (double level : lamp_levels) {
    const scene::Renderer lit(renderOptions(scene::SeabedType::Gravel, level), textures.get(scene::SeabedType::Gravel));
    const auto traj = trajectory(0.0, 0.0, 0.0, 0.0, static_frames);
    const Sequence s = runSequence(lit, thesisTracker(), traj,
                                   noiseSeed(options.seed, fmt::format("ch5/t5/{}", level)), kStopBelow);
    Ch5StaticRun r = staticStats(s);
    r.scene = "gravel";
    r.lamp_percent = level;
    report.illumination.push_back(r);
  }
  io::CsvWriter csv(csv_dir / "illumination.csv",
                    {"lamp_percent", "mean_grey", "saturated_fraction", "frames", "n_features", "n_final",
                     "mean_u_px", "mean_v_px", "sd_u_px", "sd_v_px"});
  for (const auto& r : report.illumination)
    csv.row(std::array<double, 10>{r.lamp_percent, r.mean_grey, r.saturated_fraction, double(r.frames),
                                   double(r.n_features), double(r.n_final), r.mean_u_px, r.mean_v_px, r.sd_u_px,
                                   r.sd_v_px});
  csv.close();
}

std::string illuminationSection(const Context& ctx, const Ch5Report& report) {
  const int static_frames = staticFrames(ctx.quick);
  std::string md;
  md += "### Illumination (5.3.5, figs. 5.15-5.16, T5)\n\n";
  md += fmt::format("Static camera over gravel, {} frames per level.\n\n", static_frames);
  md += "| lamp (%) | mean grey (DN) | saturated (%) | frames | kept | mean u (px) | s.d. u (px) | s.d. v (px) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  bool falls = true;
  for (std::size_t i = 0; i < report.illumination.size(); ++i) {
    const auto& r = report.illumination[i];
    md += fmt::format("| {:g} | {} | {} | {} | {}/{} | {} | {} | {} |\n", r.lamp_percent, num(r.mean_grey, 1),
                      num(1e2 * r.saturated_fraction, 2), r.frames, r.n_final, r.n_features, sci(r.mean_u_px),
                      num(r.sd_u_px, 4), num(r.sd_v_px, 4));
    if (i > 0) {
      const auto& p = report.illumination[i - 1];
      if (r.sd_u_px + r.sd_v_px > p.sd_u_px + p.sd_v_px) falls = false;
    }
  }
  const auto& dim = report.illumination.front();
  const auto& bright = report.illumination.back();
  const double sd_ratio = (dim.sd_u_px + dim.sd_v_px) / std::max(bright.sd_u_px + bright.sd_v_px, 1e-12);
  const double shot_ratio = std::sqrt(bright.mean_grey / std::max(dim.mean_grey, 1e-12));
  int failed = 0;
  for (const auto& r : report.illumination)
    if (r.frames < static_frames || r.n_final < kStopBelow) ++failed;
  md += fmt::format(
      "\nThesis: the tracker ran between 30 % and 55 % only, its s.d. falling (roughly exponentially) as the light "
      "rose, and failed when the scene was over-lit. Ours: the s.d. {} as the light rises, by a factor of {} from "
      "{:g} % to {:g} %, where a sensor limited by shot noise alone (s.d. proportional to 1 / sqrt(grey level)) "
      "would give {}; {} of the {} levels failed. ",
      falls ? "falls at every step" : "does not fall at every step", num(1.0 / sd_ratio, 2), dim.lamp_percent,
      bright.lamp_percent, num(1.0 / shot_ratio, 2), failed, report.illumination.size());
  md += failed == 0
            ? fmt::format("At {:g} % the rendered gravel has {} % of its pixels saturated and at {:g} % a mean of {} "
                          "DN, so neither the over-lit nor the dim failure of the tank appears: the thesis's levels "
                          "are input voltages of a transformer-driven lamp seen by a camera of unknown gain and "
                          "exposure control, which the renderer's lamp level does not reproduce one to one.",
                          bright.lamp_percent, num(1e2 * bright.saturated_fraction, 2), dim.lamp_percent,
                          num(dim.mean_grey, 1))
            : std::string("The levels that failed show fewer frames or features in the table.");
  md += "\n\n";
  md += "![illumination](figures/ch5_illumination.png)\n\n";
  return md;
}

}  // namespace seahold::experiments::ch5
