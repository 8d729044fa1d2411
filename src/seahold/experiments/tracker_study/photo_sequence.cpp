// Sequences from real photographs: the camera's path, the water, the ground truth.
#include "seahold/experiments/tracker_study/photo_sequence.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "seahold/core/error.hpp"

namespace seahold::experiments {

namespace {

constexpr double kDeg = M_PI / 180.0;

Mat3 translation(const Vec2& t) {
  Mat3 T = Mat3::Identity();
  T(0, 2) = t.x();
  T(1, 2) = t.y();
  return T;
}

}  // namespace

std::vector<PhotoMotion> studyMotions(int frames) {
  const auto make = [frames](std::string name, std::string description, auto pose_at) {
    PhotoMotion m{.name = std::move(name), .description = std::move(description), .frames = frames, .poses = {}};
    for (int k = 0; k < frames; ++k) m.poses.push_back(pose_at(static_cast<double>(k)));
    return m;
  };
  std::vector<PhotoMotion> motions;
  motions.push_back(make("slow", "drift of 0.9 px/frame, diagonal", [](double k) {
    return PhotoMotion::Pose{.t = Vec2(0.8 * k, 0.4 * k)};
  }));
  motions.push_back(make("fast", "back and forth, up to 15 px/frame", [](double k) {
    return PhotoMotion::Pose{.t = Vec2(70.0 * std::sin(2.0 * M_PI * k / 30.0), 40.0 * std::sin(2.0 * M_PI * k / 45.0))};
  }));
  motions.push_back(make("dimming", "slow drift, lamp dims to 60 %", [frames](double k) {
    return PhotoMotion::Pose{.t = Vec2(0.8 * k, 0.4 * k), .lamp = 1.0 - 0.4 * k / std::max(1, frames - 1)};
  }));
  motions.push_back(make("roll", "1 deg/frame about the optical axis", [](double k) {
    return PhotoMotion::Pose{.t = Vec2(0.3 * k, 0.0), .theta = k * kDeg};
  }));
  motions.push_back(make("altitude", "altitude +-15 %, 3 deg tilt", [frames](double k) {
    const double phase = 2.0 * M_PI * k / std::max(1, frames);
    return PhotoMotion::Pose{.t = Vec2(0.5 * k, -0.3 * k),
                             .scale = 1.0 + 0.15 * std::sin(phase),
                             .tilt = Vec2(std::tan(3.0 * kDeg) / 400.0, 0.0) * std::sin(phase)};
  }));
  return motions;
}

camera::Intrinsics photoCamera() {
  camera::Intrinsics K;
  K.alpha_x = K.alpha_y = 400.0;
  K.width = 320;
  K.height = 240;
  K.x0 = 0.5 * (K.width - 1);
  K.y0 = 0.5 * (K.height - 1);
  return K;
}

PhotoSequence::PhotoSequence(cv::Mat photo, WaterOptions water)
    : frame_size_(photoCamera().width, photoCamera().height), water_(water) {
  const cv::Size frame_size = frame_size_;
  if (photo.empty() || photo.type() != CV_8UC1)
    throw InputError("photograph", "image", photo.empty() ? "empty" : "not 8-bit grey", "an 8-bit grey image");
  const double half_diag = 0.5 * std::hypot(frame_size.width, frame_size.height);
  if (std::min(photo.cols, photo.rows) < 2.0 * half_diag)
    throw InputError("photograph", "size", fmt::format("{}x{}", photo.cols, photo.rows),
                     fmt::format("at least {:.0f} px on each side for {}x{} frames", 2.0 * half_diag,
                                 frame_size.width, frame_size.height));
  photo.convertTo(photo_, CV_32F, 1.0 / 255.0);
  mean_albedo_ = cv::mean(photo_)[0];
  lamp_.create(frame_size, CV_32F);
  const double sigma = water.lamp_sigma_frac * 2.0 * half_diag;
  const double cu = 0.5 * (frame_size.width - 1), cv_ = 0.5 * (frame_size.height - 1);
  for (int v = 0; v < frame_size.height; ++v)
    for (int u = 0; u < frame_size.width; ++u)
      lamp_.at<float>(v, u) =
          static_cast<float>(std::exp(-((u - cu) * (u - cu) + (v - cv_) * (v - cv_)) / (2.0 * sigma * sigma)));
}

Mat3 PhotoSequence::frameToPhoto(const PhotoMotion::Pose& pose) const {
  const Vec2 c_photo(0.5 * (photo_.cols - 1), 0.5 * (photo_.rows - 1));
  const Vec2 c_frame(0.5 * (frame_size_.width - 1), 0.5 * (frame_size_.height - 1));
  Mat3 R = Mat3::Identity();
  R.topLeftCorner<2, 2>() << std::cos(pose.theta), -std::sin(pose.theta), std::sin(pose.theta), std::cos(pose.theta);
  Mat3 S = Mat3::Identity();
  S(0, 0) = S(1, 1) = pose.scale;
  Mat3 P = Mat3::Identity();
  P(2, 0) = pose.tilt.x();
  P(2, 1) = pose.tilt.y();
  return translation(c_photo + pose.t) * R * S * P * translation(-c_frame);
}

Mat3 PhotoSequence::truth(const PhotoMotion::Pose& pose0, const PhotoMotion::Pose& posek) const {
  Mat3 H = frameToPhoto(posek).inverse() * frameToPhoto(pose0);
  return H / H(2, 2);
}

void PhotoSequence::render(const PhotoMotion::Pose& pose, cv::Mat& out, Rng& rng) const {
  const Mat3 G = frameToPhoto(pose);
  cv::Mat Gm(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Gm.at<double>(r, c) = G(r, c);
  cv::Mat albedo;
  // G maps destination (frame) pixels to source (photograph) pixels: the inverse map.
  cv::warpPerspective(photo_, albedo, Gm, frame_size_, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
  if (water_.blur_sigma_px > 0.0) cv::GaussianBlur(albedo, albedo, cv::Size(0, 0), water_.blur_sigma_px);
  out.create(frame_size_, CV_8UC1);
  const double c = water_.contrast, m = mean_albedo_;
  const double scale = water_.brightness * pose.lamp / std::max(m, 1e-3);
  for (int v = 0; v < frame_size_.height; ++v) {
    const float* a = albedo.ptr<float>(v);
    const float* l = lamp_.ptr<float>(v);
    unsigned char* o = out.ptr<unsigned char>(v);
    for (int u = 0; u < frame_size_.width; ++u) {
      const double mean = scale * l[u] * (c * a[u] + (1.0 - c) * m) + water_.backscatter;
      const double sd = std::sqrt(water_.read_noise * water_.read_noise + water_.shot_gain * std::max(mean, 0.0));
      o[u] = cv::saturate_cast<unsigned char>(std::lround(mean + sd * rng.normal()));
    }
  }
}

TransferError transferError(const Mat3& H_est, const Mat3& H_true, cv::Size frame_size) {
  TransferError e;
  int n = 0;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 7; ++j) {
      const Vec3 p((frame_size.width - 1) * i / 8.0, (frame_size.height - 1) * j / 6.0, 1.0);
      const Vec3 a = H_est * p, b = H_true * p;
      const double d = (a.hnormalized() - b.hnormalized()).norm();
      e.mean_px += d;
      e.max_px = std::max(e.max_px, std::isfinite(d) ? d : 1e9);
      ++n;
    }
  }
  e.mean_px /= n;
  if (!std::isfinite(e.mean_px)) e.mean_px = 1e9;
  return e;
}

}  // namespace seahold::experiments
