#pragma once
// The gate every homography passes before it is written or used (loud failure): a fit from a
// degenerate or ill-conditioned set of correspondences is refused with its reason, never output.
//
// Co-ordinates: PIXELS (the gate speaks of image area and of the tracker's basin, both pixel
// quantities); H maps reference (desired) pixels to current pixels, p_c ~ H p_d. The tests, in
// order, on the inliers (p_d[i], p_c[i]) of the fit:
//   1. too_few_inliers      n < min_inliers (4 points fit any H exactly: no redundancy);
//   2. too_little_spread    area of the convex hull of the inliers, in the current image and in
//                           the reference image, below min_hull_fraction of the image area, or
//                           the centred inlier cloud nearly collinear (sigma_min / sigma_max of
//                           its 2 x 2 scatter below min_aspect): a homography fitted to a cluster
//                           or a line extrapolates badly over the rest of the image;
//   3. ill_conditioned      kappa = sigma_1 / sigma_8 of the Hartley-normalised DLT system
//                           (4.15, 4.31) above max_condition: its null vector is poorly defined;
//   4. inconsistent_motion  with a previous accepted H_prev, max_i |pi(H p_d[i]) - pi(H_prev p_d[i])|
//                           above basin_px x frames_since_previous: the features cannot have moved
//                           further than the tracker's basin per frame.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "seahold/core/types.hpp"

namespace seahold::geometry {

/// Why no homography was output for a frame (the no_estimate reason of motion.csv and of
/// timeseries.csv, whose code is the enumerator's value).
enum class NoEstimateReason {
  None = 0,
  TooFewFeatures = 1,      ///< fewer than 4 tracked features
  FitFailed = 2,           ///< the (robust) fit itself failed: degenerate system, too few inliers for RANSAC
  TooFewInliers = 3,
  TooLittleSpread = 4,
  IllConditioned = 5,
  InconsistentMotion = 6,
  FrameUnusable = 7,       ///< the frame could not be used (size changed, no texture)
  Decomposition = 8,       ///< the homography passed but its decomposition failed (no valid solution)
};

/// Snake-case name, e.g. "too_little_spread"; "" for None.
std::string_view toString(NoEstimateReason reason);

struct HomographyQualityOptions {
  int min_inliers = 6;              ///< >= 4
  double min_hull_fraction = 0.005; ///< (0, 1): convex hull of the inliers / image area
  double min_aspect = 0.05;         ///< (0, 1]: sigma_min / sigma_max of the centred inlier cloud
  double max_condition = 1e5;       ///< > 1: kappa of the normalised DLT system
  double basin_px = 0.0;            ///< >= 0; 0: no motion-consistency test
  std::optional<std::string> validate() const;
};

/// What the gate measured, and its verdict.
struct HomographyQuality {
  int num_inliers = 0;
  double hull_fraction = 0.0;       ///< the smaller of the two images' hull fractions
  double aspect = 0.0;
  double condition = 0.0;           ///< kappa (infinite when sigma_8 = 0)
  double motion_change_px = 0.0;    ///< 0 without a previous H
  NoEstimateReason reason = NoEstimateReason::None;
  std::string message;              ///< one sentence when refused
  bool ok() const { return reason == NoEstimateReason::None; }
};

/// Area of the convex hull of the points (monotone chain); 0 for fewer than 3 or collinear.
double convexHullArea(std::span<const Vec2> points);

/// kappa = sigma_1 / sigma_8 of the 2n x 9 DLT system (4.31) of the Hartley-normalised (4.15)
/// correspondences; +infinity for a degenerate set (n < 4, coincident points). Precondition:
/// equal sizes.
double dltConditionNumber(std::span<const Vec2> p_d, std::span<const Vec2> p_c);

/// Applies the tests above to the inliers p_d <-> p_c (pixels) of H in an image of
/// width x height pixels. H_prev: the last accepted homography, frames_since_previous >= 1 frames
/// ago. Non-finite input is refused (FitFailed).
HomographyQuality checkHomography(const Mat3& H, std::span<const Vec2> p_d, std::span<const Vec2> p_c, int width,
                                  int height, const HomographyQualityOptions& options,
                                  const std::optional<Mat3>& H_prev = std::nullopt, int frames_since_previous = 1);

}  // namespace seahold::geometry
