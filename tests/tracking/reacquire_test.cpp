// Tracker::reacquire and Tracker::relocate: new features get reference positions registered
// directly against the stored reference image; relocation restarts from a homography or
// changes nothing; a long run with repeated forced losses and re-acquisitions keeps the
// homography estimated from the correspondences within a measured bound of the truth.
#include <cstdio>

#include <gtest/gtest.h>

#include "warped_photo.hpp"

namespace seahold::tracking {
namespace {

const cv::Size kSize(320, 240);
const Vec2 kCentre(159.5, 119.5);
const Vec2 kPhotoCentre(255.5, 255.5);

#define REQUIRE_PHOTO(photo)                                                         \
  if ((photo).empty()) GTEST_SKIP() << "data/textures/gravel.png not readable (SEAHOLD_DATA_DIR)"

/// A flat grey block over `roi`: the features under it lose their texture.
cv::Mat occlude(cv::Mat img, const cv::Rect& roi) {
  img(roi & cv::Rect(0, 0, img.cols, img.rows)).setTo(cv::Scalar(100));
  return img;
}

Mat3 shift(double du, double dv) {
  Mat3 T = Mat3::Identity();
  T(0, 2) = du;
  T(1, 2) = dv;
  return T;
}

}  // namespace

TEST(Reacquire, NewFeaturesGetReferencePositionsRegisteredAgainstTheReferenceImage) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  auto view = [&](int k) { return test::viewOf(kPhotoCentre + Vec2(0.8 * k, 0.5 * k), 0.004 * k, 1.0, kCentre); };
  Rng rng(95);
  Tracker tracker({.reacquire_below = 15});
  tracker.start(test::render(photo, view(0), kSize, 1.0, 1.0, &rng));
  const cv::Rect left(0, 0, kSize.width / 2, kSize.height);
  cv::Mat frame;
  for (int k = 1; k <= 8; ++k) {
    frame = test::render(photo, view(k), kSize, 1.0, 1.0, &rng);
    tracker.track(k >= 3 ? occlude(frame.clone(), left) : frame);
  }
  ASSERT_LT(tracker.summary().n_tracked, 15);
  tracker.track(frame = test::render(photo, view(9), kSize, 1.0, 1.0, &rng));
  const Mat3 truth = view(9) * view(0).inverse();
  // A homography 1.5 px off: the registration against the reference image, not H, must decide.
  const Mat3 H = shift(1.0, -1.1) * truth;
  const int before = tracker.summary().n_tracked;
  const int admitted = tracker.reacquire(frame, H);
  EXPECT_GT(admitted, 0);
  EXPECT_EQ(tracker.summary().n_reacquired, admitted);
  EXPECT_EQ(tracker.summary().n_tracked, before + admitted);
  EXPECT_LE(tracker.summary().n_tracked, tracker.options().max_features);
  int checked = 0;
  for (const Feature& f : tracker.features()) {
    if (!f.reacquired) continue;
    ++checked;
    EXPECT_EQ(f.reacquired_frame, 9);
    EXPECT_GE(f.id, 20);
    EXPECT_LT((test::apply(truth.inverse(), f.position_px) - f.first_px).norm(), 0.1) << "feature " << f.id;
  }
  EXPECT_EQ(checked, admitted);
  // They track on like the others.
  tracker.track(test::render(photo, view(10), kSize, 1.0, 1.0, &rng));
  EXPECT_LT(test::positionError(tracker, view(10) * view(0).inverse()).max, 0.2);
}

TEST(Reacquire, NothingWhenEnoughAreTrackedOrHIsUnusable) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  const cv::Mat first = test::render(photo, test::viewOf(kPhotoCentre, 0, 1, kCentre), kSize);
  Tracker off({});
  off.start(first);
  EXPECT_EQ(off.reacquire(first, Mat3::Identity()), 0);  // reacquire_below = 0: never
  Tracker on({.reacquire_below = 20});
  on.start(first);
  const cv::Mat occluded = occlude(first.clone(), cv::Rect(0, 0, 160, 240));
  for (int k = 0; k < on.options().x84_frames; ++k) on.track(occluded);
  on.track(first);
  const int n = on.summary().n_tracked;
  ASSERT_LT(n, 20);
  Mat3 nan = Mat3::Identity();
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(on.reacquire(first, nan), 0);
  EXPECT_EQ(on.reacquire(first, Mat3::Zero()), 0);
  EXPECT_EQ(on.summary().n_tracked, n);
  EXPECT_GT(on.reacquire(first, Mat3::Identity()), 0);
}

TEST(Relocate, RestartsFromAHomographyAfterADropOut) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  auto view = [&](double t) { return test::viewOf(kPhotoCentre + Vec2(40 * t, -25 * t), 0.15 * t, 1.0 + 0.05 * t, kCentre); };
  Rng rng(96);
  Tracker tracker({});
  tracker.start(test::render(photo, view(0), kSize, 1.0, 1.0, &rng));
  // The drop-out: the next frame is far outside the tracker's basin.
  const cv::Mat after = test::render(photo, view(1), kSize, 0.8, 1.0, &rng);
  tracker.track(after);
  const Mat3 truth = view(1) * view(0).inverse();
  // A relocaliser's estimate, 2 px off.
  const Mat3 H = shift(1.5, 1.3) * truth;
  ASSERT_TRUE(tracker.relocate(after, H));
  EXPECT_TRUE(tracker.summary().relocated);
  const auto e = test::positionError(tracker, truth);
  EXPECT_GE(e.n, 12);
  EXPECT_LT(e.max, 0.15);
  for (const Feature& f : tracker.features()) {
    if (!f.tracked()) EXPECT_EQ(f.reason, LossReason::not_relocated);
  }
  // Tracking goes on from the relocated frame.
  const Mat3 step = view(1.02) * view(0).inverse();
  tracker.track(test::render(photo, view(1.02), kSize, 0.8, 1.0, &rng));
  EXPECT_LT(test::positionError(tracker, step).max, 0.2);
}

