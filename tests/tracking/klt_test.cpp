#include "seahold/tracking/klt.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "seahold/tracking/selection.hpp"
#include "texture.hpp"

namespace seahold::tracking {
namespace {

struct Pair {
  Pyramid prev, cur;
  std::vector<SelectedFeature> features;
};

Pair makePair(const cv::Mat& texture, double du, double dv, int levels, int window) {
  Pair p;
  const cv::Mat a = test::shifted(texture, 0, 0);
  const cv::Mat b = test::shifted(texture, du, dv);
  p.prev.build(a, levels);
  p.cur.build(b, levels);
  FeatureSelector selector;
  p.features = selector.select(a, {.max_features = 20, .window = window, .min_distance = 20.0});
  return p;
}

}  // namespace

TEST(Pyramid, LevelsEqualCvPyrDownExactly) {
  for (const cv::Size size : {cv::Size(320, 240), cv::Size(201, 97), cv::Size(7, 5), cv::Size(12, 9)}) {
    cv::Mat img(size, CV_8UC1);
    cv::randu(img, 0, 256);
    Pyramid p;
    p.build(img, 4);
    cv::Mat expected = img;
    // Equal wherever the level reduced has at least 3 pixels each way (cv::pyrDown treats
    // narrower images specially; the tracker's levels are never that small).
    for (int l = 1; l < 4 && expected.cols >= 3 && expected.rows >= 3; ++l) {
      cv::Mat next;
      cv::pyrDown(expected, next, cv::Size((expected.cols + 1) / 2, (expected.rows + 1) / 2));
      expected = next;
      ASSERT_EQ(p.level(l).size(), expected.size()) << size << " level " << l;
      EXPECT_EQ(cv::norm(p.level(l), expected, cv::NORM_INF), 0.0) << size << " level " << l;
    }
  }
}

TEST(Klt, RecoversSubPixelShiftsOfAnExactlyShiftedTexture) {
  const cv::Mat first = test::wavesImage({200, 200}, 0.0, 0.0, 21);
  for (const auto& [du, dv] : std::vector<std::pair<double, double>>{{0.3, -0.2}, {-0.75, 0.55}, {1.6, 0.9}, {-2.4, -1.3}}) {
    const cv::Mat moved = test::wavesImage({200, 200}, du, dv, 21);
    for (const int window : {13, 21}) {
      Pair p;
      p.prev.build(first, 1);
      p.cur.build(moved, 1);
      FeatureSelector selector;
      p.features = selector.select(first, {.max_features = 20, .window = window, .min_distance = 20.0});
      KltTracker klt({.window = window, .levels = 1});
      ASSERT_EQ(p.features.size(), 20u);
      for (const auto& f : p.features) {
        const KltResult r = klt.track(p.prev, p.cur, f.position_px, f.position_px);
        ASSERT_TRUE(r.tracked()) << toString(r.reason);
        EXPECT_NEAR(r.position_px.x() - f.position_px.x(), du, 0.05) << "window " << window;
        EXPECT_NEAR(r.position_px.y() - f.position_px.y(), dv, 0.05) << "window " << window;
      }
    }
  }
}

TEST(Klt, PyramidTracksATenPixelShiftThatOneLevelLoses) {
  const cv::Mat texture = test::makeTexture({320, 320}, 22);
  const double du = 10.0, dv = -6.0;
  int single_ok = 0, pyramid_ok = 0, n = 0;
  Pair p1 = makePair(texture, du, dv, 1, 15);
  Pair p3 = makePair(texture, du, dv, 3, 15);
  KltTracker single({.window = 15, .levels = 1});
  KltTracker pyramid({.window = 15, .levels = 3});
  for (const auto& f : p1.features) {
    const Vec2 truth = f.position_px + Vec2(du, dv);
    const KltResult a = single.track(p1.prev, p1.cur, f.position_px, f.position_px);
    const KltResult b = pyramid.track(p3.prev, p3.cur, f.position_px, f.position_px);
    single_ok += a.tracked() && (a.position_px - truth).norm() < 0.1 ? 1 : 0;
    pyramid_ok += b.tracked() && (b.position_px - truth).norm() < 0.1 ? 1 : 0;
    ++n;
  }
  EXPECT_GE(pyramid_ok, n - 2);
  EXPECT_LE(single_ok, n / 2);
  EXPECT_GE(pyramid_ok - single_ok, n / 3);
}

TEST(Klt, PhotometricNormalisationToleratesGainAndOffset) {
  const cv::Mat texture = test::makeTexture({256, 256}, 23);
  const cv::Mat a = test::shifted(texture, 0, 0);
  cv::Mat b;
  test::shifted(texture, 0.4, -0.6).convertTo(b, CV_8U, 0.7, 20.0);  // darker, lifted
  Pyramid pa, pb;
  pa.build(a, 1);
  pb.build(b, 1);
  FeatureSelector selector;
  const auto features = selector.select(a, {.max_features = 15, .window = 21, .min_distance = 20.0});
  KltTracker plain({.window = 21});
  KltTracker normalised({.window = 21, .photometric_normalisation = true});
  double err_plain = 0, err_norm = 0;
  for (const auto& f : features) {
    const Vec2 truth = f.position_px + Vec2(0.4, -0.6);
    const KltResult rn = normalised.track(pa, pb, f.position_px, f.position_px);
    ASSERT_TRUE(rn.tracked());
    err_norm = std::max(err_norm, (rn.position_px - truth).norm());
    const KltResult rp = plain.track(pa, pb, f.position_px, f.position_px);
    err_plain = std::max(err_plain, rp.tracked() ? (rp.position_px - truth).norm() : 1e9);
  }
  EXPECT_LT(err_norm, 0.05);
  EXPECT_LT(err_norm, err_plain);
}

TEST(Klt, ReportsLeftImageAndLowTexture) {
  const cv::Mat texture = test::makeTexture({128, 128}, 24);
  Pyramid a, b;
  a.build(test::shifted(texture, 0, 0), 1);
  b.build(test::shifted(texture, 0, 0), 1);
  KltTracker klt({.window = 21});
  EXPECT_EQ(klt.track(a, b, Vec2(5, 60), Vec2(5, 60)).reason, LossReason::left_image);
  EXPECT_EQ(klt.track(a, b, Vec2(60, 60), Vec2(125, 60)).reason, LossReason::left_image);

  cv::Mat flat = test::shifted(texture, 0, 0);
  flat(cv::Rect(30, 30, 60, 60)).setTo(90);
  Pyramid fa, fb;
  fa.build(flat, 1);
  fb.build(flat, 1);
  const KltResult r = klt.track(fa, fb, Vec2(60, 60), Vec2(60, 60));
  EXPECT_EQ(r.reason, LossReason::low_texture);
  EXPECT_LT(r.min_eigen, 5.0);
}

TEST(Klt, DissimilarWindowDiverges) {
  Pyramid a, b;
  a.build(test::shifted(test::makeTexture({128, 128}, 25), 0, 0), 1);
  b.build(test::shifted(test::makeTexture({128, 128}, 26), 0, 0), 1);
  KltTracker klt({.window = 21, .max_residual = 20.0});
  EXPECT_EQ(klt.track(a, b, Vec2(64, 64), Vec2(64, 64)).reason, LossReason::diverged);
}

TEST(KltOptions, RefusesBadWindowsAndLevels) {
  for (const int w : {5, 6, 20, 27}) EXPECT_TRUE(KltOptions{.window = w}.validate().has_value()) << w;
  for (const int w : {7, 9, 17, 25}) EXPECT_FALSE(KltOptions{.window = w}.validate().has_value()) << w;
  EXPECT_TRUE(KltOptions{.levels = 0}.validate().has_value());
  EXPECT_TRUE(KltOptions{.levels = 7}.validate().has_value());
  EXPECT_TRUE(KltOptions{.epsilon_px = 0.0}.validate().has_value());
}

}  // namespace seahold::tracking
