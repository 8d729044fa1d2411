// The chapter 5 perception step, side by side with the OpenCV pipeline a user would write.
//
// Sequence: a 512 x 512 procedural seabed texture (blurred seeded noise at two scales) drifting
// by (0.7, 0.4) px a frame, 30 frames played forwards then backwards so that the trackers run
// without restarting; the truth of every feature is known exactly.
//   seahold : Tracker::track (KLT (5.7) + affine monitor + X84) + DLT homography + Tsai
//   opencv  : calcOpticalFlowPyrLK + findHomography (least squares) + decomposeHomographyMat
// Both with 20 features, 21 x 21 windows, 1 or 3 pyramid levels. Counters: rms_px is the RMS
// error against the truth of the tracked features after one pass over the sequence.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/random.hpp"
#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/tsai_decomposition.hpp"
#include "seahold/tracking/tracker.hpp"

namespace {

using seahold::Vec2;
namespace tracking = seahold::tracking;
namespace geometry = seahold::geometry;

constexpr int kFrames = 30;
constexpr int kFeatures = 20;
constexpr int kWindow = 21;
const Vec2 kVelocity(0.7, 0.4);

struct Sequence {
  std::vector<cv::Mat> frames;  // frame k shows the texture moved by k * kVelocity
};

const Sequence& sequence() {
  static const Sequence seq = [] {
    Sequence s;
    seahold::Rng rng(2024);
    const cv::Size size(512, 512);
    cv::Mat fine(size, CV_32F), coarse(size, CV_32F);
    for (int r = 0; r < size.height; ++r)
      for (int c = 0; c < size.width; ++c) {
        fine.at<float>(r, c) = static_cast<float>(rng.normal());
        coarse.at<float>(r, c) = static_cast<float>(rng.normal());
      }
    cv::GaussianBlur(fine, fine, cv::Size(), 2.0);
    cv::GaussianBlur(coarse, coarse, cv::Size(), 6.0);
    cv::Scalar m1, s1, m2, s2;
    cv::meanStdDev(fine, m1, s1);
    cv::meanStdDev(coarse, m2, s2);
    const cv::Mat texture = 128.0 + 30.0 * (fine - m1[0]) / s1[0] + 25.0 * (coarse - m2[0]) / s2[0];
    for (int k = 0; k < kFrames; ++k) {
      const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, kVelocity.x() * k, 0, 1, kVelocity.y() * k);
      cv::Mat warped, out;
      cv::warpAffine(texture, warped, M, size, cv::INTER_CUBIC, cv::BORDER_REFLECT);
      for (int r = 0; r < size.height; ++r)
        for (int c = 0; c < size.width; ++c) warped.at<float>(r, c) += static_cast<float>(rng.normal(0.0, 1.0));
      warped.convertTo(out, CV_8U);
      s.frames.push_back(out);
    }
    return s;
  }();
  return seq;
}

/// Frame index of step i of the ping-pong play (0 1 .. 29 28 .. 1 0 1 ..).
int pingPong(long i) {
  const long period = 2 * (kFrames - 1);
  const long k = i % period;
  return static_cast<int>(k < kFrames ? k : period - k);
}

void seaholdStep(tracking::Tracker& tracker, const cv::Mat& frame, const seahold::camera::Intrinsics& K,
                 std::vector<Vec2>& m_d, std::vector<Vec2>& m_c) {
  tracker.track(frame);
  m_d.clear();
  m_c.clear();
  for (const auto& f : tracker.features()) {
    if (!f.tracked()) continue;
    m_d.push_back(seahold::camera::normalisedFromPixel(K, f.first_px));
    m_c.push_back(seahold::camera::normalisedFromPixel(K, f.position_px));
  }
  const auto fit = geometry::fitHomographyDlt(m_d, m_c);
  if (fit) benchmark::DoNotOptimize(geometry::decomposeHomographyTsai(fit->H));
}

void BM_SeaholdPerception(benchmark::State& state) {
  const auto& seq = sequence();
  const int levels = static_cast<int>(state.range(0));
  const seahold::camera::Intrinsics K;
  tracking::Tracker tracker({.max_features = kFeatures, .window = kWindow, .levels = levels, .x84 = state.range(1) != 0});
  std::vector<Vec2> m_d, m_c;
  m_d.reserve(kFeatures);
  m_c.reserve(kFeatures);
  // Accuracy: one forward pass.
  tracker.start(seq.frames[0]);
  for (int k = 1; k < kFrames; ++k) seaholdStep(tracker, seq.frames[static_cast<std::size_t>(k)], K, m_d, m_c);
  double se = 0;
  int n = 0;
  for (const auto& f : tracker.features()) {
    if (!f.tracked()) continue;
    se += (f.position_px - f.first_px - (kFrames - 1) * kVelocity).squaredNorm();
    ++n;
  }
  // Timing: ping-pong from the start.
  tracker.start(seq.frames[0]);
  long i = 1;
  for (auto _ : state) {
    seaholdStep(tracker, seq.frames[static_cast<std::size_t>(pingPong(i++))], K, m_d, m_c);
  }
  state.counters["rms_px"] = n > 0 ? std::sqrt(se / n) : -1.0;
  state.counters["tracked"] = tracker.summary().n_tracked;
}
BENCHMARK(BM_SeaholdPerception)->ArgsProduct({{1, 3}, {1, 0}})->ArgNames({"levels", "x84"})->Unit(benchmark::kMicrosecond);

