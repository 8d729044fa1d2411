// seahold track INPUT --out DIR [--features N] [--selection-block B] [--min-distance D] [--grid G] [--window W] [--levels L] [--x84 on|off]
//                              [--camera FILE] [--photometric]
// Runs the chapter 5 tracker and the homography estimation on real footage: a video file or a
// folder of images (any format OpenCV reads). Writes, each atomically (temporary name, then
// rename):
//   tracks.csv   frame,id,u,v,status,reason            one row per frame and feature
//   motion.csv   frame,n_tracked,h11..h33 (pixel homography first -> this frame, h33 = 1),
//                roll_deg,pitch_deg,yaw_deg (cRd), t_over_d_x..z (ctd/d), n_x..n_z (n_d),
//                z_over_zstar (at the centroid of the tracked features); empty fields when
//                fewer than 4 features remain or the estimate fails
//   overlay.mp4  the frames with tracked features (green), their desired positions (blue) and
//                lost features (red)
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include "commands.hpp"
#include "seahold/io/camera_file.hpp"
#include "seahold/io/image_file.hpp"
#include "seahold/camera/pinhole.hpp"
#include "seahold/core/error.hpp"
#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::app {

namespace {

namespace fs = std::filesystem;

struct TrackArgs {
  std::string input;
  std::string out;
  // Selection defaults as tracker.* in data/scenarios/defaults.yaml (measured, bench_tracker).
  int features = 60;
  int selection_block = 5;
  double min_distance = 10.0;
  int grid = 4;
  int window = 21;
  int levels = 1;
  std::string x84 = "on";
  std::string camera_file;
  bool photometric = false;
  double max_mpixel = 64.0;  ///< larger frames are refused from their headers
};

/// Frames of a video file or of a folder of images, converted to 8-bit grey.
class FrameSource {
 public:
  FrameSource(const fs::path& input, std::uint64_t max_pixels) : input_(input) {
    // stat, not open: a FIFO or a device is refused without blocking on it.
    struct stat st {};
    if (::stat(input.c_str(), &st) != 0) {
      if (errno == ELOOP) throw InputError(input.string(), "INPUT", "a symbolic link loop", "a video file or folder of images");
      throw InputError(input.string(), "INPUT", input.string(), "an existing video file or folder of images");
    }
    if (S_ISDIR(st.st_mode)) {
      std::error_code ec;
      for (fs::directory_iterator it(input, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code entry_ec;
        if (it->is_regular_file(entry_ec) && it->file_size(entry_ec) > 0 && !entry_ec &&
            cv::haveImageReader(it->path().string())) {
          files_.push_back(it->path());
        }
      }
      if (ec) throw InputError(input.string(), "INPUT", ec.message(), "a readable folder of images");
      std::sort(files_.begin(), files_.end());
      if (files_.empty()) throw InputError(input.string(), "INPUT", input.string(), "a folder holding images OpenCV can read");
      // Every header before any decoding: a frame that claims too many pixels is refused up front.
      for (const auto& f : files_) io::checkImageFile(f, "INPUT", max_pixels);
      return;
    }
    if (!S_ISREG(st.st_mode)) throw InputError(input.string(), "INPUT", "not a regular file", "a video file or folder of images");
    if (st.st_size == 0) throw InputError(input.string(), "INPUT", "a zero-length file", "a video file or an image");
    if (cv::haveImageReader(input.string())) {
      io::checkImageFile(input, "INPUT", max_pixels);
      files_.push_back(input);
      return;
    }
    if (!video_.open(input.string()) || !video_.isOpened()) {
      throw InputError(input.string(), "INPUT", input.string(), "a video file or an image OpenCV can read");
    }
    const double w = video_.get(cv::CAP_PROP_FRAME_WIDTH), h = video_.get(cv::CAP_PROP_FRAME_HEIGHT);
    if (!(w * h <= static_cast<double>(max_pixels)))
      throw InputError(input.string(), "INPUT", fmt::format("{} x {} px frames", w, h),
                       fmt::format("frames of at most {} pixels (--max-mpixel)", max_pixels));
    announced_ = static_cast<int>(video_.get(cv::CAP_PROP_FRAME_COUNT));
    const double fps = video_.get(cv::CAP_PROP_FPS);
    if (fps > 0.0 && std::isfinite(fps)) fps_ = fps;
  }

  /// The next frame, or nullopt at the end; `end_` then says why if it ended abnormally. A
  /// frame the decoder throws on (OpenCV's assertions, no memory) ends the sequence there.
  std::optional<cv::Mat> next() {
    try {
      return decodeNext();
    } catch (const cv::Exception& e) {
      end_ = fmt::format("{} could not be decoded ({})", frameName(index_), e.msg);
    } catch (const std::bad_alloc&) {
      end_ = fmt::format("{} could not be decoded (out of memory)", frameName(index_));
    }
    return std::nullopt;
  }

  double fps() const { return fps_; }
  const std::string& end() const { return end_; }
  std::string frameName(int i) const {
    return files_.empty() || i >= static_cast<int>(files_.size()) ? fmt::format("frame {}", i)
                                                                  : files_[static_cast<std::size_t>(i)].filename().string();
  }

 private:
  std::optional<cv::Mat> decodeNext() {
    cv::Mat raw;
    if (video_.isOpened()) {
      if (!video_.read(raw) || raw.empty()) {
        if (announced_ > 0 && index_ < announced_) {
          end_ = fmt::format("the video ended after {} frames of the {} it announced", index_, announced_);
        }
        return std::nullopt;
      }
    } else {
      if (index_ >= static_cast<int>(files_.size())) return std::nullopt;
      const fs::path& file = files_[static_cast<std::size_t>(index_)];
      raw = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
      if (raw.empty()) {
        end_ = fmt::format("{} could not be read", file.string());
        return std::nullopt;
      }
    }
    ++index_;
    return toGrey(raw);
  }

  cv::Mat toGrey(const cv::Mat& raw) {
    cv::Mat grey;
    if (raw.channels() == 3) cv::cvtColor(raw, grey, cv::COLOR_BGR2GRAY);
    else if (raw.channels() == 4) cv::cvtColor(raw, grey, cv::COLOR_BGRA2GRAY);
    else grey = raw;
    if (grey.depth() == CV_8U) return grey;
    cv::Mat out;
    if (grey.depth() == CV_16U) {
      if (!warned_depth_) spdlog::warn("seahold track: 16-bit images, converted to 8 bits (divided by 256)");
      grey.convertTo(out, CV_8U, 1.0 / 256.0);
    } else {
      double lo = 0, hi = 0;
      cv::minMaxLoc(grey, &lo, &hi);
      if (!warned_depth_) spdlog::warn("seahold track: images of depth {} rescaled from [{}, {}] to 8 bits", grey.depth(), lo, hi);
      grey.convertTo(out, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0, hi > lo ? -255.0 * lo / (hi - lo) : 0.0);
    }
    warned_depth_ = true;
    return out;
  }

  fs::path input_;
  std::vector<fs::path> files_;
  cv::VideoCapture video_;
  int index_ = 0;
  int announced_ = 0;
  double fps_ = 10.0;
  bool warned_depth_ = false;
  std::string end_;
};

/// --camera FILE (io::loadCameraFile: every key required, sizes 16 to 8192 px), or table 5.1.
camera::Intrinsics loadCamera(const std::string& file) {
  if (file.empty()) return camera::Intrinsics{};
  return io::loadCameraFile(file);
}

std::string fixed(double v) { return fmt::format("{:.6g}", v); }

/// One row of motion.csv after the frame and n_tracked columns (empty fields if no estimate).
std::string motionFields(const tracking::Tracker& tracker, const camera::Intrinsics& K, Rng& rng,
                         geometry::PlanarMotionEstimator& estimator) {
  constexpr int kFields = 9 + 3 + 3 + 3 + 1;
  const std::string empty = std::string(kFields - 1, ',');
  std::vector<Vec2> m_d, m_c;
  for (const auto& f : tracker.features()) {
    if (!f.tracked()) continue;
    m_d.push_back(camera::normalisedFromPixel(K, f.first_px));
    m_c.push_back(camera::normalisedFromPixel(K, f.position_px));
  }
  if (m_d.size() < 4) return empty;
  const auto fit = estimator.fitHomography(m_d, m_c, rng);  // RANSAC (R3.6)
  if (!fit) return empty;
  const Mat3& H = fit->H;
  Mat3 Hp = K.A() * H * K.Ainv();
  if (std::abs(Hp(2, 2)) < 1e-12) return empty;
  Hp /= Hp(2, 2);
  std::string row;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) row += (row.empty() ? "" : ",") + fixed(Hp(r, c));
  // The depth ratio at the centroid of the tracked features, transferred by H.
  Vec2 centroid_d = Vec2::Zero();
  for (const Vec2& m : m_d) centroid_d += m;
  centroid_d /= static_cast<double>(m_d.size());
  const auto est = estimator.decompose(*fit, m_d, centroid_d, std::nullopt);
  if (!est) return row + std::string(kFields - 9, ',');
  const geometry::PlanarMotion& motion = est->motion;
  const Vec3 rpy_deg = rpyFromRotation(motion.cRd) * (180.0 / M_PI);
  for (int i = 0; i < 3; ++i) row += "," + fixed(rpy_deg(i));
  for (int i = 0; i < 3; ++i) row += "," + fixed(motion.ctd_over_d(i));
  for (int i = 0; i < 3; ++i) row += "," + fixed(motion.n_d(i));
  row += "," + fixed(est->Z_ratio);
  return row;
}

void drawOverlay(const cv::Mat& grey, const tracking::Tracker& tracker, int frame, cv::Mat& bgr) {
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  const int h = tracker.options().window / 2;
  for (const auto& f : tracker.features()) {
    const cv::Point2d p(f.position_px.x(), f.position_px.y());
    const cv::Point2d d(f.first_px.x(), f.first_px.y());
    if (f.tracked()) {
      cv::drawMarker(bgr, d, {255, 128, 0}, cv::MARKER_CROSS, 8, 1);
      cv::line(bgr, d, p, {255, 128, 0}, 1);
      cv::rectangle(bgr, p - cv::Point2d(h, h), p + cv::Point2d(h, h), {0, 200, 0}, 1);
    } else {
      cv::drawMarker(bgr, p, {0, 0, 255}, cv::MARKER_TILTED_CROSS, 10, 2);
    }
  }
  cv::putText(bgr, fmt::format("frame {}  tracked {}", frame, tracker.summary().n_tracked), {8, 20},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 255, 255}, 1);
}

