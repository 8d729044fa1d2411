// The tracker study's two pipelines.
#include "seahold/experiments/tracker_study/pipelines.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "seahold/geometry/planar_motion_estimator.hpp"

namespace seahold::experiments {

namespace {

constexpr double kRansacPx = 2.0;

class SeaholdPipeline final : public PerceptionPipeline {
 public:
  SeaholdPipeline(const tracking::TrackerOptions& options, const camera::Intrinsics& K, std::uint64_t seed)
      : tracker_(options), K_(K), rng_(Rng::stream(seed, "study-homography")),
        estimator_({.robust = true, .n_star = Vec3::UnitZ(), .decompose = false}) {}

  int start(const cv::Mat& frame0) override { return tracker_.start(frame0).n_tracked; }

  FrameEstimate next(const cv::Mat& frame) override {
    FrameEstimate e;
    e.n_tracked = tracker_.track(frame).n_tracked;
    m_d_.clear();
    m_c_.clear();
    for (const auto& f : tracker_.features()) {
      if (!f.usable) continue;  // as `seahold track`: tracked, and this frame's fit passed its checks
      m_d_.push_back(camera::normalisedFromPixel(K_, f.first_px));
      m_c_.push_back(camera::normalisedFromPixel(K_, f.position_px));
    }
    if (m_d_.size() < 4) {
      e.refused = "fewer than 4 features";
      return e;
    }
    const auto fit = estimator_.fitHomography(m_d_, m_c_, rng_);
    if (!fit) {
      e.refused = fit.error().message;
      return e;
    }
    Mat3 H = K_.A() * fit->H * K_.Ainv();
    e.H = H / H(2, 2);
    tracker_.reacquire(frame, *e.H);  // as `seahold track`: where coverage is thin, through the estimate
    return e;
  }

 private:
  tracking::Tracker tracker_;
  camera::Intrinsics K_;
  Rng rng_;
  geometry::PlanarMotionEstimator estimator_;
  std::vector<Vec2> m_d_, m_c_;
};

class OpenCvPipeline final : public PerceptionPipeline {
 public:
  explicit OpenCvPipeline(int features) : features_(features) {}

  int start(const cv::Mat& frame0) override {
    cv::goodFeaturesToTrack(frame0, p_, features_, 0.01, 10.0, cv::noArray(), 3);
    p0_ = p_;
    prev_ = frame0.clone();
    return static_cast<int>(p_.size());
  }

  FrameEstimate next(const cv::Mat& frame) override {
    FrameEstimate e;
    if (!p_.empty()) {
      std::vector<cv::Point2f> q;
      std::vector<unsigned char> status;
      std::vector<float> err;
      cv::calcOpticalFlowPyrLK(prev_, frame, p_, q, status, err, cv::Size(21, 21), 2);
      std::size_t kept = 0;
      for (std::size_t i = 0; i < p_.size(); ++i) {
        if (!status[i]) continue;
        p_[kept] = q[i];
        p0_[kept] = p0_[i];
        ++kept;
      }
      p_.resize(kept);
      p0_.resize(kept);
    }
    frame.copyTo(prev_);
    e.n_tracked = static_cast<int>(p_.size());
    if (p_.size() < 4) {
      e.refused = "fewer than 4 features";
      return e;
    }
    const cv::Mat H = cv::findHomography(p0_, p_, cv::RANSAC, kRansacPx);
    if (H.empty()) {
      e.refused = "findHomography found no homography";
      return e;
    }
    Mat3 Hm;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Hm(r, c) = H.at<double>(r, c);
    e.H = Hm / Hm(2, 2);
    return e;
  }

 private:
  int features_;
  std::vector<cv::Point2f> p_, p0_;
  cv::Mat prev_;
};

}  // namespace

std::unique_ptr<PerceptionPipeline> makeSeaholdPipeline(const tracking::TrackerOptions& options,
                                                        const camera::Intrinsics& K, std::uint64_t seed) {
  return std::make_unique<SeaholdPipeline>(options, K, seed);
}

std::unique_ptr<PerceptionPipeline> makeOpenCvPipeline(int features) {
  return std::make_unique<OpenCvPipeline>(features);
}

}  // namespace seahold::experiments
