#include "seahold/tracking/x84.hpp"

#include <algorithm>
#include <cmath>

namespace seahold::tracking {
namespace {

double medianInPlace(std::vector<double>& v) {
  const std::size_t n = v.size();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double upper = *mid;
  if (n % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), mid);
  return 0.5 * (lower + upper);
}

}  // namespace

X84Result x84Rule(std::span<const double> residuals, double k, double min_mad, std::vector<double>& scratch) {
  X84Result out;
  if (residuals.size() < 3) return out;
  scratch.assign(residuals.begin(), residuals.end());
  out.median = medianInPlace(scratch);
  for (std::size_t i = 0; i < residuals.size(); ++i) scratch[i] = std::abs(residuals[i] - out.median);
  out.mad = medianInPlace(scratch);
  out.threshold = out.median + k * std::max(out.mad, min_mad);
  out.applied = true;
  for (const double r : residuals) out.n_outliers += r > out.threshold ? 1 : 0;
  return out;
}

}  // namespace seahold::tracking
