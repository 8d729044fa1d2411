#include "seahold/tracking/x84.hpp"

#include <gtest/gtest.h>

#include "seahold/core/random.hpp"

namespace seahold::tracking {

TEST(X84, MedianAndMadOfAKnownSet) {
  const std::vector<double> r = {1.0, 2.0, 3.0, 4.0, 100.0};
  std::vector<double> scratch;
  const X84Result x = x84Rule(r, 5.2, 0.0, scratch);
  ASSERT_TRUE(x.applied);
  EXPECT_DOUBLE_EQ(x.median, 3.0);
  EXPECT_DOUBLE_EQ(x.mad, 1.0);  // |r - 3| = 2 1 0 1 97
  EXPECT_DOUBLE_EQ(x.threshold, 3.0 + 5.2);
  EXPECT_EQ(x.n_outliers, 1);
  EXPECT_TRUE(isX84Outlier(x, 100.0));
  EXPECT_FALSE(isX84Outlier(x, 4.0));
}

TEST(X84, EvenCountMedianIsTheMeanOfTheMiddlePair) {
  const std::vector<double> r = {4.0, 1.0, 3.0, 2.0};
  std::vector<double> scratch;
  EXPECT_DOUBLE_EQ(x84Rule(r, 5.2, 0.0, scratch).median, 2.5);
}

TEST(X84, GaussianSampleKeepsAlmostAllAndRejectsGrossOutliers) {
  Rng rng(84);
  std::vector<double> r;
  for (int i = 0; i < 2000; ++i) r.push_back(rng.normal(10.0, 1.0));
  std::vector<double> scratch;
  const X84Result clean = x84Rule(r, 5.2, 0.0, scratch);
  EXPECT_NEAR(clean.mad, 0.6745, 0.05);  // MAD = 0.6745 sigma
  EXPECT_LE(clean.n_outliers, 2);        // 5.2 MAD = 3.5 sigma: one-sided tail 2.3e-4
  for (int i = 0; i < 900; ++i) r.push_back(50.0 + i);  // 31 % gross outliers: below the 50 % breakdown
  const X84Result dirty = x84Rule(r, 5.2, 0.0, scratch);
  EXPECT_GE(dirty.n_outliers, 900);
  EXPECT_LE(dirty.n_outliers, 905);
}

TEST(X84, LowResidualsAreNeverOutliers) {
  const std::vector<double> r = {5.0, 5.1, 4.9, 5.0, 0.0};
  std::vector<double> scratch;
  EXPECT_EQ(x84Rule(r, 5.2, 0.0, scratch).n_outliers, 0);
}

TEST(X84, MadFloorKeepsIdenticalResidualsAndTooFewIsNotApplied) {
  const std::vector<double> same = {1.0, 1.0, 1.0, 1.0, 1.2};
  std::vector<double> scratch;
  EXPECT_EQ(x84Rule(same, 5.2, 0.0, scratch).n_outliers, 1);  // MAD = 0 rejects any deviation
  EXPECT_EQ(x84Rule(same, 5.2, 0.1, scratch).n_outliers, 0);
  const std::vector<double> two = {1.0, 100.0};
  const X84Result x = x84Rule(two, 5.2, 0.0, scratch);
  EXPECT_FALSE(x.applied);
  EXPECT_FALSE(isX84Outlier(x, 100.0));
}

}  // namespace seahold::tracking