void trackCommand(const TrackArgs& a) {
  if (a.x84 != "on" && a.x84 != "off") throw InputError("command line", "--x84", a.x84, "on or off");
  const tracking::TrackerOptions options{.max_features = a.features,
                                         .window = a.window,
                                         .levels = a.levels,
                                         .selection_block = a.selection_block,
                                         .min_distance = a.min_distance,
                                         .grid = a.grid,
                                         .x84 = a.x84 == "on",
                                         .photometric_normalisation = a.photometric};
  if (const auto problem = options.validate()) throw InputError("command line", "tracker options", "", *problem);
  const camera::Intrinsics K = loadCamera(a.camera_file);
  if (!(a.max_mpixel > 0 && a.max_mpixel <= 1024))
    throw InputError("command line", "--max-mpixel", fmt::format("{}", a.max_mpixel), "a limit in (0, 1024] Mpixel");
  FrameSource source{fs::path(a.input), static_cast<std::uint64_t>(a.max_mpixel * 1e6)};
  const fs::path out = a.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError("command line", "--out", a.out, "a folder that can be created (" + ec.message() + ")");

  auto first = source.next();
  if (!first) throw InputError(a.input, "INPUT", a.input, "at least one readable frame" + (source.end().empty() ? "" : " (" + source.end() + ")"));
  tracking::Tracker tracker(options);
  if (tracker.start(*first).n_tracked == 0) {
    throw InputError(a.input, "first frame", fmt::format("{}x{}", first->cols, first->rows),
                     "an image with texture to track (no feature passed the Shi-Tomasi test)");
  }
  if (first->cols != K.width || first->rows != K.height) {
    spdlog::warn("seahold track: frames are {}x{} but the camera is calibrated for {}x{}", first->cols, first->rows,
                 K.width, K.height);
  }
  spdlog::info("seahold track: {} features selected in {}; writing {}", tracker.summary().n_tracked, source.frameName(0),
               out.string());

  io::AtomicFile tracks(out / "tracks.csv");
  io::AtomicFile motion(out / "motion.csv");
  tracks.write("frame,id,u,v,status,reason\n");
  motion.write(
      "frame,n_tracked,h11,h12,h13,h21,h22,h23,h31,h32,h33,roll_deg,pitch_deg,yaw_deg,t_over_d_x,t_over_d_y,"
      "t_over_d_z,n_x,n_y,n_z,z_over_zstar\n");
  const fs::path video_tmp = out / "overlay.partial.mp4";  // created afresh: never a planted link
  ::close(io::createExclusive(video_tmp));
  cv::VideoWriter video(video_tmp.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), source.fps(), first->size(), true);
  if (!video.isOpened()) {
    spdlog::warn("seahold track: cannot open an mp4v video writer; no overlay.mp4");
    fs::remove(video_tmp, ec);
  }

  Rng rng = Rng::stream(0, "track-homography");
  geometry::PlanarMotionEstimator estimator({.robust = true, .n_star = Vec3::UnitZ()});
  cv::Mat bgr;
  std::string end;
  int frame = 0;
  auto record = [&](const cv::Mat& grey) {
    std::string rows;
    for (const auto& f : tracker.features()) {
      rows += fmt::format("{},{},{:.4f},{:.4f},{},{}\n", frame, f.id, f.position_px.x(), f.position_px.y(),
                          tracking::toString(f.status), tracking::toString(f.reason));
    }
    tracks.write(rows);
    motion.write(fmt::format("{},{},{}\n", frame, tracker.summary().n_tracked, motionFields(tracker, K, rng, estimator)));
    if (video.isOpened()) {
      drawOverlay(grey, tracker, frame, bgr);
      video.write(bgr);
    }
  };
  record(*first);
  while (true) {
    if (stopRequested()) {
      end = "interrupted";
      break;
    }
    auto next = source.next();
    if (!next) {
      end = source.end();
      break;
    }
    if (next->size() != tracker.imageSize()) {
      end = fmt::format("{} is {}x{}, the first frame was {}x{}: the sequence stops there", source.frameName(frame + 1),
                        next->cols, next->rows, tracker.imageSize().width, tracker.imageSize().height);
      break;
    }
    ++frame;
    tracker.track(*next);
    record(*next);
    if (tracker.summary().n_tracked == 0) {
      end = fmt::format("every feature was lost by frame {}", frame);
      break;
    }
  }
  tracks.commit();
  motion.commit();
  if (video.isOpened()) {
    video.release();
    io::refuseSymlink(out / "overlay.mp4");
    fs::rename(video_tmp, out / "overlay.mp4", ec);
    if (ec) spdlog::warn("seahold track: cannot rename {}: {}", video_tmp.string(), ec.message());
  }
  if (!end.empty()) spdlog::warn("seahold track: stopped: {}", end);
  int lost[5] = {0, 0, 0, 0, 0};
  for (const auto& f : tracker.features()) ++lost[static_cast<int>(f.reason)];
  spdlog::info("seahold track: {} frames; {} of {} features tracked to the end; lost: left_image {}, diverged {}, "
               "low_texture {}, x84_outlier {}",
               frame + 1, lost[0], tracker.features().size(), lost[1], lost[2], lost[3], lost[4]);
}

}  // namespace

