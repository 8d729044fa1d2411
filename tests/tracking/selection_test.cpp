#include "seahold/tracking/selection.hpp"

#include <algorithm>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "texture.hpp"

namespace seahold::tracking {
namespace {

/// The region where the selector may put a feature, as a mask for cv::goodFeaturesToTrack.
cv::Mat interior(cv::Size size, const SelectionOptions& o) {
  const int margin = o.window / 2 + 1 + o.border;
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(margin, margin, size.width - 2 * margin, size.height - 2 * margin)).setTo(255);
  return mask;
}

std::vector<Vec2> positions(const std::vector<SelectedFeature>& fs) {
  std::vector<Vec2> out;
  for (const auto& f : fs) out.push_back(f.position_px);
  return out;
}

}  // namespace

// Oracle: with the acceptance test off, selection is cv::goodFeaturesToTrack with the same
// blockSize, qualityLevel and minDistance, restricted to the selector's margin.
TEST(Selection, IsGoodFeaturesToTrackWithTheSameBlock) {
  const cv::Mat img = test::shifted(test::makeTexture({320, 240}, 11), 0, 0);
  for (const int block : {3, 5, 7}) {
    for (const double min_distance : {0.0, 8.0, 20.0}) {
      const SelectionOptions options{
          .max_features = 60, .window = 21, .block = block, .min_distance = min_distance, .min_eigen = 0.0};
      FeatureSelector selector;
      const auto& mine = selector.select(img, options);
      std::vector<cv::Point2f> theirs;
      cv::goodFeaturesToTrack(img, theirs, options.max_features, options.quality_level, options.min_distance,
                              interior(img.size(), options), block, false);
      ASSERT_EQ(mine.size(), theirs.size()) << "block " << block << " min_distance " << min_distance;
      int same = 0;
      for (std::size_t i = 0; i < mine.size(); ++i)
        same += (mine[i].position_px - Vec2(theirs[i].x, theirs[i].y)).norm() < 1e-9 ? 1 : 0;
      // The same corners in the same order; two scores equal to float rounding may swap.
      EXPECT_GE(same, static_cast<int>(mine.size()) - 2) << "block " << block << " min_distance " << min_distance;
    }
  }
}

TEST(Selection, SortedSpacedInsideAndScoresMatchDirectEigenvalues) {
  const cv::Mat img = test::shifted(test::makeTexture({200, 160}, 12), 0, 0);
  const SelectionOptions options{.max_features = 25, .window = 15, .block = 5, .min_distance = 15.0};
  FeatureSelector selector;
  const auto selected = selector.select(img, options);
  ASSERT_EQ(selected.size(), 25u);
  const int margin = options.window / 2 + 1 + options.border;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const Vec2 p = selected[i].position_px;
    EXPECT_GE(p.x(), margin);
    EXPECT_GE(p.y(), margin);
    EXPECT_LT(p.x(), img.cols - margin);
    EXPECT_LT(p.y(), img.rows - margin);
    if (i > 0) {
      EXPECT_LE(selected[i].score, selected[i - 1].score);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((selected[j].position_px - p).norm(), options.min_distance);
    const int u = static_cast<int>(p.x()), v = static_cast<int>(p.y());
    const double block = minEigenAt(img, u, v, options.block);
    EXPECT_NEAR(selected[i].score, block, 1e-3 * block);
    EXPECT_EQ(selected[i].min_eigen, minEigenAt(img, u, v, options.window));
    EXPECT_GE(selected[i].min_eigen, options.min_eigen);
  }
  // Selecting again on the same image gives the same features (buffers are reused, not stale).
  const auto again = selector.select(img, options);
  ASSERT_EQ(again.size(), selected.size());
  for (std::size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].position_px, selected[i].position_px);
}

// The acceptance test rejects candidates whose tracking window is ill conditioned, however
// strong their block score.
TEST(Selection, WindowEigenvalueIsAnAcceptanceTest) {
  const cv::Mat img = test::shifted(test::makeTexture({240, 200}, 13), 0, 0);
  SelectionOptions options{.max_features = 30, .window = 21, .min_distance = 8.0, .min_eigen = 0.0};
  FeatureSelector selector;
  std::vector<double> window_eigs;
  for (const auto& f : selector.select(img, options)) window_eigs.push_back(f.min_eigen);
  ASSERT_EQ(window_eigs.size(), 30u);
  std::sort(window_eigs.begin(), window_eigs.end());
  options.min_eigen = window_eigs[15];  // half of them fall below
  for (const auto& f : selector.select(img, options)) EXPECT_GE(f.min_eigen, options.min_eigen);
  options.min_eigen = 1e9;
  EXPECT_TRUE(selector.select(img, options).empty());
}

