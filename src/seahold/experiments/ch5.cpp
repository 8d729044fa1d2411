#include "seahold/experiments/ch5.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "seahold/core/random.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/csv_writer.hpp"
#include "seahold/scene/render_scenario.hpp"
#include "seahold/scene/renderer.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::experiments {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kFrameRateHz = 5.0;
constexpr double kAmplitudeM = 0.15;  // back and forth, no more than 15 cm from the start (5.3.2)
constexpr int kStopBelow = 4;         // runs stop when fewer features are left (5.3.2)
constexpr double kDeg = std::numbers::pi / 180.0;

/// The thesis's tracker of 5.3: 20 features, 13 x 13, one level, no consistency monitor.
tracking::TrackerOptions thesisTracker(int window = 13, int levels = 1) {
  tracking::TrackerOptions t;
  t.max_features = 20;
  t.window = window;
  t.levels = levels;
  t.x84 = false;
  return t;
}

/// Per-frame and pooled measurements of one rendered sequence.
struct Sequence {
  std::vector<int> n_tracked;           ///< per frame, frame 0 included
  std::vector<double> rms_error_px;     ///< per frame, over tracked features (0 when none)
  std::vector<double> track_s;          ///< Tracker::track() wall time per frame (frames >= 1)
  std::vector<double> render_s;
  double sum_du = 0, sum_dv = 0, sum_du2 = 0, sum_dv2 = 0, sum_norm = 0;
  long samples = 0;
  double sum_e2 = 0;
  long error_samples = 0;
  int n_features = 0, lost_left_image = 0, lost_tracking = 0;
  double mean_grey = 0, saturated_fraction = 0;
};

/// One tracker's record of a sequence.
struct Run {
  explicit Run(const tracking::TrackerOptions& options) : tracker(options) {}
  tracking::Tracker tracker;
  std::vector<std::optional<Vec3>> P_w;  ///< the truth: each feature's first-frame seabed point
  std::vector<Vec2> previous;
  Sequence s;
  bool running = true;
};

/// Renders the trajectory once and runs every tracker on the same frames; a tracker stops when
/// fewer than stop_below features are left, the rendering when every tracker has stopped.
std::vector<Sequence> runSequences(const scene::Renderer& renderer,
                                   const std::vector<tracking::TrackerOptions>& tracker_options,
                                   const scene::CameraTrajectory& trajectory, std::uint64_t noise_seed,
                                   int stop_below) {
  std::vector<Run> runs;
  runs.reserve(tracker_options.size());
  for (const auto& o : tracker_options) runs.emplace_back(o);
  Rng noise(noise_seed);
  cv::Mat frame;
  const Pose wMc0 = trajectory.poseAt(0);
  renderer.render(wMc0, frame, &noise, 0.0);
  const double mean_grey = cv::mean(frame)[0];
  const double saturated = static_cast<double>(cv::countNonZero(frame >= 255)) / static_cast<double>(frame.total());
  for (auto& r : runs) {
    r.s.mean_grey = mean_grey;
    r.s.saturated_fraction = saturated;
    r.s.n_tracked.push_back(r.tracker.start(frame).n_tracked);
    r.s.rms_error_px.push_back(0.0);
    r.s.n_features = r.s.n_tracked.back();
    for (const auto& f : r.tracker.features()) r.P_w.push_back(renderer.seabedPointAtPixel(wMc0, f.first_px));
    r.previous.resize(r.tracker.features().size());
  }

  for (int k = 1; k < trajectory.frames; ++k) {
    bool any = false;
    for (auto& r : runs) {
      r.running = r.running && !(stop_below > 0 && r.s.n_tracked.back() < stop_below);
      any = any || r.running;
    }
    if (!any) break;
    const Pose wMc = trajectory.poseAt(k);
    const auto t0 = Clock::now();
    renderer.render(wMc, frame, &noise, trajectory.timeAt(k));
    const double render_s = std::chrono::duration<double>(Clock::now() - t0).count();
    for (auto& r : runs) {
      if (!r.running) continue;
      Sequence& s = r.s;
      for (std::size_t i = 0; i < r.previous.size(); ++i) r.previous[i] = r.tracker.features()[i].position_px;
      const auto t1 = Clock::now();
      const int n = r.tracker.track(frame).n_tracked;
      const auto t2 = Clock::now();
      s.render_s.push_back(render_s);
      s.track_s.push_back(std::chrono::duration<double>(t2 - t1).count());
      s.n_tracked.push_back(n);
      double e2 = 0.0;
      int ne = 0;
      for (std::size_t i = 0; i < r.previous.size(); ++i) {
        const auto& f = r.tracker.features()[i];
        if (!f.tracked()) continue;
        const Vec2 d = f.position_px - r.previous[i];
        s.sum_du += d.x();
        s.sum_dv += d.y();
        s.sum_du2 += d.x() * d.x();
        s.sum_dv2 += d.y() * d.y();
        s.sum_norm += d.norm();
        ++s.samples;
        if (!r.P_w[i]) continue;
        const auto truth = renderer.project(wMc, *r.P_w[i]);
        if (!truth) continue;
        e2 += (f.position_px - *truth).squaredNorm();
        ++ne;
      }
      s.sum_e2 += e2;
      s.error_samples += ne;
      s.rms_error_px.push_back(ne > 0 ? std::sqrt(e2 / ne) : 0.0);
    }
  }
  std::vector<Sequence> out;
  for (auto& r : runs) {
    for (const auto& f : r.tracker.features()) {
      if (f.tracked()) continue;
      if (f.reason == tracking::LossReason::left_image) ++r.s.lost_left_image;
      else ++r.s.lost_tracking;
    }
    out.push_back(std::move(r.s));
  }
  return out;
}

