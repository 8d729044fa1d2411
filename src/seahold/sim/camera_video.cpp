#include "seahold/sim/camera_video.hpp"

#include <opencv2/imgproc.hpp>

#include "seahold/io/atomic_file.hpp"

namespace seahold::sim {

CameraVideo::CameraVideo(const std::filesystem::path& path, double fps, cv::Size size)
    : path_(path), partial_(path.parent_path() / (path.stem().string() + ".partial.mp4")) {
  writer_.open(partial_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size, true);
  if (!writer_.isOpened()) throw io::IoError("cannot open a video writer for " + partial_.string());
}

void CameraVideo::add(const cv::Mat& grey, const Correspondences& obs) {
  cv::cvtColor(grey, colour_, cv::COLOR_GRAY2BGR);
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const cv::Point2d star(obs.pixel_star[i].x(), obs.pixel_star[i].y());
    const cv::Point2d now(obs.pixel[i].x(), obs.pixel[i].y());
    cv::drawMarker(colour_, star, {255, 128, 0}, cv::MARKER_CROSS, 8, 1);
    if (obs.visible[i]) cv::circle(colour_, now, 5, {0, 220, 0}, 1, cv::LINE_AA);
    else cv::drawMarker(colour_, now, {0, 0, 255}, cv::MARKER_TILTED_CROSS, 10, 2);
  }
  writer_.write(colour_);
}

void CameraVideo::close() {
  writer_.release();
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw io::IoError("cannot rename " + partial_.string() + ": " + ec.message());
}

}  // namespace seahold::sim
