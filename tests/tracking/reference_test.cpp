// Registration against the reference window (tracker.hpp): no drift under slow roll, features
// kept through lamp dimming, accuracy against OpenCV's pyramidal Lucas-Kanade, and X84 judging
// converged registrations only. Sequences are a real photograph warped by known homographies
// (warped_photo.hpp), so every error is against ground truth.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "warped_photo.hpp"

namespace seahold::tracking {
namespace {

const cv::Size kSize(320, 240);
const Vec2 kCentre(159.5, 119.5);
const Vec2 kPhotoCentre(255.5, 255.5);

TrackerOptions thesisOptions(int levels) {
  return {.levels = levels,
          .photometric_normalisation = false,
          .reference_registration = false,
          .x84_frames = 1};
}

#define REQUIRE_PHOTO(photo)                                                         \
  if ((photo).empty()) {                                                             \
    GTEST_SKIP() << "data/textures/gravel.png not readable (SEAHOLD_DATA_DIR)";      \
  }                                                                                  \
  static_assert(true)

}  // namespace

TEST(ReferenceRegistration, SlowRollAboutTheOpticalAxisDoesNotDrift) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  // 60 degrees of roll in 0.5 degree steps, sensor noise of 1 grey level.
  const int frames = 120;
  auto view = [&](int k) { return test::viewOf(kPhotoCentre, k * 0.5 * M_PI / 180.0, 1.0, kCentre); };
  const Mat3 G0_inv = view(0).inverse();
  double error[2] = {0, 0};
  int kept[2] = {0, 0};
  for (const int mode : {0, 1}) {
    Rng rng(91);
    Tracker tracker(mode == 0 ? TrackerOptions{} : thesisOptions(3));
    ASSERT_EQ(tracker.start(test::render(photo, view(0), kSize, 1.0, 1.0, &rng)).n_tracked, 20);
    for (int k = 1; k <= frames; ++k) tracker.track(test::render(photo, view(k), kSize, 1.0, 1.0, &rng));
    const auto e = test::positionError(tracker, view(frames) * G0_inv);
    error[mode] = e.mean;
    kept[mode] = e.n;
  }
  std::printf("after 60 deg of roll: reference registration %.3f px mean (%d kept), frame to frame %.3f px (%d kept)\n",
              error[0], kept[0], error[1], kept[1]);
  EXPECT_GE(kept[0], 12);  // features near the corners leave the view as it turns
  EXPECT_LT(error[0], 0.15);
  EXPECT_GT(error[1], 3.0 * error[0]);  // the thesis's tracker accumulates frame-to-frame error
}

TEST(ReferenceRegistration, LampDimmingByFortyPercentKeepsTheFeatures) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  const int frames = 60;
  // The view circles 3 px about its start (so no feature leaves it) while the lamp dims.
  auto view = [&](int k) {
    return test::viewOf(kPhotoCentre + 3.0 * Vec2(std::cos(0.1 * k) - 1.0, std::sin(0.1 * k)), 0.0, 1.0, kCentre);
  };
  auto gain = [&](int k) { return 1.0 - 0.4 * k / frames; };
  const Mat3 G0_inv = view(0).inverse();
  for (const int mode : {0, 1}) {
    Rng rng(92);
    Tracker tracker(mode == 0 ? TrackerOptions{} : thesisOptions(3));
    ASSERT_EQ(tracker.start(test::render(photo, view(0), kSize, gain(0), 1.0, &rng)).n_tracked, 20);
    for (int k = 1; k <= frames; ++k) tracker.track(test::render(photo, view(k), kSize, gain(k), 1.0, &rng));
    int lost = 0;
    for (const Feature& f : tracker.features()) {
      if (f.tracked()) continue;
      ++lost;
      std::printf("  lost %d %s @%d at (%.1f, %.1f) residual %.3f\n", f.id, std::string(toString(f.reason)).c_str(), f.lost_frame, f.position_px.x(), f.position_px.y(), f.residual);
      // A feature more than a window from every border (mid-frame) did not leave the image.
      if (f.reason == LossReason::left_image) {
        const double h = tracker.options().window;
        const Vec2& p = f.position_px;
        EXPECT_TRUE(p.x() < h || p.y() < h || p.x() > kSize.width - 1 - h || p.y() > kSize.height - 1 - h)
            << "feature " << f.id << " labelled left_image at (" << p.x() << ", " << p.y() << ") in mode " << mode;
      }
    }
    const auto e = test::positionError(tracker, view(frames) * G0_inv);
    std::printf("dimming 40 %%, %s: %d of 20 lost, %.3f px mean error of the rest\n",
                mode == 0 ? "defaults" : "thesis tracker", lost, e.mean);
    if (mode == 0) {
      EXPECT_LE(lost, 1);
      EXPECT_LT(e.mean, 0.1);
    }
  }
}