Sequence runSequence(const scene::Renderer& renderer, const tracking::TrackerOptions& tracker_options,
                     const scene::CameraTrajectory& trajectory, std::uint64_t noise_seed, int stop_below) {
  return std::move(runSequences(renderer, {tracker_options}, trajectory, noise_seed, stop_below).front());
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

double maximum(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

double sampleSd(double sum, double sum2, long n) {
  if (n < 2) return 0.0;
  const double m = sum / static_cast<double>(n);
  return std::sqrt(std::max(0.0, (sum2 - static_cast<double>(n) * m * m) / static_cast<double>(n - 1)));
}

Ch5StaticRun staticStats(const Sequence& s) {
  Ch5StaticRun r;
  r.frames = static_cast<int>(s.n_tracked.size());
  r.n_features = s.n_features;
  r.n_final = s.n_tracked.back();
  r.samples = s.samples;
  r.mean_grey = s.mean_grey;
  r.saturated_fraction = s.saturated_fraction;
  if (s.samples > 0) {
    r.mean_u_px = s.sum_du / static_cast<double>(s.samples);
    r.mean_v_px = s.sum_dv / static_cast<double>(s.samples);
  }
  r.sd_u_px = sampleSd(s.sum_du, s.sum_du2, s.samples);
  r.sd_v_px = sampleSd(s.sum_dv, s.sum_dv2, s.samples);
  return r;
}

scene::CameraTrajectory trajectory(double x_m, double y_m, double speed_m_s, double angle_rad, int frames) {
  scene::CameraTrajectory t;
  t.wMc_start.t = Vec3(x_m, y_m, 0.0);
  t.speed_m_s = speed_m_s;
  t.angle_rad = angle_rad;
  t.amplitude_m = kAmplitudeM;
  t.frames = frames;
  t.frame_rate_hz = kFrameRateHz;
  return t;
}

/// Procedural seabed textures, built once per scene type.
class Textures {
 public:
  const scene::SeabedTexture& get(scene::SeabedType type) {
    auto it = cache_.find(type);
    if (it == cache_.end()) {
      scene::TextureOptions o;
      o.type = type;
      it = cache_.emplace(type, scene::SeabedTexture::generate(o)).first;
    }
    return it->second;
  }

 private:
  std::map<scene::SeabedType, scene::SeabedTexture> cache_;
};

scene::RenderOptions renderOptions(scene::SeabedType type, double lamp_percent) {
  scene::RenderOptions o;
  o.seabed.texture.type = type;
  o.seabed.distance_m = 1.1;
  o.lamp.level_percent = lamp_percent;
  return o;
}

std::uint64_t noiseSeed(unsigned long long seed, const std::string& purpose) {
  return Rng::stream(seed, purpose).engine()();
}

std::string num(double v, int digits = 2) { return fmt::format("{:.{}f}", v, digits); }
std::string sci(double v) { return fmt::format("{:.1e}", v); }

struct Location {
  std::string name;
  scene::SeabedType type;
  double x_m, y_m;
  std::string thesis;  ///< table 5.2 row: mean u, mean v, s.d. u, s.d. v
};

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

}  // namespace

Ch5Report reproduceCh5(const Ch5Options& options) {
  const bool quick = options.quick;
  const fs::path csv_dir = options.out_dir / "ch5";
  fs::create_directories(csv_dir);
  Ch5Report report;
  Textures textures;
  const auto start_time = Clock::now();

  const scene::RenderOptions gravel_options = renderOptions(scene::SeabedType::Gravel, 50.0);
  const scene::Renderer gravel(gravel_options, textures.get(scene::SeabedType::Gravel));
  const camera::Intrinsics& K = gravel_options.camera;
  const double Z = gravel_options.seabed.distance_m;

  // ---- T2: features kept vs time, speeds 1..5 cm/s, four directions (5.3.2).
  const std::vector<int> levels_set = quick ? std::vector<int>{1} : std::vector<int>{1, 3};
  // 1..5 cm/s as the thesis; 6, 8 and 10 cm/s beyond it, to find where this tracker's limit lies.
  const std::vector<double> speeds_cm = quick ? std::vector<double>{1, 5, 10} : std::vector<double>{1, 2, 3, 4, 5, 6, 8, 10};
  const std::vector<double> angles_deg = quick ? std::vector<double>{45} : std::vector<double>{30, 45, 60, 135};
  const int motion_frames = quick ? 100 : 300;
  std::vector<double> track3_s;
  {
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
  }

  // ---- T3: window size at 0.3 and 0.5 cm/s, 45 deg (5.3.3).
  const std::vector<int> windows = {9, 13, 17, 21, 25};
  const std::vector<double> slow_cm = {0.3, 0.5};
  const int window_frames = quick ? 50 : 200;
  const int window_repeats = quick ? 1 : 3;  // noise streams, for the spread of the RMS error
  {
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
  }

  // ---- T4: static consistency at 14 locations (5.3.4, table 5.2); T14 timed here (20 features throughout).
  const int static_frames = quick ? 50 : 200;
  const auto where = locations(quick);
  std::vector<double> track_s, render_s;
  {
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
  }

  // ---- T5: lamp level 20..70 % over gravel, static camera (5.3.5).
  const std::vector<double> lamp_levels = quick ? std::vector<double>{20, 50, 70}
                                                : std::vector<double>{20, 30, 40, 50, 60, 70};
  {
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

  // ---- T14: time per frame.
  Ch5Timing& tm = report.timing;
  tm.frames = static_cast<int>(track_s.size());
  tm.track_ms_mean = 1e3 * mean(track_s);
  tm.track_ms_median = 1e3 * median(track_s);
  tm.track_ms_max = 1e3 * maximum(track_s);
  tm.track3_ms_mean = 1e3 * mean(track3_s);
  tm.render_ms_mean = 1e3 * mean(render_s);
  {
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
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start_time).count();

  // ---- The section.
  std::string md;
  md += "## Chapter 5: the feature tracker on rendered underwater scenes (T2-T5, T14)\n\n";
  md += fmt::format(
      "Rendered scenes (`seahold::scene::Renderer`): a level camera {:g} m above the seabed (table 5.1 "
      "intrinsics, 512 x 512), the 150 W lamp beside it, {:g} frames/s, sensor noise on. Tracker: {} features, "
      "13 x 13 window unless studied, one pyramid level unless stated, no consistency monitor (the thesis's "
      "tracker in 5.3 was the plain Shi-Tomasi-Kanade tracker, footnote 4). {} mode, seed {}, {:.0f} s of "
      "computing in all.\n\n",
      Z, kFrameRateHz, 20, quick ? "Quick" : "Full", options.seed, elapsed_s);

  // T2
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
  struct SpeedSummary {
    double held_mean = 0, held_min = 1e9, disp = 0, expected = 0, lost_tracking = 0;
    int to_end = 0, runs = 0;
  };
  std::map<std::pair<int, double>, SpeedSummary> by_speed;
  for (const auto& r : report.motion) {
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

  // T3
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

  // T4
  md += "### Static consistency (5.3.4, table 5.2, T4)\n\n";
  md += fmt::format(
      "Static camera, {} frames per location ({} in the thesis), 50 % lamp; displacement p_k - p_(k-1) "
      "of every tracked feature, pooled over features and frames.\n\n",
      static_frames, "about 1000");
  md += "| location | features | mean u (px) | mean v (px) | s.d. u (px) | s.d. v (px) | thesis mean u / v / s.d. u / v |\n"
        "|---|---|---|---|---|---|---|\n";
  double max_mean = 0.0, sd_lo = 1e9, sd_hi = 0.0;
  for (std::size_t i = 0; i < report.consistency.size(); ++i) {
    const auto& r = report.consistency[i];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r.scene, r.n_features, sci(r.mean_u_px),
                      sci(r.mean_v_px), num(r.sd_u_px, 4), num(r.sd_v_px, 4), where[i].thesis);
    max_mean = std::max({max_mean, std::abs(r.mean_u_px), std::abs(r.mean_v_px)});
    sd_lo = std::min({sd_lo, r.sd_u_px, r.sd_v_px});
    sd_hi = std::max({sd_hi, r.sd_u_px, r.sd_v_px});
  }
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

  // T5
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

  // T14
  md += "### Computing time (T14)\n\n";
  md += "| | per frame (ms) | thesis |\n|---|---|---|\n";
  md += fmt::format("| track, 1 level, 13 x 13, 20 features, 512 x 512 (mean / median / max of {} frames) | "
                    "{} / {} / {} | 180 ms average processing of an image (7.4), 200 ms on 512 x 512 (5.4) |\n",
                    tm.frames, num(tm.track_ms_mean, 3), num(tm.track_ms_median, 3), num(tm.track_ms_max, 3));
  if (!track3_s.empty()) md += fmt::format("| track, 3 levels (moving runs) | {} | - |\n", num(tm.track3_ms_mean, 3));
  md += fmt::format("| render one frame (for scale) | {} | - |\n", num(tm.render_ms_mean, 2));
  md += fmt::format(
      "\nThe thesis's figure is the processing of an image on a circa-2000 PC; ours is the tracker alone on frames "
      "already in memory, on a current CPU, about {:.0f} times faster on the median. The maximum reflects the "
      "scheduling of a non-real-time operating system (the thesis's footnote 5) as much as the tracker. The 5 Hz "
      "rate of the loop does not come from the tracker here.\n\n",
      180.0 / std::max(tm.track_ms_median, 1e-9));
  md += "Figures: `scripts/plot_ch5.py " + options.out_dir.string() + "` from the CSV files in `" + csv_dir.string() + "`.\n";
  report.markdown = md;
  io::writeFileAtomically(options.out_dir / "reproduction-ch5.md", md);

  // Brief.
  for (double v_cm : speeds_cm) {
    const auto& s = by_speed[{1, v_cm}];
    report.brief += fmt::format("ch5 T2 {:g} cm/s (d {} px): held {} s, {}/{} runs to the end\n", v_cm,
                                num(s.expected, 1), num(s.held_mean, 1), s.to_end, s.runs);
  }
  report.brief += fmt::format("ch5 T4 static: |mean| <= {} px, s.d. {}-{} px\n", sci(max_mean), num(sd_lo, 4), num(sd_hi, 4));
  report.brief += fmt::format("ch5 T14 track {} ms/frame (thesis 180-200)\n", num(tm.track_ms_mean, 3));
  return report;
}

}  // namespace seahold::experiments
