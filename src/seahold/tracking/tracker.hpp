#pragma once
// The chapter 5 feature tracker: Shi-Tomasi selection (R4.1) in the first frame, translational
// tracking (5.7) between consecutive frames (R4.2), optionally pyramidal (R4.5), and the
// consistency monitor (R4.3): an affine fit (5.2-5.6) of each feature's first-frame window to
// the current frame, whose residuals go through the X84 rule (k = 5.2 MADs); outliers are
// dropped. Every lost feature keeps the reason it was lost (feature.hpp).
//
// Reference registration (reference_registration = true, the default): the frame-to-frame
// estimate is only the prediction; each feature is then registered against its REFERENCE
// window (the first frame's, warped by the affine fit A of the monitor), first with A fixed
// (translational, (5.7)) and then with A free (affine, (5.6)). The affine position is taken
// when it explains the window significantly better than the translational one (its mean
// square residual lower by more than affine_gain, relative), else the translational one: on
// windows where the extra four parameters only fit noise or slide along repeated edges, the
// translational position is kept. Positions are thus tied to the reference image and do not
// drift. X84 judges converged registrations only, and drops a feature after x84_frames
// consecutive outlier frames.
//
// The loop's API: reacquire() adds features where coverage is thin, registering each one
// directly against the stored reference image; relocate() restarts every feature from a
// homography after a drop-out. Feature::first_px (the desired position) never changes.
//
// Steady state (track()) allocates nothing: the two pyramids swap their storage every frame,
// windows and templates are sized at start(), gradients are computed inside windows only.
// reacquire() allocates the templates of the features it admits.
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
  int levels = 3;               ///< pyramid levels (R4.5); 1 = the thesis's tracker
  int selection_block = 3;      ///< odd side of the Shi-Tomasi scoring block, 3..window (selection.hpp)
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
  bool photometric_normalisation = true;  ///< gain + offset per window (R4.6); false = the thesis's
  /// Register against the reference window (header comment); false = the thesis's tracker, whose
  /// positions come from frame-to-frame tracking alone and the monitor only judges.
  bool reference_registration = true;
  int reference_max_iterations = 10;  ///< of each registration against the reference per frame
  /// The affine position is used when its mean square residual is below (1 - affine_gain) times
  /// the translational one's.
  double affine_gain = 0.1;
  int x84_frames = 3;           ///< consecutive outlier frames before X84 drops a feature (1 = the thesis)
  int reacquire_below = 0;      ///< reacquire() adds features when fewer are tracked; 0 = never
  /// reacquire() and relocate() admit a registration only below this residual (consistency.hpp)
  double admit_max_residual = 0.3;

  /// Empty when valid, else a sentence naming the field, its value and what is expected.
  std::optional<std::string> validate() const;
  SelectionOptions selection() const;
  KltOptions klt() const;
  AffineFitOptions affine() const;
};

/// seahold's perception as `seahold track` and data/scenarios/defaults.yaml configure it (the
/// selection measured with bench_tracker, the rest with the tracker study): 60 features scored
/// on a 5 px block, at most 4 per cell of a 4 x 4 grid, 3 pyramid levels, photometric
/// normalisation, registration against the reference windows, X84 over 3 frames, re-acquisition
/// below 30 features. TrackerOptions{} keeps the thesis's selection (20 features scored over
/// the window) for the chapter 5 experiments.
TrackerOptions recommendedTrackerOptions();

struct FrameSummary {
  int frame = 0;           ///< 0 for the first frame
  int n_tracked = 0;       ///< features still tracked after this frame
  int n_lost = 0;          ///< features lost in this frame
  int n_reacquired = 0;    ///< features admitted by reacquire() since this frame's track()
  bool relocated = false;  ///< relocate() succeeded on this frame
  X84Result x84;           ///< the rule applied in this frame (applied = false when off)
};

class Tracker {
 public:
  /// Throws seahold::InputError when options.validate() fails.
  explicit Tracker(const TrackerOptions& options);

  /// Selects up to max_features features in the first frame (CV_8UC1), stores it (and its
  /// pyramid) as the reference image and resets all state.
  /// A frame without texture gives n_tracked = 0.
  const FrameSummary& start(const cv::Mat& first);
  /// Tracks the features into the next frame. Preconditions: start() was called; the frame is
  /// CV_8UC1 and of the first frame's size (check with imageSize()).
  const FrameSummary& track(const cv::Mat& frame);

  /// When fewer than options.reacquire_below features are tracked, selects new features in
  /// `frame` (the frame last given to track(), CV_8UC1, of the first frame's size) away from the
  /// tracked ones, up to max_features tracked in all. Each is given its reference position by
  /// mapping it through H_cur_ref^-1 and registering its window (affinely, with the local
  /// Jacobian of H as the start) directly against the stored reference image; it is admitted
  /// only when that registration converges and its reference window then registers back onto
  /// `frame` within one pixel with a residual under admit_max_residual and this frame's X84
  /// threshold. H_cur_ref maps reference pixels to current pixels. Returns the number admitted
  /// (also in summary().n_reacquired); 0 when H is not finite or not invertible.
  int reacquire(const cv::Mat& frame, const Mat3& H_cur_ref);

  /// Restarts tracking after a drop-out from a homography H_cur_ref (reference pixels to
  /// `frame`'s pixels, e.g. from a descriptor-based relocaliser): every feature is predicted at
  /// H_cur_ref x_ref with the local Jacobian of H as its window's warp and registered against its
  /// reference window. When at least 4 converge, those are tracked from `frame` on (the next
  /// track() tracks from it) and the others are lost with reason not_relocated; returns true.
  /// Otherwise returns false and changes nothing.
  bool relocate(const cv::Mat& frame, const Mat3& H_cur_ref);

  /// The reference (first) image given to start().
  const cv::Mat& referenceImage() const { return reference_.level(0); }

  const std::vector<Feature>& features() const { return features_; }
  const TrackerOptions& options() const { return options_; }
  const FrameSummary& summary() const { return summary_; }
  cv::Size imageSize() const { return size_; }
  bool started() const { return started_; }

 private:
  void lose(Feature& f, LossReason reason);
  /// Registers template t against `current` from its stored warp: translational with A fixed,
  /// then affine; leaves t at the chosen warp. Returns the chosen fit (inside = false when the
  /// window left the image).
  AffineFitResult registerToReference(const cv::Mat& current, AffineTemplate& t, Feature& f);
  int countTracked() const;

  TrackerOptions options_;
  KltTracker klt_;
  FeatureSelector selector_;
  Pyramid prev_, cur_, reference_;
  std::vector<Feature> features_;
  std::vector<AffineTemplate> templates_;
  std::vector<double> residuals_, scratch_;
  std::vector<int> monitored_;
  std::vector<Vec2> existing_;  ///< reacquire(): the tracked positions
  struct Warp {
    Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
    Vec2 d = Vec2::Zero();
    double residual = 0.0;
    bool ok = false;
  };
  std::vector<Warp> candidates_;  ///< relocate()'s registrations, kept until it decides
  AffineFitOptions translation_options_, affine_options_;
  int next_id_ = 0;
  FrameSummary summary_;
  cv::Size size_;
  bool started_ = false;
};

}  // namespace seahold::tracking