struct CvState {
  std::vector<cv::Point2f> first, prev, cur;
  std::vector<unsigned char> status;
  std::vector<float> err;
  std::vector<cv::Point2f> src, dst;
  std::vector<cv::Mat> Rs, ts, ns;
};

void opencvStep(CvState& s, const cv::Mat& prev, const cv::Mat& cur, int levels, const cv::Mat& A) {
  cv::calcOpticalFlowPyrLK(prev, cur, s.prev, s.cur, s.status, s.err, cv::Size(kWindow, kWindow), levels - 1);
  s.src.clear();
  s.dst.clear();
  for (std::size_t j = 0; j < s.cur.size(); ++j) {
    if (!s.status[j]) continue;
    s.src.push_back(s.first[j]);
    s.dst.push_back(s.cur[j]);
  }
  if (s.src.size() >= 4) {
    const cv::Mat H = cv::findHomography(s.src, s.dst, 0);
    if (!H.empty()) benchmark::DoNotOptimize(cv::decomposeHomographyMat(H, A, s.Rs, s.ts, s.ns));
  }
  std::swap(s.prev, s.cur);
}

void BM_OpenCvPerception(benchmark::State& state) {
  const auto& seq = sequence();
  const int levels = static_cast<int>(state.range(0));
  const cv::Mat A = (cv::Mat_<double>(3, 3) << 801.6, 0, 292.1, 0, 787.0, 242.6, 0, 0, 1);
  CvState s;
  cv::goodFeaturesToTrack(seq.frames[0], s.first, kFeatures, 0.01, 10.0, cv::noArray(), kWindow, false);
  s.prev = s.first;
  std::vector<unsigned char> alive(s.first.size(), 1);
  for (int k = 1; k < kFrames; ++k) {
    opencvStep(s, seq.frames[static_cast<std::size_t>(k - 1)], seq.frames[static_cast<std::size_t>(k)], levels, A);
    for (std::size_t j = 0; j < alive.size(); ++j) alive[j] = alive[j] && s.status[j];
  }
  double se = 0;
  int n = 0;
  for (std::size_t j = 0; j < s.first.size(); ++j) {
    if (!alive[j]) continue;
    const Vec2 d(s.prev[j].x - s.first[j].x, s.prev[j].y - s.first[j].y);
    se += (d - (kFrames - 1) * kVelocity).squaredNorm();
    ++n;
  }
  s.prev = s.first;
  long i = 1;
  for (auto _ : state) {
    const int k = pingPong(i), kp = pingPong(i - 1);
    ++i;
    opencvStep(s, seq.frames[static_cast<std::size_t>(kp)], seq.frames[static_cast<std::size_t>(k)], levels, A);
  }
  state.counters["rms_px"] = n > 0 ? std::sqrt(se / n) : -1.0;
  state.counters["tracked"] = n;
}
BENCHMARK(BM_OpenCvPerception)->Arg(1)->Arg(3)->ArgName("levels")->Unit(benchmark::kMicrosecond);

void BM_SeaholdSelection(benchmark::State& state) {
  const auto& seq = sequence();
  tracking::FeatureSelector selector;
  const tracking::SelectionOptions options{.max_features = kFeatures, .window = kWindow};
  for (auto _ : state) benchmark::DoNotOptimize(selector.select(seq.frames[0], options).size());
}
BENCHMARK(BM_SeaholdSelection)->Unit(benchmark::kMicrosecond);

void BM_OpenCvGoodFeaturesToTrack(benchmark::State& state) {
  const auto& seq = sequence();
  std::vector<cv::Point2f> corners;
  for (auto _ : state) {
    cv::goodFeaturesToTrack(seq.frames[0], corners, kFeatures, 0.01, 10.0, cv::noArray(), kWindow, false);
    benchmark::DoNotOptimize(corners.data());
  }
}
BENCHMARK(BM_OpenCvGoodFeaturesToTrack)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
