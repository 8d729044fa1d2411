#pragma once
// A tracked image feature and the reasons a feature can be lost.
//
// Positions are in pixels of the image they belong to: u along the columns, v down the rows,
// with the centre of the top-left pixel at (0, 0) (OpenCV's convention).
#include <string_view>

#include "seahold/core/types.hpp"

namespace seahold::tracking {

/// Why a feature stopped being tracked. Every lost feature carries exactly one reason, the
/// first one that applied; `none` while it is tracked.
enum class LossReason {
  none,         ///< still tracked
  left_image,   ///< its window (or a bilinear support of it) left the image
  diverged,     ///< the iterations of (5.7) did not settle, or ended on a window too unlike the last
  low_texture,  ///< min eigenvalue of G (5.7) fell below TrackerOptions::min_eigen
  x84_outlier,  ///< its residual against the reference window was rejected by the X84 rule
  not_relocated,  ///< Tracker::relocate: its window did not converge at the predicted position
};

/// Short lower-case name of a reason ("none", "left_image", ...), as written to tracks.csv.
std::string_view toString(LossReason reason);

/// Per-feature status, in the sense of OpenCV's status vector of calcOpticalFlowPyrLK.
enum class FeatureStatus { tracked, lost };

std::string_view toString(FeatureStatus status);

struct Feature {
  /// Unique over the tracker's life: 0..N-1 at selection, then increasing at each re-acquisition.
  /// It is the feature's index in Tracker::features() until reacquire() reuses the slot of a
  /// feature lost in an earlier frame.
  int id = 0;
  /// Position in the reference (first) image, the desired position of the loop: fixed for the
  /// feature's life; for a re-acquired feature, found by registration against the reference image.
  Vec2 first_px = Vec2::Zero();
  Vec2 position_px = Vec2::Zero();   ///< position in the latest frame (last known if lost)
  FeatureStatus status = FeatureStatus::tracked;
  LossReason reason = LossReason::none;
  int lost_frame = -1;               ///< index of the frame in which it was lost, -1 if tracked
  double min_eigen = 0.0;            ///< min eigenvalue of G / window area at selection, (grey/px)^2
  double residual = 0.0;             ///< affine residual vs the first frame over window contrast (consistency.hpp); 0 if not monitored
  int iterations = 0;                ///< iterations of (5.7) at the finest level in the latest frame
  bool converged = false;            ///< the latest registration against the reference window converged
  /// Tracked, not an X84 outlier this frame, and (with reference registration) this frame's fit
  /// converged: a correspondence the homography may use.
  bool usable = false;
  bool affine_position = false;      ///< the latest position is the affine fit's (else the translational one's)
  int outlier_frames = 0;            ///< consecutive frames judged an X84 outlier or not converged
  bool reacquired = false;           ///< added by Tracker::reacquire, not selected in the first frame
  int reacquired_frame = -1;         ///< frame of its re-acquisition, -1 if selected in the first frame
  bool tracked() const { return status == FeatureStatus::tracked; }
};

}  // namespace seahold::tracking
