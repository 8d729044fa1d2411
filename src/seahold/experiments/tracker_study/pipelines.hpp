#pragma once
// The two perception pipelines of the tracker study, frame by frame: seahold's (the tracker, the
// robust homography on its usable features and re-acquisition through it, as `seahold track`
// does; without track's quality gate and relocaliser, which only refuse or restart) and the one
// a user would write with OpenCV at the
// same feature count: cv::goodFeaturesToTrack (quality 0.01, min distance 10 px, block 3) in
// frame 0, cv::calcOpticalFlowPyrLK frame to frame (21 x 21 window, 3 levels, features with
// status 0 dropped) and cv::findHomography (RANSAC, 2 px) from the frame-0 positions.
// Each gives the frame-0 -> frame-k pixel homography, or a refusal with its reason.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/random.hpp"
#include "seahold/core/types.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::experiments {

struct FrameEstimate {
  std::optional<Mat3> H;  ///< frame 0 -> this frame, pixels, H(2,2) = 1; empty when refused
  std::string refused;    ///< why there is no estimate
  int n_tracked = 0;
};

class PerceptionPipeline {
 public:
  virtual ~PerceptionPipeline() = default;
  /// Selects features in frame 0; returns how many.
  virtual int start(const cv::Mat& frame0) = 0;
  virtual FrameEstimate next(const cv::Mat& frame) = 0;
};

/// seahold's tracker with the given options; the homography as `seahold track` fits it (RANSAC
/// in normalised co-ordinates of K, R3.6).
std::unique_ptr<PerceptionPipeline> makeSeaholdPipeline(const tracking::TrackerOptions& options,
                                                        const camera::Intrinsics& K, std::uint64_t seed);
/// The OpenCV pipeline above with `features` features.
std::unique_ptr<PerceptionPipeline> makeOpenCvPipeline(int features);

}  // namespace seahold::experiments
