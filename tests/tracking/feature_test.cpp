#include "seahold/tracking/feature.hpp"

#include <gtest/gtest.h>

namespace seahold::tracking {

TEST(LossReason, EveryReasonHasADistinctName) {
  EXPECT_EQ(toString(LossReason::none), "none");
  EXPECT_EQ(toString(LossReason::left_image), "left_image");
  EXPECT_EQ(toString(LossReason::diverged), "diverged");
  EXPECT_EQ(toString(LossReason::low_texture), "low_texture");
  EXPECT_EQ(toString(LossReason::x84_outlier), "x84_outlier");
}

TEST(Feature, NewFeatureIsTrackedWithoutReason) {
  const Feature f;
  EXPECT_TRUE(f.tracked());
  EXPECT_EQ(f.reason, LossReason::none);
  EXPECT_EQ(toString(f.status), "tracked");
  EXPECT_EQ(toString(FeatureStatus::lost), "lost");
}

}  // namespace seahold::tracking