TEST(Relocate, AWrongHomographyChangesNothing) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  Rng rng(97);
  const Mat3 G0 = test::viewOf(kPhotoCentre, 0, 1, kCentre);
  Tracker tracker({});
  tracker.start(test::render(photo, G0, kSize, 1.0, 1.0, &rng));
  const cv::Mat frame = test::render(photo, test::viewOf(kPhotoCentre + Vec2(2, 1), 0, 1, kCentre), kSize, 1.0, 1.0, &rng);
  tracker.track(frame);
  const std::vector<Feature> before = tracker.features();
  EXPECT_FALSE(tracker.relocate(frame, shift(37.0, -23.0)));  // 44 px off: nothing converges on its window
  Mat3 nan = Mat3::Identity();
  nan(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(tracker.relocate(frame, nan));
  ASSERT_EQ(tracker.features().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(tracker.features()[i].status, before[i].status);
    EXPECT_EQ(tracker.features()[i].position_px, before[i].position_px);
  }
  EXPECT_FALSE(tracker.summary().relocated);
}

/// The long run of the bias measurement: station keeping over the photo (a wandering view with
/// roll and scale), an occluder that covers one quarter of the image for 6 frames every 25
/// frames (different quarters in turn), the homography estimated from the converged
/// correspondences each frame and reacquire() called with it. Returns the mean and final
/// homography error against the truth, px.
struct BiasRun {
  double mean = 0, max = 0, final = 0;
  double clear_mean = 0, clear_max = 0;  ///< over the frames without an occluder
  int reacquired = 0, estimated = 0;
};
BiasRun biasRun(const cv::Mat& photo, std::uint64_t seed, int frames, bool occluders) {
  Rng motion(seed), noise(seed + 1), ransac(seed + 2);
  const double a = motion.uniform(0, 6.28), b = motion.uniform(0, 6.28), c = motion.uniform(0, 6.28);
  auto view = [&](int k) {
    const double t = k / 100.0;
    return test::viewOf(kPhotoCentre + Vec2(40 * std::sin(t + a), 30 * std::sin(0.7 * t + b)),
                        0.25 * std::sin(0.5 * t + c), 1.0 + 0.08 * std::sin(0.3 * t + a), kCentre);
  };
  const Mat3 G0_inv = view(0).inverse();
  Tracker tracker({.max_features = 30, .reacquire_below = 22});
  tracker.start(test::render(photo, view(0), kSize, 1.0, 1.0, &noise));
  BiasRun r;
  int clear = 0;
  Mat3 H = Mat3::Identity();
  for (int k = 1; k <= frames; ++k) {
    cv::Mat frame = test::render(photo, view(k), kSize, 1.0, 1.0, &noise);
    const bool occluded = occluders && k % 25 < 6;
    if (occluded) {
      const int q = (k / 25) % 4;
      frame = occlude(frame, cv::Rect((q % 2) * kSize.width / 2, (q / 2) * kSize.height / 2, kSize.width / 2,
                                      kSize.height / 2));
    }
    tracker.track(frame);
    Mat3 estimate;
    if (test::estimate(tracker, estimate, ransac)) {
      H = estimate;
      ++r.estimated;
    }
    r.reacquired += tracker.reacquire(frame, H);
    if (test::estimate(tracker, estimate, ransac)) H = estimate;
    const double e = test::homographyError(H, view(k) * G0_inv, kSize);
    r.mean += e / frames;
    r.max = std::max(r.max, e);
    r.final = e;
    if (!occluded) {
      r.clear_mean += e;
      r.clear_max = std::max(r.clear_max, e);
      ++clear;
    }
  }
  r.clear_mean /= std::max(clear, 1);
  return r;
}

void printBiasRun(std::uint64_t seed, int frames, const BiasRun& with, const BiasRun& without) {
  std::printf("seed %d, %d frames: with occluders %d re-acquired, H error mean %.3f max %.3f (clear frames: mean %.3f "
              "max %.3f) final %.3f px; without: mean %.3f max %.3f final %.3f px\n",
              static_cast<int>(seed), frames, with.reacquired, with.mean, with.max, with.clear_mean, with.clear_max,
              with.final, without.mean, without.max, without.final);
}

// The measurement the bounds below come from (seed 11); run with --gtest_also_run_disabled_tests.
TEST(Reacquire, DISABLED_MeasureBiasOnSeed11) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  printBiasRun(11, 410, biasRun(photo, 11, 410, true), biasRun(photo, 11, 410, false));
}

TEST(Reacquire, RepeatedLossesAndReacquisitionsAddNoBias) {
  const cv::Mat photo = test::gravelPhoto();
  REQUIRE_PHOTO(photo);
  // Bounds from the measurement on seed 11 (above), checked on seed 12; 410 frames end 10
  // frames after an occlusion.
  const BiasRun with = biasRun(photo, 12, 410, true);
  const BiasRun without = biasRun(photo, 12, 410, false);
  printBiasRun(12, 410, with, without);
  EXPECT_GE(with.reacquired, 40);
  EXPECT_EQ(with.estimated, 410);
  // Seed 11: 0.051 px at worst on the clear frames, 0.007 px between the final errors.
  EXPECT_LT(with.clear_max, 0.1);
  EXPECT_LT(with.clear_mean, without.mean + 0.02);
  EXPECT_LT(with.final, without.final + 0.02);
}

}  // namespace seahold::tracking
