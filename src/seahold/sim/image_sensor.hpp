#pragma once
// The chapter 5/7 sensor: the camera's rendered underwater image of the seabed at its true
// pose, and the feature tracker on it. The first frame selects the features and is the desired
// image; later frames give each feature's current position, or its loss and the reason.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "seahold/core/pose.hpp"
#include "seahold/core/random.hpp"
#include "seahold/scene/renderer.hpp"
#include "seahold/sim/correspondences.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::sim {

struct ImageSensorOptions {
  scene::RenderOptions render;
  tracking::TrackerOptions tracker;
  bool sensor_noise = true;  ///< shot + read noise and 8-bit quantisation (off: noise-free frames)
  double clear_half_width_m = 0.0;  ///< > 0: texture erased where |y_w| < this (a strip along x)
};

class ImageSensor {
 public:
  /// Builds the seabed texture (about 0.5 s for the procedural ones).
  explicit ImageSensor(const ImageSensorOptions& options);
  /// Renders the frame at wMc (time t_s moves marine snow) and tracks it.
  const Correspondences& observe(const Pose& wMc, double t_s, Rng& rng);
  const cv::Mat& frame() const { return frame_; }
  const std::vector<tracking::Feature>& features() const { return tracker_.features(); }
  const camera::Intrinsics& intrinsics() const { return options_.render.camera; }
  /// Why the most recently lost feature was lost ("" if none was lost).
  std::string lastLossReason() const;

 private:
  ImageSensorOptions options_;
  scene::Renderer renderer_;
  tracking::Tracker tracker_;
  cv::Mat frame_;
  Correspondences obs_;
};

}  // namespace seahold::sim
