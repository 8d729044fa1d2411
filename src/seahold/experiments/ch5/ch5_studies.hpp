#pragma once
// Private to the chapter 5 reproduction (experiments/ch5.cpp and experiments/ch5/*.cpp): the
// constants of section 5.3, the sequence runner every study uses, its statistics, and one
// function per study to run it (writing its CSV files) and one to write its report section.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "seahold/experiments/ch5.hpp"
#include "seahold/scene/render_scenario.hpp"
#include "seahold/scene/renderer.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::experiments::ch5 {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kFrameRateHz = 5.0;
constexpr double kAmplitudeM = 0.15;  // back and forth, no more than 15 cm from the start (5.3.2)
constexpr int kStopBelow = 4;         // runs stop when fewer features are left (5.3.2)
constexpr double kDeg = std::numbers::pi / 180.0;

/// Frames per static run, T4 and T5 alike.
inline int staticFrames(bool quick) { return quick ? 50 : 200; }

// ---- sequence.cpp: rendering, tracking and their statistics.

/// The thesis's tracker of 5.3: 20 features, 13 x 13, one level, no consistency monitor.
tracking::TrackerOptions thesisTracker(int window = 13, int levels = 1);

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

/// Renders the trajectory once and runs every tracker on the same frames; a tracker stops when
/// fewer than stop_below features are left, the rendering when every tracker has stopped.
std::vector<Sequence> runSequences(const scene::Renderer& renderer,
                                   const std::vector<tracking::TrackerOptions>& tracker_options,
                                   const scene::CameraTrajectory& trajectory, std::uint64_t noise_seed,
                                   int stop_below);
Sequence runSequence(const scene::Renderer& renderer, const tracking::TrackerOptions& tracker_options,
                     const scene::CameraTrajectory& trajectory, std::uint64_t noise_seed, int stop_below);

double mean(const std::vector<double>& v);
double median(std::vector<double> v);
double maximum(const std::vector<double>& v);
/// Sample standard deviation from the sum and the sum of squares of n samples.
double sampleSd(double sum, double sum2, long n);
/// Interframe displacement statistics of a static run (T4, T5).
Ch5StaticRun staticStats(const Sequence& s);

/// Back and forth kAmplitudeM from (x, y) along angle_rad at speed_m_s, kFrameRateHz.
scene::CameraTrajectory trajectory(double x_m, double y_m, double speed_m_s, double angle_rad, int frames);
/// The scene of 5.3: seabed 1.1 m below the camera, lamp at lamp_percent.
scene::RenderOptions renderOptions(scene::SeabedType type, double lamp_percent);
/// The sensor-noise seed of one run, derived from the study's seed and the run's purpose.
std::uint64_t noiseSeed(unsigned long long seed, const std::string& purpose);

std::string num(double v, int digits = 2);
std::string sci(double v);

/// Procedural seabed textures, built once per scene type.
class Textures {
 public:
  const scene::SeabedTexture& get(scene::SeabedType type);

 private:
  std::map<scene::SeabedType, scene::SeabedTexture> cache_;
};

/// What the studies share: the options, the CSV folder (created), the textures and the gravel
/// scene at 50 % lamp.
struct Context {
  explicit Context(const Ch5Options& options);
  const Ch5Options& options;
  bool quick;
  fs::path csv_dir;
  Textures textures;
  scene::RenderOptions gravel_options;
  scene::Renderer gravel;
};

// ---- interframe.cpp: T2, features kept vs time at 1..10 cm/s (5.3.2).

struct InterframeStudy {
  std::vector<int> levels_set;
  std::vector<double> speeds_cm, angles_deg;
  int frames = 0;
  std::vector<double> track3_s;  ///< Tracker::track() wall times with 3 levels, for T14
};
/// Fills report.motion; writes interframe.csv and interframe_summary.csv.
InterframeStudy runInterframe(const Context& ctx, Ch5Report& report);
std::string interframeSection(const Context& ctx, const InterframeStudy& study, const Ch5Report& report);
std::string interframeBrief(const InterframeStudy& study, const Ch5Report& report);

// ---- window_size.cpp: T3, window size at 0.3 and 0.5 cm/s (5.3.3).

struct WindowSizeStudy {
  std::vector<int> windows;
  std::vector<double> speeds_cm;
  int frames = 0;
  int repeats = 1;  ///< noise streams, for the spread of the RMS error
};
/// Fills report.windows; writes window_size.csv and window_size_summary.csv.
WindowSizeStudy runWindowSize(const Context& ctx, Ch5Report& report);
std::string windowSizeSection(const WindowSizeStudy& study, const Ch5Report& report);

// ---- static_consistency.cpp: T4, static camera at 14 locations (5.3.4, table 5.2).

struct Location {
  std::string name;
  scene::SeabedType type;
  double x_m, y_m;
  std::string thesis;  ///< table 5.2 row: mean u, mean v, s.d. u, s.d. v
};

struct StaticConsistencyStudy {
  std::vector<Location> where;
  std::vector<double> track_s, render_s;  ///< wall times per frame, for T14 (20 features throughout)
};
/// Fills report.consistency; writes static_consistency.csv.
StaticConsistencyStudy runStaticConsistency(Context& ctx, Ch5Report& report);
std::string staticConsistencySection(const Context& ctx, const StaticConsistencyStudy& study,
                                     const Ch5Report& report);
std::string staticConsistencyBrief(const Ch5Report& report);

// ---- illumination.cpp: T5, lamp level 20..70 % over gravel (5.3.5).

/// Fills report.illumination; writes illumination.csv.
void runIllumination(Context& ctx, Ch5Report& report);
std::string illuminationSection(const Context& ctx, const Ch5Report& report);

// ---- timing.cpp: T14, wall time per frame.

/// Fills report.timing; writes timing.csv.
void runTiming(const Context& ctx, const std::vector<double>& track_s, const std::vector<double>& track3_s,
               const std::vector<double>& render_s, Ch5Report& report);
std::string timingSection(const Ch5Report& report, bool three_levels_timed);
std::string timingBrief(const Ch5Report& report);

}  // namespace seahold::experiments::ch5
