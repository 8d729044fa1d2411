#pragma once
// Translational tracking of one feature between two consecutive frames (R4.2, R4.5).
//
// With the translational model delta(x) = d of (5.2) (D = 0), minimising the dissimilarity
// (5.5) over the window W by Gauss-Newton gives at each iteration
//
//   G delta = e,   G = sum_W [I_u^2  I_u I_v; I_u I_v  I_v^2],   e = sum_W (I - J(x + d)) [I_u; I_v]   (5.7)
//
// and d <- d + delta, until |delta| < epsilon_px or max_iterations. I is the previous frame's
// window around the feature (bilinear, sub-pixel), J the current frame sampled bilinearly at
// x + d; the gradients I_u, I_v are central differences of the previous frame's window only,
// computed once per feature and level (so G is constant over the iterations).
//
// Pyramidal mode (R4.5, the fix for the "4-pixel limit" of 5.4): the same iterations run from
// the coarsest level (pixel co-ordinates divided by 2^l) to the finest, each level starting from
// twice the displacement found above. levels = 1 is the thesis's single-resolution tracker.
//
// Photometric normalisation (R4.6, 5.3.6): J is mapped to the window I's mean and standard
// deviation before differencing, J' = (J - mean_J) sd_I / sd_J + mean_I, which removes a gain
// and an offset per window.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "seahold/core/types.hpp"
#include "seahold/tracking/feature.hpp"

namespace seahold::tracking {

struct KltOptions {
  int window = 21;              ///< odd side of W, 7..25 px (R4.4)
  int levels = 1;               ///< pyramid levels, 1..6 (1 = single resolution)
  int max_iterations = 20;      ///< per level
  double epsilon_px = 0.01;     ///< stop when |delta| falls below this, px of the level
  double min_eigen = 5.0;       ///< low texture below this lambda_min of G/|W|, (grey/px)^2
  double max_residual = 40.0;   ///< diverged above this RMS window difference, grey levels
  bool photometric_normalisation = false;
  std::optional<std::string> validate() const;
};

/// An image pyramid whose levels keep their storage across frames of the same size:
/// level 0 is a copy of the frame, level l+1 = cv::pyrDown(level l) (the same 5 x 5 binomial
/// kernel, reflect-101 border and rounding, computed here into kept buffers: no allocation).
class Pyramid {
 public:
  void build(const cv::Mat& frame, int levels);
  const cv::Mat& level(int l) const { return levels_[static_cast<std::size_t>(l)]; }
  int levels() const { return n_levels_; }
  cv::Size size() const { return levels_.empty() ? cv::Size() : levels_[0].size(); }
  void swap(Pyramid& other) noexcept {
    levels_.swap(other.levels_);
    rows_.swap(other.rows_);
    std::swap(n_levels_, other.n_levels_);
  }

 private:
  std::vector<cv::Mat> levels_;
  std::vector<int> rows_;  ///< horizontally filtered and decimated rows of the level being reduced
  int n_levels_ = 0;
};

struct KltResult {
  Vec2 position_px = Vec2::Zero();  ///< position in the current frame (the guess if lost early)
  LossReason reason = LossReason::none;
  int iterations = 0;               ///< at the finest level
  double residual = 0.0;            ///< RMS of I - J over the window at the end, grey levels
  double min_eigen = 0.0;           ///< lambda_min of G/|W| at the finest level, (grey/px)^2
  bool tracked() const { return reason == LossReason::none; }
};

/// Tracks single features; holds the window buffers so that tracking allocates nothing.
class KltTracker {
 public:
  /// Precondition: options.validate() is empty.
  explicit KltTracker(const KltOptions& options);
  /// Tracks the feature at prev_px of `prev` into `cur`, starting from guess_px. Both pyramids
  /// must have at least options.levels levels and the same size.
  KltResult track(const Pyramid& prev, const Pyramid& cur, const Vec2& prev_px, const Vec2& guess_px);
  const KltOptions& options() const { return options_; }

 private:
  KltOptions options_;
  std::vector<float> padded_, t_, tu_, tv_, j_;
};

}  // namespace seahold::tracking