TEST(ReferenceRegistration, MoreAccurateThanOpenCvPyramidalLucasKanadeOnAWarpedPhoto) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  // Translation of 0.6 px a frame, 0.2 degrees of roll, 0.2 % of scale and a growing perspective.
  const int frames = 40;
  auto view = [&](int k) {
    return test::viewOf(kPhotoCentre + Vec2(0.5 * k, -0.3 * k), 0.2 * k * M_PI / 180.0, 1.0 + 0.002 * k, kCentre,
                        2e-5 * k, -1e-5 * k);
  };
  Rng rng(93);
  std::vector<cv::Mat> images;
  for (int k = 0; k <= frames; ++k) images.push_back(test::render(photo, view(k), kSize, 1.0, 1.0, &rng));
  const Mat3 truth = view(frames) * view(0).inverse();

  Tracker tracker({.max_features = 30});
  ASSERT_EQ(tracker.start(images[0]).n_tracked, 30);
  std::vector<cv::Point2f> pts, next;
  for (const Feature& f : tracker.features()) pts.emplace_back(f.first_px.x(), f.first_px.y());
  std::vector<unsigned char> ok(pts.size(), 1), status;
  std::vector<float> err;
  for (int k = 1; k <= frames; ++k) {
    tracker.track(images[static_cast<std::size_t>(k)]);
    cv::calcOpticalFlowPyrLK(images[static_cast<std::size_t>(k - 1)], images[static_cast<std::size_t>(k)], pts, next,
                             status, err, cv::Size(21, 21), 2,
                             cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.01));
    for (std::size_t i = 0; i < pts.size(); ++i) ok[i] = ok[i] && status[i];
    pts = next;
  }
  double ours = 0, theirs = 0;
  int n = 0;
  for (const Feature& f : tracker.features()) {
    const auto i = static_cast<std::size_t>(f.id);
    if (!f.tracked() || !ok[i]) {
      std::printf("  %d: ours %s (%.1f, %.1f), opencv %d\n", f.id, std::string(toString(f.reason)).c_str(), f.position_px.x(), f.position_px.y(), ok[i]);
      continue;
    }
    const Vec2 t = test::apply(truth, f.first_px);
    ours += (f.position_px - t).norm();
    theirs += (Vec2(pts[i].x, pts[i].y) - t).norm();
    ++n;
  }
  ASSERT_GE(n, 20);
  ours /= n;
  theirs /= n;
  std::printf("after %d frames, %d features: seahold %.3f px mean error, calcOpticalFlowPyrLK %.3f px\n", frames, n,
              ours, theirs);
  EXPECT_LT(ours, 0.5 * theirs);
}

TEST(ReferenceRegistration, X84DropsNoAccurateFeatureUnderFastMotion) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  // 8 px a frame with 1.5 degrees of roll: within the 3-level pyramid's basin.
  const int frames = 15;
  auto view = [&](int k) {
    return test::viewOf(kPhotoCentre + Vec2(8.0 * k, 2.0 * k), 1.5 * k * M_PI / 180.0, 1.0, kCentre);
  };
  const Mat3 G0_inv = view(0).inverse();
  int accurate_dropped[2] = {0, 0}, dropped[2] = {0, 0};
  for (const int mode : {0, 1}) {
    Rng rng(94);
    TrackerOptions options = mode == 0 ? TrackerOptions{} : thesisOptions(3);
    options.max_features = 40;
    Tracker tracker(options);
    tracker.start(test::render(photo, view(0), kSize, 1.0, 1.0, &rng));
    for (int k = 1; k <= frames; ++k) {
      tracker.track(test::render(photo, view(k), kSize, 1.0, 1.0, &rng));
      const Mat3 truth = view(k) * G0_inv;
      for (const Feature& f : tracker.features()) {
        if (f.lost_frame != k || f.reason != LossReason::x84_outlier) continue;
        ++dropped[mode];
        accurate_dropped[mode] += (f.position_px - test::apply(truth, f.first_px)).norm() < 0.3 ? 1 : 0;
      }
    }
    std::printf("fast motion, %s: %d dropped by X84, %d of them within 0.3 px of the truth\n",
                mode == 0 ? "defaults" : "thesis tracker", dropped[mode], accurate_dropped[mode]);
  }
  EXPECT_EQ(accurate_dropped[0], 0);
}

}  // namespace seahold::tracking

