// seahold track INPUT --out DIR [--features N] [--selection-block B] [--min-distance D] [--grid G]
//                              [--window W] [--levels L] [--x84 on|off] [--camera FILE]
//                              [--photometric on|off] [--reference on|off] [--relocalise on|off]
//                              [--relocalise-method sift|orb] [--reacquire-below N]
// Runs the chapter 5 tracker and the homography estimation on real footage: a video file or a
// folder of images (any format OpenCV reads). Writes, each atomically (temporary name, then
// rename):
//   tracks.csv   frame,id,u,v,status,reason            one row per frame and feature
//   motion.csv   frame,n_tracked,h11..h33 (pixel homography first -> this frame, h33 = 1),
//                roll_deg,pitch_deg,yaw_deg (cRd), t_over_d_x..z (ctd/d), n_x..n_z (n_d),
//                z_over_zstar (at the centroid of the tracked features), status, reason:
//                status is `tracked`, `relocalised` (tracking was lost and the homography
//                comes from descriptor matching against frame 0, tracking/relocaliser.hpp;
//                its motion fields are empty) or `no_estimate`, with the reason
//                (geometry/homography_quality.hpp: too_few_features, fit_failed,
//                too_few_inliers, too_little_spread, ill_conditioned, inconsistent_motion,
//                frame_unusable) and empty homography fields: never a homography from a
//                degenerate or ill-conditioned set. A frame of another size is not tracked
//                (frame_unusable) and the sequence goes on; a video or folder that ends early
//                (truncated, unreadable frame) keeps the frames read and exits with status 2.
//   overlay.mp4  the frames with tracked features (green), their desired positions (blue) and
//                lost features (red)
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <map>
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
#include "seahold/geometry/homography_quality.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/tracking/relocaliser.hpp"
#include "seahold/tracking/tracker.hpp"

