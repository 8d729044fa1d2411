// Chapter 5, T4 (5.3.4, table 5.2): a static camera at 14 locations (7 gravel, 2 concrete bottom,
// 1 concrete block, 4 hose pipe); mean and s.d. of the interframe displacement per image axis.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "seahold/experiments/ch5/ch5_studies.hpp"
#include "seahold/io/csv_writer.hpp"

namespace seahold::experiments::ch5 {

namespace {

std::vector<Location> locations(bool quick) {
  using T = scene::SeabedType;
  // The pipe lies along v = 0.12 sin(2 pi u / 2.048) m (seabed_texture.cpp): follow it.
  const auto pipe = [](double u) { return 0.12 * std::sin(2.0 * std::numbers::pi * u / 2.048); };
  std::vector<Location> all = {
      {"concrete block", T::ConcreteBlock, 0.0, 0.0, "-2.3e-4 / 1.1e-4 / 0.0837 / 0.0614"},
      {"concrete bottom 1", T::ConcreteBottom, 0.0, 0.0, "-4.7e-4 / -0.9e-4 / 0.1312 / 0.0727"},
      {"concrete bottom 2", T::ConcreteBottom, 0.8, 0.5, "0.1e-4 / -0.8e-4 / 0.1251 / 0.0806"},
      {"gravel 1", T::Gravel, 0.0, 0.0, "-1.0e-4 / -0.2e-4 / 0.0888 / 0.0599"},
      {"gravel 2", T::Gravel, 0.35, 0.0, "-0.5e-4 / -0.5e-4 / 0.0872 / 0.0662"},
      {"gravel 3", T::Gravel, 0.7, 0.0, "15.0e-4 / 43.0e-4 / 0.1275 / 0.1171"},
      {"gravel 4", T::Gravel, 0.0, 0.35, "-0.2e-4 / -0.4e-4 / 0.0889 / 0.0701"},
      {"gravel 5", T::Gravel, 0.35, 0.35, "2.0e-4 / 0.0e-4 / 0.0780 / 0.0539"},
      {"gravel 6", T::Gravel, 1.0, 0.6, "0.0e-4 / -1.0e-4 / 0.0837 / 0.0589"},
      {"gravel 7", T::Gravel, 1.4, 1.2, "-1.9e-4 / -0.7e-4 / 0.0818 / 0.0597"},
      {"hose pipe 1", T::HosePipe, 0.2, pipe(0.2), "1.5e-4 / -4.0e-4 / 0.0811 / 0.0606"},
      {"hose pipe 2", T::HosePipe, 0.6, pipe(0.6), "1.0e-4 / 0.3e-4 / 0.0819 / 0.0574"},
      {"hose pipe 3", T::HosePipe, 1.0, pipe(1.0), "9.9e-4 / 10.0e-4 / 0.0846 / 0.0610"},
      {"hose pipe 4", T::HosePipe, 1.5, pipe(1.5), "0.3e-4 / 1.2e-4 / 0.0780 / 0.0740"},
  };
  if (!quick) return all;
  return {all[0], all[1], all[3], all[10]};
}

/// The largest |mean| and the range of the s.d. over the locations.
struct Spread {
  double max_mean = 0.0, sd_lo = 1e9, sd_hi = 0.0;
};

Spread spread(const std::vector<Ch5StaticRun>& consistency) {
  Spread s;
  for (const auto& r : consistency) {
    s.max_mean = std::max({s.max_mean, std::abs(r.mean_u_px), std::abs(r.mean_v_px)});
    s.sd_lo = std::min({s.sd_lo, r.sd_u_px, r.sd_v_px});
    s.sd_hi = std::max({s.sd_hi, r.sd_u_px, r.sd_v_px});
  }
  return s;
}

}  // namespace

StaticConsistencyStudy runStaticConsistency(Context& ctx, Ch5Report& report) {
  const Ch5Options& options = ctx.options;
  const bool quick = ctx.quick;
  const fs::path& csv_dir = ctx.csv_dir;
  Textures& textures = ctx.textures;
  const int static_frames = staticFrames(quick);
  const auto where = locations(quick);
  std::vector<double> track_s, render_s;
  std::optional<scene::SeabedType> built;
  std::optional<scene::Renderer> renderer;
  for (const auto& loc : where) {
    if (!built || *built != loc.type) {
      renderer.emplace(renderOptions(loc.type, 50.0), textures.get(loc.type));
      built = loc.type;
    }
    auto traj = trajectory(loc.x_m, loc.y_m, 0.0, 0.0, static_frames);
    const Sequence s = runSequence(*renderer, thesisTracker(), traj,
                                   noiseSeed(options.seed, "ch5/t4/" + loc.name), kStopBelow);
    Ch5StaticRun r = staticStats(s);
    r.scene = loc.name;
    r.x_m = loc.x_m;
    r.y_m = loc.y_m;
    report.consistency.push_back(r);
    track_s.insert(track_s.end(), s.track_s.begin(), s.track_s.end());
    render_s.insert(render_s.end(), s.render_s.begin(), s.render_s.end());
  }
  io::CsvWriter csv(csv_dir / "static_consistency.csv",
                    {"scene", "x_m", "y_m", "frames", "n_features", "n_final", "samples", "mean_u_px", "mean_v_px",
                     "sd_u_px", "sd_v_px", "mean_grey"});
  for (const auto& r : report.consistency) {
    std::vector<std::string> cells = {r.scene};
    for (double v : {r.x_m, r.y_m, double(r.frames), double(r.n_features), double(r.n_final), double(r.samples),
                     r.mean_u_px, r.mean_v_px, r.sd_u_px, r.sd_v_px, r.mean_grey})
      cells.push_back(io::formatNumber(v));
    csv.rowText(cells);
  }
  csv.close();
  return {where, std::move(track_s), std::move(render_s)};
}

std::string staticConsistencySection(const Context& ctx, const StaticConsistencyStudy& study,
                                     const Ch5Report& report) {
  const int static_frames = staticFrames(ctx.quick);
  const auto& where = study.where;
  std::string md;
  md += "### Static consistency (5.3.4, table 5.2, T4)\n\n";
  md += fmt::format(
      "Static camera, {} frames per location ({} in the thesis), 50 % lamp; displacement p_k - p_(k-1) "
      "of every tracked feature, pooled over features and frames.\n\n",
      static_frames, "about 1000");
  md += "| location | features | mean u (px) | mean v (px) | s.d. u (px) | s.d. v (px) | thesis mean u / v / s.d. u / v |\n"
        "|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < report.consistency.size(); ++i) {
    const auto& r = report.consistency[i];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r.scene, r.n_features, sci(r.mean_u_px),
                      sci(r.mean_v_px), num(r.sd_u_px, 4), num(r.sd_v_px, 4), where[i].thesis);
  }
  const auto [max_mean, sd_lo, sd_hi] = spread(report.consistency);
  md += fmt::format(
      "\nLargest |mean|: {} px (thesis: up to 4.3e-3, typically 1e-4); s.d. {} to {} px (thesis 0.054 to "
      "0.131). {} {}\n\n",
      sci(max_mean), num(sd_lo, 4), num(sd_hi, 4),
      max_mean <= 4.3e-3 ? "The mean is within the tank's bound: no bias." : "The mean exceeds the tank's largest.",
      sd_hi < 0.054
          ? "The s.d. is smaller than the tank's: the renderer models shot and read noise and 8-bit rounding of a "
            "still scene only, while the tank had a camera on a pole that could vibrate (5.3.1), analogue video "
            "digitised by a frame grabber, drifting dust and a lamp on a variable transformer."
          : "The s.d. overlaps the tank's range.");
  return md;
}

std::string staticConsistencyBrief(const Ch5Report& report) {
  const auto [max_mean, sd_lo, sd_hi] = spread(report.consistency);
  return fmt::format("ch5 T4 static: |mean| <= {} px, s.d. {}-{} px\n", sci(max_mean), num(sd_lo, 4), num(sd_hi, 4));
}

}  // namespace seahold::experiments::ch5