void registerTrackCommand(CLI::App& app) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* cmd = app.add_subcommand("track", "track features and estimate the homography on a video or a folder of images");
  cmd->add_option("INPUT", args->input, "video file or folder of images")->required();
  cmd->add_option("--out", args->out, "output folder (tracks.csv, motion.csv, overlay.mp4)")->required();
  cmd->add_option("--features", args->features, "number of features to select (R4.1)")->capture_default_str();
  cmd->add_option("--window", args->window, "odd window size, 7 to 25 (R4.4)")->capture_default_str();
  cmd->add_option("--selection-block", args->selection_block, "odd Shi-Tomasi scoring block, 3 to the window")
      ->capture_default_str();
  cmd->add_option("--min-distance", args->min_distance, "px between two selected features")->capture_default_str();
  cmd->add_option("--grid", args->grid, "at most features/grid^2 features in each of grid x grid cells; 0 = off")
      ->capture_default_str();
  cmd->add_option("--levels", args->levels, "pyramid levels, 1 = single resolution (R4.5)")->capture_default_str();
  cmd->add_option("--x84", args->x84, "affine consistency monitor with X84: on|off (R4.3)")->capture_default_str();
  cmd->add_option("--camera", args->camera_file, "camera YAML: alpha_x, alpha_y, skew, x0, y0, width, height (default table 5.1)");
  cmd->add_flag("--photometric", args->photometric, "photometric normalisation per window (R4.6)");
  cmd->add_option("--max-mpixel", args->max_mpixel, "refuse frames larger than this, Mpixel (read from the headers)")
      ->capture_default_str();
  cmd->callback([args] {
    // OpenCV's assertions and allocation failures on this input are input errors, not bugs.
    try {
      trackCommand(*args);
    } catch (const cv::Exception& e) {
      throw InputError(args->input, "INPUT", e.msg, "frames OpenCV can process");
    } catch (const std::bad_alloc&) {
      throw InputError(args->input, "INPUT", "out of memory", "smaller frames (--max-mpixel)");
    }
  });
}

}  // namespace seahold::app
