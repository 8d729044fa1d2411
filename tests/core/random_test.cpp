#include "seahold/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace seahold {
namespace {

// Sample mean and (unbiased) variance.
struct Moments {
  double mean = 0.0, var = 0.0;
};
template <class Draw>
Moments moments(int n, Draw draw) {
  double s = 0.0, s2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = draw();
    s += x;
    s2 += x * x;
  }
  return {s / n, (s2 - s * s / n) / (n - 1)};
}

TEST(Rng, EngineIsTheStandardMersenneTwister) {
  // [rand.predef]: the 10000th output of a default-seeded (5489) mt19937_64 is 9981545732273789042.
  Rng rng(5489u);
  std::uint64_t x = 0;
  for (int k = 0; k < 10000; ++k) x = rng.engine()();
  EXPECT_EQ(x, 9981545732273789042ull);
}

TEST(Rng, StreamSeedIsFnv1aThenSplitmix64) {
  // The FNV-1a offset basis xor-ed with the seed starts the hash, so seed = basis and an empty
  // purpose leave h = 0 and the seed is splitmix64's first output from state 0; seed =
  // basis ^ 0x9e3779b97f4a7c15 gives its second. Published splitmix64 outputs from state 0:
  // 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4.
  constexpr std::uint64_t kBasis = 1469598103934665603ull;
  using Pair = std::pair<std::uint64_t, std::uint64_t>;
  for (const auto& [seed, engine_seed] : {Pair{kBasis, 0xe220a8397b1dcdafull},
                                          Pair{kBasis ^ 0x9e3779b97f4a7c15ull, 0x6e789e6aa1b965f4ull}}) {
    Rng a = Rng::stream(seed, "");
    std::mt19937_64 b(engine_seed);
    for (int k = 0; k < 100; ++k) ASSERT_EQ(a.engine()(), b()) << k;
  }
}

TEST(Rng, StreamsAreDeterminedBySeedAndName) {
  auto draws = [](std::uint64_t seed, const char* name) {
    Rng r = Rng::stream(seed, name);
    std::vector<std::uint64_t> v(64);
    for (auto& x : v) x = r.engine()();
    return v;
  };
  EXPECT_EQ(draws(1, "fault.jitter"), draws(1, "fault.jitter"));
  EXPECT_NE(draws(1, "fault.jitter"), draws(2, "fault.jitter"));
  EXPECT_NE(draws(1, "fault.jitter"), draws(1, "fault.jitteR"));  // one bit of one character
  EXPECT_NE(draws(1, "ab"), draws(1, "ba"));                      // order matters
  // A stream is not the plain seeded engine.
  Rng plain(1);
  EXPECT_NE(draws(1, "")[0], plain.engine()());
}

TEST(Rng, StreamsOfOneSeedAreUncorrelated) {
  // Sample correlation of n independent pairs: s.d. 1/sqrt(n); 5 s.d. bound.
  const int n = 20000;
  Rng a = Rng::stream(7, "sensor.noise"), b = Rng::stream(7, "rig.axis.X");
  double sab = 0, sa = 0, sb = 0, saa = 0, sbb = 0;
  for (int k = 0; k < n; ++k) {
    const double x = a.normal(), y = b.normal();
    sab += x * y; sa += x; sb += y; saa += x * x; sbb += y * y;
  }
  const double r = (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
  EXPECT_LT(std::abs(r), 5.0 / std::sqrt(n)) << r;
}

TEST(Rng, NormalHasTheRequestedMeanAndVariance) {
  // Mean: s.d. sigma / sqrt(n); variance: s.d. sigma^2 sqrt(2 / (n - 1)); 5 s.d. bounds.
  const int n = 40000;
  const double mu = 0.213, sigma = 0.115;
  Rng rng = Rng::stream(3, "normal");
  const Moments m = moments(n, [&] { return rng.normal(mu, sigma); });
  EXPECT_NEAR(m.mean, mu, 5.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(m.var, sigma * sigma, 5.0 * sigma * sigma * std::sqrt(2.0 / (n - 1)));
}

TEST(Rng, UniformHasTheRequestedMeanAndVariance) {
  // U(lo, hi): mean (lo + hi) / 2, variance w^2 / 12, w = hi - lo; the sample mean has s.d.
  // w / sqrt(12 n), the sample variance s.d. w^2 sqrt((1/80 - 1/144) / n) = w^2 / sqrt(180 n).
  const int n = 40000;
  const double lo = -2.0, hi = 5.0, w = hi - lo;
  Rng rng = Rng::stream(3, "uniform");
  double min = hi, max = lo;
  const Moments m = moments(n, [&] {
    const double x = rng.uniform(lo, hi);
    min = std::min(min, x);
    max = std::max(max, x);
    return x;
  });
  EXPECT_GE(min, lo);
  EXPECT_LT(max, hi);
  EXPECT_NEAR(m.mean, 0.5 * (lo + hi), 5.0 * w / std::sqrt(12.0 * n));
  EXPECT_NEAR(m.var, w * w / 12.0, 5.0 * w * w / std::sqrt(180.0 * n));
}

TEST(Rng, UniformIntCoversItsClosedRangeEvenly) {
  // Each of the k values: count ~ Binomial(n, 1/k), s.d. sqrt(n p (1 - p)); 5 s.d. bound.
  const int lo = -3, hi = 6, k = hi - lo + 1, n = 50000;
  Rng rng = Rng::stream(3, "int");
  std::vector<int> count(k, 0);
  for (int i = 0; i < n; ++i) {
    const int x = rng.uniformInt(lo, hi);
    ASSERT_GE(x, lo);
    ASSERT_LE(x, hi);
    ++count[x - lo];
  }
  const double p = 1.0 / k;
  for (int v = 0; v < k; ++v) EXPECT_NEAR(count[v], n * p, 5.0 * std::sqrt(n * p * (1 - p))) << lo + v;
}

}  // namespace
}  // namespace seahold
