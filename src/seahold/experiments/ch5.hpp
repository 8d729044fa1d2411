#pragma once
// Chapter 5 reproduced (SPEC R6.2, targets T2-T5, T14): the feature tracker characterised on
// rendered underwater scenes (seahold::scene::Renderer) as in section 5.3 of the thesis. Camera
// level and 1.1 m above the bottom, 150 W lamp beside it, 512 x 512 frames at 5 frames/s, 20
// features, 13 x 13 window unless studied, one pyramid level, no consistency monitor (the thesis's
// tracker of 5.3 was the plain Shi-Tomasi-Kanade tracker, footnote 4).
//
//   T2 interframe motion (5.3.2): the camera goes back and forth 15 cm at v = 1..5 cm/s (and 6, 8,
//      10 cm/s, beyond the thesis, to find this tracker's limit) along
//      [cos(alpha), sin(alpha)], alpha = 30, 45, 60, 135 deg; features kept vs time, a run stops
//      when fewer than 4 are left. Mean interframe displacement of the seabed in the image
//        d = v / f_s * alpha_x / Z   (px; f_s = 5 Hz, alpha_x = 801.6 px, Z = 1.1 m)
//      beside how long 4 features or more were kept. Also with a 3-level pyramid.
//   T3 window size (5.3.3): W = 9, 13, 17, 21, 25 at 0.3 and 0.5 cm/s, alpha = 45 deg; features kept,
//      the integral (5.8) N(p) = (1/M) sum_{k<=p} n(k) and the RMS tracking error against the truth:
//      each feature's first-frame seabed point P (Renderer::seabedPointAtPixel) projected into frame
//      k (Renderer::project), e = |p_k - project(wMc_k, P)|.
//   T4 static consistency (5.3.4): static camera at 14 locations (7 gravel, 2 concrete bottom,
//      1 concrete block, 4 hose pipe, as table 5.2); mean and s.d. of the interframe displacement
//      p_k - p_{k-1} of the tracked features, per image axis, pooled over features and frames.
//   T5 illumination (5.3.5): static camera over gravel, lamp level 20..70 %; s.d. of the
//      interframe displacement and features kept.
//   T14 computing: wall-clock time of Tracker::track() per frame (std::chrono::steady_clock).
//
// Files: <out>/ch5/{interframe,interframe_summary,window_size,window_size_summary,
// static_consistency,illumination,timing}.csv and <out>/reproduction-ch5.md, which refers to
// <out>/figures/ch5_{features_vs_time,window_size,illumination}.png drawn by scripts/plot_ch5.py.
// Deterministic for a given seed (sensor noise streams derived from it).
#include <filesystem>
#include <string>
#include <vector>

namespace seahold::experiments {

struct Ch5Options {
  std::filesystem::path out_dir = "docs";
  bool quick = false;  ///< a few short runs (seconds) instead of the full set (about a minute)
  unsigned long long seed = 1;
};

/// One moving run of T2 (features kept vs time).
struct Ch5MotionRun {
  int levels = 1;
  double speed_m_s = 0.0;
  double angle_rad = 0.0;
  double expected_displacement_px = 0.0;  ///< v / f_s * alpha_x / Z
  double measured_displacement_px = 0.0;  ///< mean |p_k - p_{k-1}| of the tracked features
  int frames = 0;                         ///< frames processed (the run stops below 4 features)
  double held_s = 0.0;                    ///< time of the last frame with >= 4 features tracked
  bool held_to_end = false;               ///< never fell below 4 features
  int n_final = 0;
  int lost_left_image = 0, lost_tracking = 0;  ///< lost features by reason (left the image / any other)
};

/// One run of T3.
struct Ch5WindowRun {
  int window = 13;
  double speed_m_s = 0.0;
  int n_final = 0;
  double integral = 0.0;             ///< sum_k n(k); (5.8) divides it by the largest of the set
  double integral_normalised = 0.0;  ///< (5.8) at the last frame
  int repeats = 1;                   ///< noise streams run; counts, (5.8) and final error from the first
  double rms_error_px = 0.0;         ///< over every tracked feature and frame, mean over the noise streams
  double rms_error_min_px = 0.0, rms_error_max_px = 0.0;  ///< its range over the noise streams
  double final_rms_error_px = 0.0;   ///< over the features tracked in the last frame
  int lost_left_image = 0, lost_tracking = 0;
};

/// Interframe displacement statistics of one static run (T4, T5).
struct Ch5StaticRun {
  std::string scene;  ///< "gravel 1", ...
  double x_m = 0.0, y_m = 0.0, lamp_percent = 50.0;
  double mean_grey = 0.0, saturated_fraction = 0.0;  ///< of the first frame
  int frames = 0, n_features = 0, n_final = 0;
  long samples = 0;                 ///< feature-frame displacements pooled
  double mean_u_px = 0.0, mean_v_px = 0.0, sd_u_px = 0.0, sd_v_px = 0.0;
};

struct Ch5Timing {
  double track_ms_mean = 0.0, track_ms_median = 0.0, track_ms_max = 0.0;  ///< 1 level, 13 x 13, 20 features
  double track3_ms_mean = 0.0;  ///< 3 pyramid levels
  double render_ms_mean = 0.0;  ///< the renderer, for scale
  int frames = 0;
};

struct Ch5Report {
  std::vector<Ch5MotionRun> motion;
  std::vector<Ch5WindowRun> windows;
  std::vector<Ch5StaticRun> consistency;
  std::vector<Ch5StaticRun> illumination;
  Ch5Timing timing;
  std::string markdown;  ///< the chapter 5 section
  std::string brief;     ///< a few lines for the terminal
};

/// Runs the studies, writes the CSV files and <out>/reproduction-ch5.md, returns the section.
/// Throws io::IoError when a file cannot be written.
Ch5Report reproduceCh5(const Ch5Options& options);

}  // namespace seahold::experiments
