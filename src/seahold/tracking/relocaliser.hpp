#pragma once
// Relocalisation after a long drop-out (the vehicle drifted out of the tracker's basin): the
// homography of the reference (desired) image to the current image from matched local
// descriptors, with no prior on the motion.
//   1. SIFT or ORB keypoints and descriptors in both images (the reference's once, at
//      setReference);
//   2. two nearest neighbours per current descriptor (L2 for SIFT, Hamming for ORB), kept when
//      the best is closer than ratio x the second (Lowe's ratio test);
//   3. H by RANSAC (cv::findHomography, ransac_px in the current image), refined on its inliers;
//   4. the validity gate: the homography-quality tests on the inliers (too few, too little
//      spread, ill-conditioned: geometry/homography_quality.hpp), then H itself: the reference
//      image's corners must map in front of the camera to a convex quadrilateral (no fold)
//      whose area is within [1/max_scale^2, max_scale^2] of the image's.
// Failure is an answer: an image of another scene, of no texture or of noise gives a
// Failure with its reason, never a homography that passed by chance.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "seahold/core/result.hpp"
#include "seahold/core/types.hpp"
#include "seahold/geometry/homography_quality.hpp"

namespace seahold::tracking {

enum class DescriptorMethod { Sift, Orb };

struct RelocaliserOptions {
  DescriptorMethod method = DescriptorMethod::Sift;
  int max_keypoints = 2000;     ///< per image
  double ratio = 0.75;          ///< Lowe's ratio test, (0, 1)
  double ransac_px = 3.0;       ///< RANSAC inlier threshold, current-image pixels, > 0
  int min_inliers = 20;         ///< the gate's minimum; matches of unrelated images reach about 10
  double min_inlier_fraction = 0.2;  ///< inliers / ratio-tested matches, [0, 1)
  double min_hull_fraction = 0.02;   ///< convex hull of the inliers / image area
  double max_condition = 1e5;        ///< of the normalised DLT system of the inliers
  double max_scale = 4.0;            ///< > 1: largest linear scale change accepted
  /// Empty when valid, else a sentence naming the field, its value and what is expected.
  std::optional<std::string> validate() const;
};

/// "sift" or "orb".
std::string_view toString(DescriptorMethod method);
/// The method named `name` ("sift" or "orb"), or nullopt.
std::optional<DescriptorMethod> descriptorMethodFromString(std::string_view name);

struct Relocalisation {
  Mat3 H_cur_ref = Mat3::Identity();  ///< reference pixels -> current pixels, h33 = 1
  int matches = 0;                    ///< after the ratio test
  int inliers = 0;
  double rms_px = 0.0;                ///< RMS transfer error of the inliers, current-image pixels
};

class Relocaliser {
 public:
  /// Throws seahold::InputError when options.validate() fails.
  explicit Relocaliser(const RelocaliserOptions& options = {});
  /// Detects and describes the reference image (8-bit grey or BGR). Precondition: not empty.
  void setReference(const cv::Mat& reference);
  bool hasReference() const { return !ref_size_.empty(); }
  /// The homography of the reference to `current` (any size), or the reason there is none:
  /// TooFewPoints (too few keypoints or matches), TooFewInliers, DegenerateConfiguration (too
  /// little spread, ill-conditioned, or a folding / implausible H), NonFiniteInput (not 8-bit).
  /// Precondition: hasReference().
  core::Result<Relocalisation> locate(const cv::Mat& current) const;
  const RelocaliserOptions& options() const { return options_; }

 private:
  void describe(const cv::Mat& image, std::vector<cv::KeyPoint>& keypoints, cv::Mat& descriptors) const;

  RelocaliserOptions options_;
  cv::Ptr<cv::Feature2D> detector_;
  std::vector<cv::KeyPoint> ref_keypoints_;
  cv::Mat ref_descriptors_;
  cv::Size ref_size_;
};

}  // namespace seahold::tracking
