#pragma once
// camera.mp4 of an image run: each frame with its tracked features (green), their desired
// positions (blue crosses) and lost ones (red), like the thesis's fig. 7.9 snapshots. Written to
// camera.partial.mp4 and renamed on close(), so an interrupted run leaves no video that looks whole.
#include <filesystem>

#include <opencv2/videoio.hpp>

#include "seahold/sim/correspondences.hpp"

namespace seahold::sim {

class CameraVideo {
 public:
  CameraVideo(const std::filesystem::path& path, double fps, cv::Size size);
  void add(const cv::Mat& grey, const Correspondences& obs);
  void close();

 private:
  std::filesystem::path path_, partial_;
  cv::VideoWriter writer_;
  cv::Mat colour_;
};

}  // namespace seahold::sim
