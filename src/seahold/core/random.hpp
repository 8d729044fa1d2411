#pragma once
// Seeded random streams. Every random draw in seahold comes from a scenario's seed through
// an Rng; streams for independent purposes are split off by name so that adding a draw in
// one place does not shift the numbers of another.
#include <cstdint>
#include <random>
#include <string_view>

namespace seahold {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// An independent stream derived from this seed and a purpose name (FNV-1a mix).
  static Rng stream(std::uint64_t seed, std::string_view purpose);

  double normal(double mean = 0.0, double sd = 1.0) { return std::normal_distribution<double>(mean, sd)(engine_); }
  double uniform(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace seahold
