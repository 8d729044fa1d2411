#pragma once
// The chapter 5 feature tracker: Shi-Tomasi selection (R4.1) in the first frame, translational
// tracking (5.7) between consecutive frames (R4.2), optionally pyramidal (R4.5), and the
// consistency monitor (R4.3): an affine fit (5.2-5.6) of each feature's first-frame window to
// the current frame, whose residuals go through the X84 rule (k = 5.2 MADs); outliers are
// dropped. Every lost feature keeps the reason it was lost (feature.hpp).
//
// Steady state allocates nothing: the two pyramids swap their storage every frame, windows
// and templates are sized at start(), gradients are computed inside windows only.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "seahold/tracking/consistency.hpp"
#include "seahold/tracking/feature.hpp"
#include "seahold/tracking/klt.hpp"
#include "seahold/tracking/selection.hpp"
#include "seahold/tracking/x84.hpp"

namespace seahold::tracking {

struct TrackerOptions {
  int max_features = 20;        ///< N of R4.1 (20 in the thesis; tracker.features = 60 in scenarios and track)
  int window = 21;              ///< odd, 7..25 px (R4.4); 13 in the ch. 5 experiments
  int levels = 1;               ///< pyramid levels (R4.5); 1 = the thesis's tracker
  int selection_block = 0;      ///< odd Shi-Tomasi scoring block, 3..window (selection.hpp); 0: the window (the thesis)
  double min_distance = 10.0;   ///< px between two selected features
  int grid = 0;                 ///< > 0: at most per_cell features in each of grid x grid cells; 0: off (the thesis)
  int per_cell = 0;             ///< 0: ceil(max_features / grid^2)
  double quality_level = 0.01;  ///< selection threshold relative to the best lambda_min
  double min_eigen = 5.0;       ///< (grey/px)^2: below it a window has no texture
  int max_iterations = 20;      ///< of (5.7), per level
  double epsilon_px = 0.01;     ///< convergence of (5.7), px
  double max_residual = 40.0;   ///< RMS grey levels between consecutive windows: above it, diverged
  bool x84 = true;              ///< run the consistency monitor (R4.3)
  double x84_k = 5.2;           ///< k of the X84 rule, in MADs
  double x84_min_mad = 0.02;    ///< floor on the MAD of the (dimensionless) affine residuals
  int affine_max_iterations = 2;     ///< of the affine fit per frame: warm-started, it converges over frames
  double affine_epsilon_px = 0.05;   ///< affine fit stops when the window corners move less, px
  bool photometric_normalisation = false;  ///< gain + offset per window (R4.6)

  /// Empty when valid, else a sentence naming the field, its value and what is expected.
  std::optional<std::string> validate() const;
  SelectionOptions selection() const;
  KltOptions klt() const;
  AffineFitOptions affine() const;
};

struct FrameSummary {
  int frame = 0;           ///< 0 for the first frame
  int n_tracked = 0;       ///< features still tracked after this frame
  int n_lost = 0;          ///< features lost in this frame
  X84Result x84;           ///< the rule applied in this frame (applied = false when off)
};

class Tracker {
 public:
  /// Throws seahold::InputError when options.validate() fails.
  explicit Tracker(const TrackerOptions& options);

  /// Selects up to max_features features in the first frame (CV_8UC1) and resets all state.
  /// A frame without texture gives n_tracked = 0.
  const FrameSummary& start(const cv::Mat& first);
  /// Tracks the features into the next frame. Preconditions: start() was called; the frame is
  /// CV_8UC1 and of the first frame's size (check with imageSize()).
  const FrameSummary& track(const cv::Mat& frame);

  const std::vector<Feature>& features() const { return features_; }
  const TrackerOptions& options() const { return options_; }
  const FrameSummary& summary() const { return summary_; }
  cv::Size imageSize() const { return size_; }
  bool started() const { return started_; }

 private:
  void lose(Feature& f, LossReason reason);

  TrackerOptions options_;
  KltTracker klt_;
  FeatureSelector selector_;
  Pyramid prev_, cur_;
  std::vector<Feature> features_;
  std::vector<AffineTemplate> templates_;
  std::vector<double> residuals_, scratch_;
  std::vector<int> monitored_;
  FrameSummary summary_;
  cv::Size size_;
  bool started_ = false;
};

}  // namespace seahold::tracking