namespace seahold::tracking {
namespace {

/// A brick wall: 40 x 16 px bricks of random shade in courses offset by half a brick, 3 px dark
/// mortar, a faint fine texture, blurred to the camera's resolution. Its windows are dominated by
/// repeated straight edges, where an affine fit can slide along them.
cv::Mat brickWall(std::uint64_t seed) {
  Rng rng(seed);
  cv::Mat img(512, 512, CV_32F, cv::Scalar(60));
  for (int row = 0; row * 16 < 512; ++row) {
    const int offset = (row % 2) * 20;
    for (int col = -1; col * 40 < 512; ++col) {
      const cv::Rect brick(col * 40 + offset + 2, row * 16 + 2, 37, 13);
      img(brick & cv::Rect(0, 0, 512, 512)).setTo(cv::Scalar(rng.uniform(130, 190)));
    }
  }
  cv::Mat fine(img.size(), CV_32F);
  for (int r = 0; r < fine.rows; ++r) {
    for (int c = 0; c < fine.cols; ++c) fine.at<float>(r, c) = static_cast<float>(rng.normal(0.0, 4.0));
  }
  img += fine;
  cv::GaussianBlur(img, img, cv::Size(), 1.0);
  cv::Mat out;
  img.convertTo(out, CV_8U);
  return out;
}

double rollSequenceError(const cv::Mat& photo, const TrackerOptions& options, int frames, double roll_per_frame,
                         const Vec2& shift_per_frame, std::uint64_t seed, int* kept = nullptr) {
  auto view = [&](int k) { return test::viewOf(kPhotoCentre + k * shift_per_frame, k * roll_per_frame, 1.0, kCentre); };
  Rng rng(seed);
  Tracker tracker(options);
  tracker.start(test::render(photo, view(0), kSize, 1.0, 1.0, &rng));
  double sum = 0;
  int n = 0;
  for (int k = 1; k <= frames; ++k) {
    tracker.track(test::render(photo, view(k), kSize, 1.0, 1.0, &rng));
    const auto e = test::positionError(tracker, view(k) * view(0).inverse());
    sum += e.mean * e.n;
    n += e.n;
  }
  if (kept != nullptr) *kept = tracker.summary().n_tracked;
  return sum / std::max(n, 1);
}

}  // namespace

TEST(ReferenceRegistration, AffinePositionIsGatedOnRepetitiveEdges) {
  const cv::Mat gravel = test::gravelPhoto();
  REQUIRE_PHOTO(gravel);
  const cv::Mat bricks = brickWall(98);
  // Mean position error over 40 frames of a slow drift (0.45 px a frame), without and with a
  // 0.3 degree/frame roll, with the affine position taken whenever its residual is lower
  // (affine_gain 0) and gated (the default): the gate asks a larger residual drop on windows
  // whose affine position is noisier (AffineTemplate::position_inflation, large on straight edges).
  for (const auto& [name, photo] : {std::pair{"gravel", gravel}, std::pair{"bricks", bricks}}) {
    double always[2], gated[2];
    for (const int roll : {0, 1}) {
      always[roll] = rollSequenceError(photo, {.affine_gain = 0.0}, 40, roll * 0.3 * M_PI / 180, {0.4, 0.2}, 99);
      gated[roll] = rollSequenceError(photo, {}, 40, roll * 0.3 * M_PI / 180, {0.4, 0.2}, 99);
      std::printf("%s, roll %.1f deg/frame: mean error, affine whenever lower %.4f px, gated %.4f px\n", name,
                  roll * 0.3, always[roll], gated[roll]);
      EXPECT_LT(gated[roll], 1.25 * always[roll]) << name << " roll " << roll;
    }
    // On the bricks' straight edges the ungated affine position loses accuracy; the gate keeps it.
    if (std::string(name) == "bricks") {
      EXPECT_LT(gated[0], 0.6 * always[0]);
    }
  }
}

}  // namespace seahold::tracking

// Steady state allocates nothing: operator new is counted around 20 track() calls.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace seahold::tracking {

TEST(ReferenceRegistration, SteadyStateTrackingAllocatesNothing) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  std::vector<cv::Mat> frames;
  for (int k = 0; k <= 25; ++k) {
    frames.push_back(test::render(photo, test::viewOf(kPhotoCentre + Vec2(0.5 * k, 0.3 * k), 0.003 * k, 1.0, kCentre), kSize));
  }
  for (const int levels : {1, 3}) {
    Tracker tracker({.levels = levels});
    tracker.start(frames[0]);
    for (int k = 1; k <= 5; ++k) tracker.track(frames[static_cast<std::size_t>(k)]);
    const long before = g_allocations.load();
    for (int k = 6; k <= 25; ++k) tracker.track(frames[static_cast<std::size_t>(k)]);
    EXPECT_EQ(g_allocations.load() - before, 0) << levels << " levels";
    EXPECT_GE(tracker.summary().n_tracked, 15);
  }
}

}  // namespace seahold::tracking