namespace seahold::app {

namespace {

namespace fs = std::filesystem;

struct TrackArgs {
  std::string input;
  std::string out;
  // The defaults of tracking::recommendedTrackerOptions() (= tracker.* in data/scenarios/defaults.yaml).
  int features = tracking::recommendedTrackerOptions().max_features;
  int selection_block = tracking::recommendedTrackerOptions().selection_block;
  double min_distance = tracking::recommendedTrackerOptions().min_distance;
  int grid = tracking::recommendedTrackerOptions().grid;
  int window = tracking::recommendedTrackerOptions().window;
  int levels = tracking::recommendedTrackerOptions().levels;
  std::string x84 = "on";
  std::string photometric = "on";
  std::string reference = "on";
  std::string camera_file;
  double max_mpixel = 64.0;  ///< larger frames are refused from their headers
  std::string relocalise = "on";
  int reacquire_below = tracking::recommendedTrackerOptions().reacquire_below;  ///< 0: no re-acquisition
  std::string relocalise_method = "sift";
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

/// One row of motion.csv after the frame and n_tracked columns, and what it says.
struct MotionRow {
  std::string fields;  ///< h11..z_over_zstar (empty fields without an estimate)
  geometry::NoEstimateReason reason = geometry::NoEstimateReason::None;
  std::string message;              ///< why there is no estimate
  std::optional<Mat3> H_px;         ///< the pixel homography written, h33 = 1
};

constexpr int kMotionFields = 9 + 3 + 3 + 3 + 1;

MotionRow noEstimate(geometry::NoEstimateReason reason, std::string message) {
  return {std::string(kMotionFields - 1, ','), reason, std::move(message), std::nullopt};
}

std::string fixed(double v) { return fmt::format("{:.6g}", v); }

/// The fields of a pixel homography H (h33 = 1) and of its decomposition `est` (empty if none).
std::string motionFields(const Mat3& Hp, const geometry::PlanarMotionEstimate* est) {
  std::string row;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) row += (row.empty() ? "" : ",") + fixed(Hp(r, c));
  if (!est) return row + std::string(kMotionFields - 9, ',');
  const geometry::PlanarMotion& motion = est->motion;
  const Vec3 rpy_deg = rpyFromRotation(motion.cRd) * (180.0 / M_PI);
  for (int i = 0; i < 3; ++i) row += "," + fixed(rpy_deg(i));
  for (int i = 0; i < 3; ++i) row += "," + fixed(motion.ctd_over_d(i));
  for (int i = 0; i < 3; ++i) row += "," + fixed(motion.n_d(i));
  row += "," + fixed(est->Z_ratio);
  return row;
}

/// Pixel homography A H A^-1 with h33 = 1, or nullopt when h33 vanishes or H is not finite.
std::optional<Mat3> pixelHomography(const camera::Intrinsics& K, const Mat3& H) {
  Mat3 Hp = K.A() * H * K.Ainv();
  if (!Hp.allFinite() || std::abs(Hp(2, 2)) < 1e-12) return std::nullopt;
  return Mat3(Hp / Hp(2, 2));
}

/// The homography of the tracked features, gated (geometry/homography_quality.hpp): RANSAC
/// (R3.6), the quality tests on its inliers in pixels, then the decomposition at the centroid
/// of the tracked features. H_prev: the last homography written, `since` frames ago.
MotionRow estimateMotion(const tracking::Tracker& tracker, const camera::Intrinsics& K, Rng& rng,
                         geometry::PlanarMotionEstimator& estimator, const geometry::HomographyQualityOptions& gate,
                         const std::optional<Mat3>& H_prev, int since) {
  using geometry::NoEstimateReason;
  std::vector<Vec2> m_d, m_c, p_d, p_c;
  for (const auto& f : tracker.features()) {
    if (!f.usable) continue;  // tracked, and this frame's fit passed its checks
    m_d.push_back(camera::normalisedFromPixel(K, f.first_px));
    m_c.push_back(camera::normalisedFromPixel(K, f.position_px));
    p_d.push_back(f.first_px);
    p_c.push_back(f.position_px);
  }
  if (m_d.size() < 4) return noEstimate(NoEstimateReason::TooFewFeatures, fmt::format("{} features tracked, fewer than 4", m_d.size()));
  const auto fit = estimator.fitHomography(m_d, m_c, rng);
  if (!fit) return noEstimate(NoEstimateReason::FitFailed, std::string(fit.message()));
  const auto Hp = pixelHomography(K, fit->H);
  if (!Hp) return noEstimate(NoEstimateReason::FitFailed, "the pixel homography has h33 = 0");
  std::vector<Vec2> in_d, in_c;
  for (std::size_t i = 0; i < p_d.size(); ++i)
    if (fit->inlier[i]) in_d.push_back(p_d[i]), in_c.push_back(p_c[i]);
  const cv::Size size = tracker.imageSize();
  const auto q = geometry::checkHomography(*Hp, in_d, in_c, size.width, size.height, gate, H_prev, since);
  if (!q.ok()) return noEstimate(q.reason, q.message);
  // The depth ratio at the centroid of the tracked features, transferred by H.
  Vec2 centroid_d = Vec2::Zero();
  for (const Vec2& m : m_d) centroid_d += m;
  centroid_d /= static_cast<double>(m_d.size());
  const auto est = estimator.decompose(*fit, m_d, centroid_d, std::nullopt);
  MotionRow row{motionFields(*Hp, est ? &*est : nullptr), NoEstimateReason::None, "", Hp};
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
  if (a.relocalise != "on" && a.relocalise != "off") throw InputError("command line", "--relocalise", a.relocalise, "on or off");
  if (!tracking::descriptorMethodFromString(a.relocalise_method))
    throw InputError("command line", "--relocalise-method", a.relocalise_method, "sift or orb");
  for (const auto& [flag, value] : {std::pair{"--photometric", &a.photometric}, {"--reference", &a.reference}})
    if (*value != "on" && *value != "off") throw InputError("command line", flag, *value, "on or off");
  tracking::TrackerOptions options = tracking::recommendedTrackerOptions();
  options.max_features = a.features;
  options.window = a.window;
  options.levels = a.levels;
  options.selection_block = a.selection_block;
  options.min_distance = a.min_distance;
  options.grid = a.grid;
  options.x84 = a.x84 == "on";
  options.photometric_normalisation = a.photometric == "on";
  options.reference_registration = a.reference == "on";
  options.reacquire_below = a.reacquire_below;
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
      "t_over_d_z,n_x,n_y,n_z,z_over_zstar,status,reason\n");
  const fs::path video_tmp = out / "overlay.partial.mp4";  // created afresh: never a planted link
  ::close(io::createExclusive(video_tmp));
  cv::VideoWriter video(video_tmp.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), source.fps(), first->size(), true);
  if (!video.isOpened()) {
    spdlog::warn("seahold track: cannot open an mp4v video writer; no overlay.mp4");
    fs::remove(video_tmp, ec);
  }