// Adding features away from existing ones continues the greedy selection: seeded with the first
// k features of a full selection, it returns exactly the other N - k.
TEST(Selection, AddingAwayFromExistingContinuesTheSelection) {
  const cv::Mat img = test::shifted(test::makeTexture({320, 240}, 14), 0, 0);
  const SelectionOptions options{.max_features = 40, .window = 21, .min_distance = 16.0};
  FeatureSelector selector;
  const std::vector<Vec2> all = positions(selector.select(img, options));
  ASSERT_EQ(all.size(), 40u);
  const std::vector<Vec2> first(all.begin(), all.begin() + 15);
  const std::vector<Vec2> added = positions(selector.select(img, options, first, 25));
  ASSERT_EQ(added.size(), 25u);
  for (std::size_t i = 0; i < added.size(); ++i) EXPECT_EQ(added[i], all[15 + i]) << i;
  // Existing positions anywhere (even off the image or not finite) are respected or ignored.
  const std::vector<Vec2> odd{Vec2(-3.0, 50.0), Vec2(1e6, 1e6), Vec2(std::nan(""), 4.0), all[0]};
  for (const Vec2& p : positions(selector.select(img, options, odd, 10)))
    for (const Vec2& q : odd)
      if (q.allFinite()) {
        EXPECT_GE((p - q).norm(), options.min_distance);
      }
  EXPECT_TRUE(selector.select(img, options, first, 0).empty());
}

TEST(Selection, MaskLimitsWhereFeaturesAreAdded) {
  const cv::Mat img = test::shifted(test::makeTexture({320, 240}, 15), 0, 0);
  const SelectionOptions options{.max_features = 40, .window = 21, .min_distance = 10.0};
  cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(160, 0, 160, 240)).setTo(1);
  FeatureSelector selector;
  const auto& added = selector.select(img, options, {}, 20, mask);
  ASSERT_EQ(added.size(), 20u);
  for (const auto& f : added) EXPECT_GE(f.position_px.x(), 160.0);
  EXPECT_THROW(selector.select(img, options, {}, 20, cv::Mat(10, 10, CV_8UC1)), std::exception);
}

TEST(Selection, GridBoundsFeaturesPerCell) {
  // Texture only on the left third plus a weak texture elsewhere: without a grid the features
  // crowd the strong third; with a 3 x 3 grid at most 2 per cell, they spread.
  cv::Mat tex = test::makeTexture({300, 300}, 16);
  tex(cv::Rect(100, 0, 200, 300)) = 128.0 + 0.3 * (tex(cv::Rect(100, 0, 200, 300)) - 128.0);
  const cv::Mat img = test::shifted(tex, 0, 0);
  SelectionOptions options{.max_features = 18, .window = 21, .min_distance = 5.0, .quality_level = 0.0, .min_eigen = 0.0};
  FeatureSelector selector;
  auto leftCount = [&] {
    int n = 0;
    for (const auto& f : selector.select(img, options)) n += f.position_px.x() < 100 ? 1 : 0;
    return n;
  };
  EXPECT_EQ(leftCount(), 18);
  options.grid = 3;
  std::vector<int> count(9, 0);
  const auto& gridded = selector.select(img, options);
  ASSERT_EQ(gridded.size(), 18u);
  for (const auto& f : gridded) ++count[static_cast<int>(f.position_px.y() / 100) * 3 + static_cast<int>(f.position_px.x() / 100)];
  for (const int c : count) EXPECT_EQ(c, 2);
}

TEST(Selection, BlankImageHasNoFeatures) {
  FeatureSelector selector;
  const cv::Mat blank(240, 320, CV_8UC1, cv::Scalar(100));
  EXPECT_TRUE(selector.select(blank, {}).empty());
  // A smooth ramp has gradient in one direction only: lambda_min = 0.
  cv::Mat ramp(240, 320, CV_8UC1);
  for (int r = 0; r < ramp.rows; ++r)
    for (int c = 0; c < ramp.cols; ++c) ramp.at<unsigned char>(r, c) = static_cast<unsigned char>(c * 255 / 320);
  EXPECT_TRUE(selector.select(ramp, {}).empty());
}

TEST(Selection, TinyImagesGiveNothingAndNeverCrash) {
  FeatureSelector selector;
  EXPECT_TRUE(selector.select(cv::Mat(1, 1, CV_8UC1, cv::Scalar(7)), {}).empty());
  EXPECT_TRUE(selector.select(cv::Mat(20, 20, CV_8UC1, cv::Scalar(7)), {}).empty());
}

TEST(SelectionOptions, RefusesBadValues) {
  for (const int w : {5, 8, 27, 0, -3}) EXPECT_TRUE(SelectionOptions{.window = w}.validate().has_value()) << w;
  for (const int w : {7, 13, 21, 25}) EXPECT_FALSE(SelectionOptions{.window = w}.validate().has_value()) << w;
  for (const int b : {1, 2, 4, 23, -3}) EXPECT_TRUE((SelectionOptions{.window = 21, .block = b}.validate().has_value())) << b;
  for (const int b : {3, 5, 21}) EXPECT_FALSE((SelectionOptions{.window = 21, .block = b}.validate().has_value())) << b;
  EXPECT_TRUE(SelectionOptions{.max_features = 0}.validate().has_value());
  EXPECT_TRUE(SelectionOptions{.min_distance = -1.0}.validate().has_value());
  EXPECT_TRUE(SelectionOptions{.min_distance = std::nan("")}.validate().has_value());
  EXPECT_TRUE(SelectionOptions{.grid = -1}.validate().has_value());
  EXPECT_TRUE(SelectionOptions{.min_eigen = std::nan("")}.validate().has_value());
}

}  // namespace seahold::tracking
