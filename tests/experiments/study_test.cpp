// Monte-Carlo studies: quantiles as numpy computes them, and a small study of a seeded current.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "seahold/core/error.hpp"
#include "seahold/experiments/study.hpp"

namespace seahold::experiments {
namespace {

TEST(Quantile, IsNumpysLinearInterpolation) {
  // numpy.quantile([3, 1, 4, 1, 5], [0.05, 0.5, 0.95]) = [1.0, 3.0, 4.8]
  EXPECT_DOUBLE_EQ(quantile({3, 1, 4, 1, 5}, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(quantile({3, 1, 4, 1, 5}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({3, 1, 4, 1, 5}, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(quantile({2.5}, 0.95), 2.5);
}

TEST(Study, SeedsVaryAGaussMarkovCurrent) {
  const auto dir = std::filesystem::temp_directory_path() / ("seahold-study-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const StudyResult r = runStudy({.base = {.file = std::nullopt, .preset = "angus-gm-current", .sets = {"duration=150"}},
                                  .runs = 6, .jobs = 2},
                                 dir);
  ASSERT_EQ(r.sweep.runs.size(), 6u);
  int n = 0;
  for (const auto& [status, count] : r.status_counts) n += count;
  EXPECT_EQ(n, 6);
  const Distribution& excursion = r.distributions[1];
  EXPECT_EQ(excursion.count, 6);
  EXPECT_LT(excursion.min, excursion.max);  // the seeds give different currents, so different runs
  EXPECT_LE(excursion.q05, excursion.q50);
  EXPECT_LE(excursion.q50, excursion.q95);
  EXPECT_TRUE(std::filesystem::exists(dir / "study.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "results.csv"));
  std::filesystem::remove_all(dir);
}

TEST(Study, RefusesABadRunCount) {
  EXPECT_THROW(runStudy({.base = {}, .runs = 0}, std::filesystem::temp_directory_path() / "seahold-study-none"), InputError);
}

}  // namespace
}  // namespace seahold::experiments