  Rng rng = Rng::stream(0, "track-homography");
  geometry::PlanarMotionEstimator estimator({.robust = true, .n_star = Vec3::UnitZ()});
  // The gate's motion test: KLT converges from about half a window per pyramid level (R4.5).
  const geometry::HomographyQualityOptions gate{.basin_px = a.window * std::pow(2.0, a.levels - 1)};
  std::optional<tracking::Relocaliser> relocaliser;
  if (a.relocalise == "on") {
    relocaliser.emplace(tracking::RelocaliserOptions{.method = *tracking::descriptorMethodFromString(a.relocalise_method)});
    relocaliser->setReference(*first);
  }
  cv::Mat bgr;
  std::string end;
  bool input_ended_early = false;
  int frame = 0, last_estimate = 0, no_estimates = 0, relocalisations = 0, reacquired = 0;
  std::optional<Mat3> H_last = Mat3::Identity();  // frame 0 is the reference
  std::map<std::string, int> reasons;
  auto writeMotion = [&](const MotionRow& row, const char* status) {
    motion.write(fmt::format("{},{},{},{},{}\n", frame, tracker.summary().n_tracked, row.fields,
                             row.reason == geometry::NoEstimateReason::None ? status : "no_estimate",
                             geometry::toString(row.reason)));
    if (row.H_px) {
      H_last = row.H_px;
      last_estimate = frame;
    } else {
      ++no_estimates;
      ++reasons[std::string(geometry::toString(row.reason))];
      spdlog::debug("seahold track: frame {}: no estimate: {}", frame, row.message);
    }
  };
  auto record = [&](const cv::Mat& grey) {
    std::string rows;
    for (const auto& f : tracker.features()) {
      rows += fmt::format("{},{},{:.4f},{:.4f},{},{}\n", frame, f.id, f.position_px.x(), f.position_px.y(),
                          tracking::toString(f.status), tracking::toString(f.reason));
    }
    tracks.write(rows);
    MotionRow row = estimateMotion(tracker, K, rng, estimator, gate, H_last, frame - last_estimate);
    const char* status = "tracked";
    if (!row.H_px && relocaliser && tracker.summary().n_tracked < 4) {
      // Tracking is lost: the reference's descriptors against this frame's, with no prior.
      const auto loc = relocaliser->locate(grey);
      if (loc) {
        row = MotionRow{motionFields(loc->H_cur_ref, nullptr), geometry::NoEstimateReason::None, "", loc->H_cur_ref};
        status = "relocalised";
        ++relocalisations;
        // Tracking restarts from the relocalised features (tracked from this frame on).
        if (!tracker.relocate(grey, loc->H_cur_ref))
          spdlog::debug("seahold track: frame {}: relocalised, but fewer than 4 features registered", frame);
      } else {
        row.message += "; relocalisation: " + std::string(loc.message());
      }
    }
    writeMotion(row, status);
    // Re-acquisition when the tracker asks for it, through this frame's accepted homography.
    if (row.H_px && a.reacquire_below > 0) reacquired += tracker.reacquire(grey, *row.H_px);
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
      input_ended_early = !end.empty();
      break;
    }
    ++frame;
    if (next->size() != tracker.imageSize()) {
      // Not tracked: the frame is recorded as refused and the sequence goes on.
      writeMotion(noEstimate(geometry::NoEstimateReason::FrameUnusable,
                             fmt::format("{} is {}x{}, the first frame was {}x{}", source.frameName(frame), next->cols,
                                         next->rows, tracker.imageSize().width, tracker.imageSize().height)),
                  "");
      continue;
    }
    tracker.track(*next);
    record(*next);
    if (tracker.summary().n_tracked == 0 && !relocaliser) {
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
  int lost[static_cast<int>(tracking::LossReason::not_relocated) + 1] = {};  // one count per LossReason
  for (const auto& f : tracker.features()) ++lost[static_cast<int>(f.reason)];
  spdlog::info("seahold track: {} frames; {} of {} features tracked to the end; lost: left_image {}, diverged {}, "
               "low_texture {}, x84_outlier {}, not_relocated {}",
               frame + 1, lost[0], tracker.features().size(), lost[1], lost[2], lost[3], lost[4], lost[5]);
  std::string why;
  for (const auto& [reason, n] : reasons) why += fmt::format("{}{} {}", why.empty() ? "" : ", ", reason, n);
  spdlog::info("seahold track: {} frames without an estimate{}{}; {} relocalised; {} features re-acquired", no_estimates,
               why.empty() ? "" : ": ", why, relocalisations, reacquired);
  // A sequence cut short (a truncated video, an unreadable frame) is bad input: the frames read
  // are recorded, and the command says what was wrong.
  if (input_ended_early)
    throw InputError(a.input, "INPUT", end, fmt::format("a complete sequence (the {} frames read are in {})", frame + 1,
                                                        out.string()));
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
  cmd->add_option("--photometric", args->photometric, "photometric normalisation per window (R4.6): on|off")
      ->capture_default_str();
  cmd->add_option("--reference", args->reference,
                  "register each feature against its first-frame window (no drift): on|off; off = frame to frame")
      ->capture_default_str();
  cmd->add_option("--relocalise", args->relocalise,
                  "when tracking is lost, match SIFT/ORB descriptors against the first frame: on|off")
      ->capture_default_str();
  cmd->add_option("--reacquire-below", args->reacquire_below,
                  "re-acquire features through the current homography when fewer are tracked (0: never)")
      ->capture_default_str();
  cmd->add_option("--relocalise-method", args->relocalise_method, "descriptors of the relocalisation: sift|orb")
      ->capture_default_str();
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
