#include "seahold/tracking/tracker.hpp"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/error.hpp"
#include "seahold/geometry/homography.hpp"
#include "texture.hpp"

namespace seahold::tracking {
namespace {

cv::Mat shiftedFloat(const cv::Mat& texture, double du, double dv) {
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, du, 0, 1, dv);
  cv::Mat out;
  cv::warpAffine(texture, out, M, texture.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}

cv::Mat to8u(const cv::Mat& f) {
  cv::Mat out;
  f.convertTo(out, CV_8U);
  return out;
}

}  // namespace

TEST(Tracker, StaticCameraGivesZeroMeanInterframeDisplacement) {
  const cv::Mat texture = test::makeTexture({256, 256}, 41);
  Rng rng(41);
  Tracker tracker({.max_features = 20, .window = 13});
  ASSERT_EQ(tracker.start(test::shifted(texture, 0, 0, 2.0, &rng)).n_tracked, 20);
  double sum_u = 0, sum_v = 0, sum_u2 = 0, sum_v2 = 0;
  int n = 0;
  for (int frame = 1; frame <= 40; ++frame) {
    std::vector<Vec2> before;
    for (const auto& f : tracker.features()) before.push_back(f.position_px);
    tracker.track(test::shifted(texture, 0, 0, 2.0, &rng));
    for (const auto& f : tracker.features()) {
      if (!f.tracked()) continue;
      const Vec2 d = f.position_px - before[static_cast<std::size_t>(f.id)];
      sum_u += d.x();
      sum_v += d.y();
      sum_u2 += d.x() * d.x();
      sum_v2 += d.y() * d.y();
      ++n;
    }
  }
  EXPECT_GE(tracker.summary().n_tracked, 18);
  const double mean_u = sum_u / n, mean_v = sum_v / n;
  const double sd_u = std::sqrt(sum_u2 / n - mean_u * mean_u), sd_v = std::sqrt(sum_v2 / n - mean_v * mean_v);
  // The standard error of the mean is sd / sqrt(n) ~ 0.05 / 28; a bias would show well above it.
  EXPECT_LT(std::abs(mean_u), 4.0 * sd_u / std::sqrt(n) + 1e-4);
  EXPECT_LT(std::abs(mean_v), 4.0 * sd_v / std::sqrt(n) + 1e-4);
  EXPECT_GT(sd_u, 0.0);
  EXPECT_LT(sd_u, 0.1);  // table 5.2 reports 0.05-0.13 px on real tank images
  EXPECT_LT(sd_v, 0.1);
  for (const auto& f : tracker.features()) {
    if (f.tracked()) {
      EXPECT_LT((f.position_px - f.first_px).norm(), 0.2);
    }
  }
}

TEST(Tracker, X84RejectsInjectedOutliersThatPlainKltKeeps) {
  // The scene drifts by (0.3, 0.2) px a frame. From frame 10 on, the windows of three features
  // are progressively covered by a static foreign pattern (a shadow, a fish): each frame differs
  // little from the last, so frame-to-frame tracking keeps them, but they no longer look like
  // their first-frame windows.
  const cv::Mat texture = test::makeTexture({256, 256}, 42);
  const cv::Mat foreign = test::makeTexture({256, 256}, 43);
  const Vec2 v(0.3, 0.2);
  const std::vector<int> corrupted = {2, 7, 12};
  for (const bool x84 : {true, false}) {
    // Without X84 this is the thesis's plain frame-to-frame KLT (reference registration would
    // itself stop converging on the covered windows).
    Tracker tracker({.max_features = 20, .window = 21, .x84 = x84, .reference_registration = x84});
    ASSERT_EQ(tracker.start(to8u(shiftedFloat(texture, 0, 0))).n_tracked, 20);
    std::vector<cv::Rect> regions;
    for (const int id : corrupted) {
      const Vec2 p = tracker.features()[static_cast<std::size_t>(id)].first_px + 10.0 * v;
      regions.emplace_back(static_cast<int>(p.x()) - 22, static_cast<int>(p.y()) - 22, 45, 45);
    }
    for (int frame = 1; frame <= 30; ++frame) {
      cv::Mat img = shiftedFloat(texture, v.x() * frame, v.y() * frame);
      const float alpha = static_cast<float>(std::clamp((frame - 10) / 10.0, 0.0, 1.0));
      for (const cv::Rect& roi : regions) {
        const cv::Rect r = roi & cv::Rect(0, 0, img.cols, img.rows);
        cv::Mat blended = (1.0f - alpha) * img(r) + alpha * foreign(r);
        blended.copyTo(img(r));
      }
      tracker.track(to8u(img));
    }
    int clean_lost = 0;
    for (const auto& f : tracker.features()) {
      const bool is_corrupted = std::find(corrupted.begin(), corrupted.end(), f.id) != corrupted.end();
      if (is_corrupted && x84) {
        EXPECT_FALSE(f.tracked()) << "feature " << f.id;
        EXPECT_EQ(f.reason, LossReason::x84_outlier) << "feature " << f.id;
      } else if (is_corrupted) {
        EXPECT_TRUE(f.tracked()) << "plain KLT keeps feature " << f.id;
      } else if (!f.tracked() && f.reason != LossReason::left_image) {
        // A clean feature whose window overlaps a covered region is partly covered too.
        const cv::Rect window(static_cast<int>(f.position_px.x()) - 10, static_cast<int>(f.position_px.y()) - 10, 21, 21);
        bool overlaps = false;
        for (const cv::Rect& roi : regions) overlaps = overlaps || (window & roi).area() > 0;
        clean_lost += overlaps ? 0 : 1;
      }
    }
    EXPECT_LE(clean_lost, 1) << (x84 ? "x84 on" : "x84 off");
  }
}

TEST(Tracker, PyramidFollowsATenPixelJumpTheSingleLevelTrackerLoses) {
  const cv::Mat texture = test::makeTexture({320, 320}, 44);
  const cv::Mat first = test::shifted(texture, 0, 0);
  const cv::Mat jumped = test::shifted(texture, 10.0, 4.0);
  int good_single = 0, good_pyramid = 0, in_view = 0;
  for (const int levels : {1, 3}) {
    Tracker tracker({.max_features = 20, .window = 21, .levels = levels});
    tracker.start(first);
    tracker.track(jumped);
    for (const auto& f : tracker.features()) {
      const bool good = f.tracked() && (f.position_px - f.first_px - Vec2(10.0, 4.0)).norm() < 0.1;
      (levels == 1 ? good_single : good_pyramid) += good ? 1 : 0;
      const Vec2 moved = f.first_px + Vec2(10.0, 4.0);
      if (levels == 3 && moved.x() < 320 - 13 && moved.y() < 320 - 13) ++in_view;
      if (!f.tracked()) {
        EXPECT_NE(f.reason, LossReason::none);
      }
    }
  }
  // Features whose window the jump carries out of the image are lost (left_image), not counted.
  EXPECT_GE(good_pyramid, in_view - 1);
  EXPECT_GE(in_view, 12);
  EXPECT_LE(good_single, 5);
}

TEST(Tracker, FeaturesLeavingTheImageSaySo) {
  const cv::Mat texture = test::makeTexture({200, 200}, 45);
  Tracker tracker({.max_features = 20, .window = 15, .levels = 2});
  tracker.start(test::shifted(texture, 0, 0));
  for (int frame = 1; frame <= 100; ++frame) tracker.track(test::shifted(texture, 2.0 * frame, 0.0));
  int left = 0;
  for (const auto& f : tracker.features()) {
    EXPECT_FALSE(f.tracked());
    left += f.reason == LossReason::left_image ? 1 : 0;
    if (f.reason == LossReason::left_image) {
      EXPECT_GT(f.position_px.x(), 200 - 15);
      EXPECT_NEAR(f.lost_frame, (200 - 8 - f.first_px.x()) / 2.0, 3.0);
    }
  }
  EXPECT_GE(left, 18);
}

TEST(Tracker, BlankAndTinyImagesGiveNoFeaturesAndNoCrash) {
  Tracker tracker({});
  const cv::Mat blank(240, 320, CV_8UC1, cv::Scalar(128));
  EXPECT_EQ(tracker.start(blank).n_tracked, 0);
  EXPECT_EQ(tracker.track(blank).n_tracked, 0);
  const cv::Mat one(1, 1, CV_8UC1, cv::Scalar(3));
  EXPECT_EQ(tracker.start(one).n_tracked, 0);
  EXPECT_EQ(tracker.track(one).n_tracked, 0);
}

TEST(Tracker, TextureVanishingMidSequenceIsLowTexture) {
  const cv::Mat texture = test::makeTexture({200, 200}, 46);
  Tracker tracker({.max_features = 10, .window = 13, .x84 = false});
  tracker.start(test::shifted(texture, 0, 0));
  tracker.track(cv::Mat(200, 200, CV_8UC1, cv::Scalar(90)));  // the lamp fails: a flat frame
  tracker.track(cv::Mat(200, 200, CV_8UC1, cv::Scalar(90)));
  for (const auto& f : tracker.features()) {
    EXPECT_FALSE(f.tracked());
    EXPECT_TRUE(f.reason == LossReason::low_texture || f.reason == LossReason::diverged ||
                f.reason == LossReason::left_image)
        << toString(f.reason);
  }
}

TEST(TrackerOptions, BadValuesAreRefused) {
  for (const int w : {5, 6, 14, 27}) EXPECT_THROW(Tracker({.window = w}), InputError) << w;
  EXPECT_THROW(Tracker({.levels = 0}), InputError);
  EXPECT_THROW(Tracker({.max_features = 0}), InputError);
  EXPECT_THROW(Tracker({.x84_k = -1.0}), InputError);
  EXPECT_NO_THROW(Tracker({.window = 7}));
  EXPECT_NO_THROW(Tracker({.window = 25, .levels = 4}));
}

TEST(Tracker, ViSPMire2TracksFiftyFramesOnAPlane) {
  const std::filesystem::path dir = test::testDataDir() / "mire-2";
  if (!std::filesystem::exists(dir / "image.0051.pgm")) {
    GTEST_SKIP() << "no ViSP mire-2 frames in " << dir << ": run scripts/fetch_test_data.sh first";
  }
  auto frame = [&](int i) {
    char name[32];
    std::snprintf(name, sizeof(name), "image.%04d.pgm", i);
    return cv::imread((dir / name).string(), cv::IMREAD_GRAYSCALE);
  };
  const cv::Mat first = frame(1);
  ASSERT_FALSE(first.empty());
  // The target is planar: first -> current positions of the tracked features are related by a
  // homography; its RMS residual measures how consistently the features were tracked. With the
  // block-scored selection all 20 features lie on the plane, so every X84 reject of the thesis's
  // tracker (frame to frame, X84 on one frame) is a feature dropped while still on the plane;
  // the default tracker (reference registration, X84 over 3 frames) keeps more of them.
  const TrackerOptions thesis{.max_features = 20, .window = 21, .levels = 3, .photometric_normalisation = false,
                              .reference_registration = false, .x84_frames = 1};
  const TrackerOptions defaults{.max_features = 20, .window = 21};
  int kept[2] = {0, 0};
  double rms[2] = {0, 0};
  for (const int mode : {0, 1}) {
    Tracker tracker(mode == 0 ? defaults : thesis);
    ASSERT_EQ(tracker.start(first).n_tracked, 20);
    for (int i = 2; i <= 51; ++i) tracker.track(frame(i));
    std::string lost;
    for (const auto& f : tracker.features()) {
      if (!f.tracked()) lost += " " + std::to_string(f.id) + ":" + std::string(toString(f.reason)) + "@" + std::to_string(f.lost_frame) + "(" + std::to_string(f.residual) + ")";
    }
    kept[mode] = tracker.summary().n_tracked;
    EXPECT_GE(kept[mode], 12) << "lost:" << lost;
    const camera::Intrinsics K{.alpha_x = 600, .alpha_y = 600, .x0 = first.cols / 2.0, .y0 = first.rows / 2.0,
                               .width = first.cols, .height = first.rows};
    std::vector<Vec2> m_d, m_c;
    for (const auto& f : tracker.features()) {
      if (!f.tracked()) continue;
      m_d.push_back(camera::normalisedFromPixel(K, f.first_px));
      m_c.push_back(camera::normalisedFromPixel(K, f.position_px));
    }
    const auto fit = geometry::fitHomographyDlt(m_d, m_c);
    ASSERT_TRUE(fit.has_value()) << fit.message();
    rms[mode] = fit->rms_transfer_error * K.alpha_x;
    EXPECT_LT(rms[mode], 0.5);
  }
  std::printf("mire-2 after 50 frames: defaults %d of 20 tracked, homography RMS %.3f px; thesis tracker %d, %.3f px\n",
              kept[0], rms[0], kept[1], rms[1]);
  EXPECT_GE(kept[0], kept[1]);
}

}  // namespace seahold::tracking
