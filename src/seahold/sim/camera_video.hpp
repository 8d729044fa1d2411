#pragma once
// camera.mp4 of an image run: each frame with its tracked features (green), their desired
// positions (blue crosses) and lost ones (red), like the thesis's fig. 7.9 snapshots. Written to
// camera.partial.mp4 (created afresh, never through a symbolic link) and renamed on close()
// only once verified: the encoder's writes are not checked by OpenCV, so close() stats the file
// and reads it back, and a file that does not open or holds fewer frames than were written (a
// full disk, a file-size limit) throws io::IoError. An interrupted or failed run leaves no
// video that looks whole.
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
  long frames_ = 0;
};

}  // namespace seahold::sim
