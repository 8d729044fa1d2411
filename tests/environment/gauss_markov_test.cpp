// The Gauss-Markov process: its stationary statistics do not depend on the step.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "seahold/environment/gauss_markov.hpp"

namespace seahold::environment {
namespace {

struct Stats {
  double mean = 0, var = 0, autocorr = 0;  // autocorrelation at lag `lag_s`
};

/// Samples the process every dt over n_samples and estimates its statistics (long run: the
/// standard errors are about sd sqrt(2 tau / T) for the mean).
Stats sample(double dt, double lag_s, double duration_s, std::uint64_t seed) {
  const GaussMarkovOptions o{.mean = 0.6, .tau_s = 20.0, .sd = 0.05};
  Rng rng(seed);
  GaussMarkov gm(o, rng);
  const auto n = static_cast<std::size_t>(duration_s / dt);
  std::vector<double> x(n);
  for (auto& v : x) v = gm.step(dt, rng);
  Stats s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(n);
  for (double v : x) s.var += (v - s.mean) * (v - s.mean);
  s.var /= static_cast<double>(n);
  const auto lag = static_cast<std::size_t>(std::lround(lag_s / dt));
  double c = 0;
  for (std::size_t i = 0; i + lag < n; ++i) c += (x[i] - s.mean) * (x[i + lag] - s.mean);
  s.autocorr = c / static_cast<double>(n - lag) / s.var;
  return s;
}

TEST(GaussMarkov, StatisticsMatchAtTwoSteps) {
  // 2e5 s = 1e4 time constants: the mean's standard error is 0.05 sqrt(2 x 20 / 2e5) = 7e-4,
  // the variance's relative one about sqrt(2 tau / T) x sqrt(2) = 2 %, the autocorrelation's ~0.015.
  for (double dt : {0.01 * 20.0, 2.0 * 20.0 / 10.0}) {  // 0.2 s and 4 s
    const Stats s = sample(dt, 20.0, 2e5, 11);
    EXPECT_NEAR(s.mean, 0.6, 3e-3) << "dt " << dt;
    EXPECT_NEAR(std::sqrt(s.var), 0.05, 0.05 * 0.05) << "dt " << dt;
    EXPECT_NEAR(s.autocorr, std::exp(-1.0), 0.03) << "dt " << dt;  // e^(-tau'/tau) at tau' = tau
  }
}

TEST(GaussMarkov, OneLongStepEqualsTheStationaryDraw) {
  // Over dt >> tau the state forgets its start: mean and sd of the next value are the process's.
  const GaussMarkovOptions o{.mean = -1.0, .tau_s = 1.0, .sd = 2.0};
  Rng rng(3);
  double sum = 0, sum2 = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    GaussMarkov gm(o, rng);
    const double v = gm.step(50.0, rng);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, -1.0, 0.05);
  EXPECT_NEAR(sd, 2.0, 0.05);
}

TEST(GaussMarkov, ZeroDeviationIsTheMeanAndLimitsClip) {
  Rng rng(1);
  GaussMarkov still({.mean = 0.3, .tau_s = 5.0, .sd = 0.0}, rng);
  for (int i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(still.step(0.2, rng), 0.3);
  GaussMarkov clipped({.mean = 0.0, .tau_s = 5.0, .sd = 1.0, .min = -0.1, .max = 0.1}, rng);
  for (int i = 0; i < 1000; ++i) {
    const double v = clipped.step(0.2, rng);
    EXPECT_GE(v, -0.1);
    EXPECT_LE(v, 0.1);
  }
}

TEST(GaussMarkov, ValidateNamesTheBadField) {
  EXPECT_NE(GaussMarkovOptions{.tau_s = -1.0}.validate()->find("tau_s"), std::string::npos);
  EXPECT_NE(GaussMarkovOptions{.tau_s = 0.0}.validate()->find("tau_s"), std::string::npos);
  EXPECT_NE(GaussMarkovOptions{.sd = -0.1}.validate()->find("sd"), std::string::npos);
  EXPECT_NE(GaussMarkovOptions{.sd = NAN}.validate()->find("sd"), std::string::npos);
  EXPECT_TRUE((GaussMarkovOptions{.mean = 5.0, .max = 1.0}.validate().has_value()));
  EXPECT_FALSE(GaussMarkovOptions{}.validate().has_value());
}

}  // namespace
}  // namespace seahold::environment
