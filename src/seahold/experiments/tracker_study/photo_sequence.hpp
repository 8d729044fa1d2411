#pragma once
// Test sequences made from real photographs: a down-looking camera moves over a flat seabed
// whose albedo is the photograph, through murky water. Every frame is the photograph warped by a
// known homography, so the frame-0 -> frame-k homography is known exactly (the ground truth of
// the tracker study).
//
// Frame pixel p maps to photograph pixel G_k p with
//   G_k = T(c_photo + t_k) R(theta_k) S(s_k) P(tilt_k) T(-c_frame)
// (translation t_k of the view's centre over the photograph, roll theta_k about the optical axis,
// scale s_k = altitude / reference altitude, and a small perspective term of a tilted camera),
// so the truth is H_k = G_k^-1 G_0 (frame 0 -> frame k, pixels).
//
// The water: a lamp fixed to the camera (a Gaussian spot over the frame, times a power that may
// change over the sequence), contrast lost to scattering (the albedo pulled towards its mean), a
// forward-scatter blur, then shot/read noise and 8-bit quantisation.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/random.hpp"
#include "seahold/core/types.hpp"

namespace seahold::experiments {

/// The camera's path over the photograph, frame by frame.
struct PhotoMotion {
  std::string name;
  std::string description;
  int frames = 60;
  /// Pose of frame k: view-centre translation (photo px), roll (rad), scale, tilt (1/px).
  struct Pose {
    Vec2 t = Vec2::Zero();
    double theta = 0.0;
    double scale = 1.0;
    Vec2 tilt = Vec2::Zero();
    double lamp = 1.0;  ///< lamp power relative to frame 0
  };
  std::vector<Pose> poses;
};

struct WaterOptions {
  double lamp_sigma_frac = 0.45;  ///< lamp spot's s.d. as a fraction of the frame diagonal
  double contrast = 0.6;          ///< fraction of the albedo's contrast that survives scattering
  double brightness = 150.0;      ///< grey level of mean albedo under the lamp's centre at full power
  double backscatter = 12.0;      ///< veiling light added everywhere, grey levels
  double blur_sigma_px = 0.8;     ///< forward-scatter blur
  double read_noise = 1.5;        ///< grey levels, s.d.
  double shot_gain = 0.05;        ///< shot noise variance per grey level
};

/// The study's camera motions (fixed definitions, not tuned to either pipeline):
/// slow (1 px/frame), fast (up to 15 px/frame, back and forth), dimming (slow, lamp to 60 %),
/// roll (1 deg/frame about the optical axis to 59 deg) and altitude (scale +-15 %, 3 deg tilt).
std::vector<PhotoMotion> studyMotions(int frames);

/// A source of study frames with their ground truth.
class StudySequence {
 public:
  virtual ~StudySequence() = default;
  /// Renders the frame at `pose` into `out` (CV_8UC1); deterministic for a given rng state.
  virtual void render(const PhotoMotion::Pose& pose, cv::Mat& out, Rng& rng) const = 0;
  /// The truth: frame-0 pixel -> frame-k pixel, h33 = 1.
  virtual Mat3 truth(const PhotoMotion::Pose& pose0, const PhotoMotion::Pose& posek) const = 0;
  virtual camera::Intrinsics camera() const = 0;
  cv::Size frameSize() const { return {camera().width, camera().height}; }
};

/// The camera of the photograph sequences: 320 x 240 frames, 400 px focal length, centred.
camera::Intrinsics photoCamera();

class PhotoSequence final : public StudySequence {
 public:
  /// photo: CV_8UC1; frames of photoCamera()'s size. Throws seahold::InputError if the
  /// photograph is too small for them.
  explicit PhotoSequence(cv::Mat photo, WaterOptions water = {});
  void render(const PhotoMotion::Pose& pose, cv::Mat& out, Rng& rng) const override;
  Mat3 truth(const PhotoMotion::Pose& pose0, const PhotoMotion::Pose& posek) const override;
  camera::Intrinsics camera() const override { return photoCamera(); }
  /// G: frame pixel -> photograph pixel.
  Mat3 frameToPhoto(const PhotoMotion::Pose& pose) const;

 private:
  cv::Mat photo_;  ///< CV_32F albedo in [0, 1]
  cv::Mat lamp_;   ///< CV_32F lamp spot over the frame, 1 at the centre
  cv::Size frame_size_;
  WaterOptions water_;
  double mean_albedo_ = 0.5;
};

/// Mean and maximum distance between H_est p and H_true p over a 9 x 7 grid of frame-0 pixels.
struct TransferError {
  double mean_px = 0.0;
  double max_px = 0.0;
};
TransferError transferError(const Mat3& H_est, const Mat3& H_true, cv::Size frame_size);

}  // namespace seahold::experiments
