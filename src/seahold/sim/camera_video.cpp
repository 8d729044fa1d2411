#include "seahold/sim/camera_video.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "seahold/io/atomic_file.hpp"

namespace seahold::sim {

CameraVideo::CameraVideo(const std::filesystem::path& path, double fps, cv::Size size)
    : path_(path), partial_(path.parent_path() / (path.stem().string() + ".partial.mp4")) {
  io::refuseSymlink(path_);
  // A fresh regular file under the partial name, so the encoder never writes through a link.
  ::close(io::createExclusive(partial_));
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
  ++frames_;
}

void CameraVideo::close() {
  writer_.release();
  struct stat st {};
  if (::lstat(partial_.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw io::IoError("cannot write " + partial_.string() + ": the video file is missing after closing");
  if (frames_ > 0) {
    if (st.st_size <= 0) throw io::IoError("cannot write " + partial_.string() + ": the video file is empty");
    // Read it back: a truncated MP4 (no index at its end) does not open or reports fewer frames.
    cv::VideoCapture check(partial_.string(), cv::CAP_FFMPEG);
    const double n = check.isOpened() ? check.get(cv::CAP_PROP_FRAME_COUNT) : 0.0;
    if (!check.isOpened() || std::lround(n) < frames_)
      throw io::IoError("cannot write " + partial_.string() + ": the video reads back with " +
                        std::to_string(std::lround(n)) + " of " + std::to_string(frames_) +
                        " frames (disk full or file-size limit?)");
  }
  io::refuseSymlink(path_);
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw io::IoError("cannot rename " + partial_.string() + ": " + ec.message());
}

}  // namespace seahold::sim
