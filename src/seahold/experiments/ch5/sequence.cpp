// Chapter 5: the sequence runner shared by every study, and its statistics.
#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "seahold/core/random.hpp"
#include "seahold/experiments/ch5/ch5_studies.hpp"

namespace seahold::experiments::ch5 {

tracking::TrackerOptions thesisTracker(int window, int levels) {
  tracking::TrackerOptions t;
  t.max_features = 20;
  t.window = window;
  t.levels = levels;
  t.x84 = false;
  t.photometric_normalisation = false;  // the thesis's tracker: frame to frame, no normalisation
  t.reference_registration = false;
  t.selection_block = 0;  // G scored over the window (R4.1), not on a small block
  t.grid = 0;
  return t;
}

namespace {

/// One tracker's record of a sequence.
struct Run {
  explicit Run(const tracking::TrackerOptions& options) : tracker(options) {}
  tracking::Tracker tracker;
  std::vector<std::optional<Vec3>> P_w;  ///< the truth: each feature's first-frame seabed point
  std::vector<Vec2> previous;
  Sequence s;
  bool running = true;
};

}  // namespace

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

const scene::SeabedTexture& Textures::get(scene::SeabedType type) {
  auto it = cache_.find(type);
  if (it == cache_.end()) {
    scene::TextureOptions o;
    o.type = type;
    it = cache_.emplace(type, scene::SeabedTexture::generate(o)).first;
  }
  return it->second;
}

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

std::string num(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }
std::string sci(double v) { return fmt::format("{:.1e}", v); }

Context::Context(const Ch5Options& options_)
    : options(options_),
      quick(options_.quick),
      csv_dir(options_.out_dir / "ch5"),
      gravel_options(renderOptions(scene::SeabedType::Gravel, 50.0)),
      gravel(gravel_options, textures.get(scene::SeabedType::Gravel)) {
  fs::create_directories(csv_dir);
}

}  // namespace seahold::experiments::ch5
