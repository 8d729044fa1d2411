#pragma once
// The X84 outlier rejection rule (5.2.3; Hampel, in Rousseeuw and Leroy): with
//   med = median_i eps_i,   MAD = median_i |eps_i - med|,
// a residual eps_i is an outlier when eps_i - med > k MAD. k = 5.2 corresponds to about 3.5
// standard deviations of a Gaussian (MAD = 0.6745 sigma); the breakdown point is 50 %.
//
// Only residuals above the median are rejected: the residuals are dissimilarities (5.5), and a
// window that matches its first-frame appearance better than the others is no outlier.
// Because noise-free or nearly identical windows give MAD -> 0, which would reject any
// deviation, the MAD is floored at min_mad (same units as the residuals).
#include <span>
#include <vector>

namespace seahold::tracking {

struct X84Result {
  double median = 0.0;
  double mad = 0.0;        ///< the median absolute deviation, before the floor
  double threshold = 0.0;  ///< med + k max(MAD, min_mad); residuals above it are outliers
  int n_outliers = 0;
  bool applied = false;    ///< false with fewer than 3 residuals: nothing is rejected
};

/// Applies X84 to `residuals`; scratch is a work buffer kept by the caller (no allocation once
/// it has grown to the number of residuals).
X84Result x84Rule(std::span<const double> residuals, double k, double min_mad, std::vector<double>& scratch);

inline bool isX84Outlier(const X84Result& rule, double residual) {
  return rule.applied && residual > rule.threshold;
}

}  // namespace seahold::tracking
