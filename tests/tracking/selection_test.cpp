#include "seahold/tracking/selection.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "texture.hpp"

namespace seahold::tracking {

TEST(Selection, AgreesWithGoodFeaturesToTrack) {
  const cv::Mat img = test::shifted(test::makeTexture({320, 240}, 11), 0, 0);
  for (const int window : {7, 13, 21}) {
    const SelectionOptions options{.max_features = 40, .window = window, .min_distance = 12.0};
    FeatureSelector selector;
    const auto& mine = selector.select(img, options);
    std::vector<cv::Point2f> theirs;
    cv::goodFeaturesToTrack(img, theirs, options.max_features, options.quality_level, options.min_distance, cv::noArray(),
                            window, false);
    ASSERT_EQ(static_cast<int>(mine.size()), options.max_features);
    int common = 0;
    for (const auto& f : mine) {
      for (const auto& p : theirs) {
        if ((f.position_px - Vec2(p.x, p.y)).norm() <= 1.0) {
          ++common;
          break;
        }
      }
    }
    // Same algorithm; ties, border handling and the last few candidates may differ.
    EXPECT_GE(common, static_cast<int>(0.8 * options.max_features)) << "window " << window;
  }
}

TEST(Selection, SortedSpacedInsideAndMatchesDirectEigenvalue) {
  const cv::Mat img = test::shifted(test::makeTexture({200, 160}, 12), 0, 0);
  const SelectionOptions options{.max_features = 25, .window = 15, .min_distance = 15.0};
  FeatureSelector selector;
  const auto selected = selector.select(img, options);
  ASSERT_EQ(selected.size(), 25u);
  const int margin = options.window / 2 + 1;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const Vec2 p = selected[i].position_px;
    EXPECT_GE(p.x(), margin);
    EXPECT_GE(p.y(), margin);
    EXPECT_LT(p.x(), img.cols - margin);
    EXPECT_LT(p.y(), img.rows - margin);
    if (i > 0) {
      EXPECT_LE(selected[i].min_eigen, selected[i - 1].min_eigen);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((selected[j].position_px - p).norm(), options.min_distance);
    const double direct = minEigenAt(img, static_cast<int>(p.x()), static_cast<int>(p.y()), options.window);
    EXPECT_NEAR(selected[i].min_eigen, direct, 1e-3 * direct);
  }
  // Selecting again on the same image gives the same features (buffers are reused, not stale).
  const auto again = selector.select(img, options);
  ASSERT_EQ(again.size(), selected.size());
  for (std::size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].position_px, selected[i].position_px);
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

TEST(SelectionOptions, RefusesBadWindows) {
  for (const int w : {5, 8, 27, 0, -3}) EXPECT_TRUE(SelectionOptions{.window = w}.validate().has_value()) << w;
  for (const int w : {7, 13, 21, 25}) EXPECT_FALSE(SelectionOptions{.window = w}.validate().has_value()) << w;
  EXPECT_TRUE(SelectionOptions{.max_features = 0}.validate().has_value());
  EXPECT_TRUE(SelectionOptions{.min_distance = -1.0}.validate().has_value());
}

}  // namespace seahold::tracking
