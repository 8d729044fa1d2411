#pragma once
// Shi-Tomasi feature selection (R4.1, 5.2.2): a pixel is a good feature when the 2x2 gradient
// matrix over its window W,
//
//   G = (1/|W|) sum_W [ I_u^2    I_u I_v ]
//                     [ I_u I_v  I_v^2   ]                                    (5.7)
//
// has a large smallest eigenvalue lambda_min = (g11+g22)/2 - sqrt(((g11-g22)/2)^2 + g12^2),
// i.e. (5.7) is well conditioned there. I_u, I_v are Sobel 3x3 gradients scaled to grey levels
// per pixel (divided by 8), so lambda_min is in (grey/px)^2 and independent of the window size.
//
// The threshold is implied by the number wanted (the thesis's choice): the N strongest local
// maxima (3x3) of lambda_min, at least min_distance apart, and above
// max(min_eigen, quality_level * max lambda_min). This is the algorithm of
// cv::goodFeaturesToTrack with blockSize = window, and agrees with it (tests).
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "seahold/core/types.hpp"

namespace seahold::tracking {

struct SelectionOptions {
  int max_features = 20;       ///< N, the number of features wanted
  int window = 21;             ///< odd side of W in pixels, 7..25 (R4.4)
  double min_distance = 10.0;  ///< minimum spacing of two features, px
  double quality_level = 0.01; ///< relative threshold on lambda_min, of the best one
  double min_eigen = 5.0;      ///< absolute floor on lambda_min, (grey/px)^2: below it is "no texture"
  int border = 2;              ///< extra margin beyond the half window kept free of features, px
  /// Empty when valid, else a sentence naming the field, its value and what is expected.
  std::optional<std::string> validate() const;
};

struct SelectedFeature {
  Vec2 position_px = Vec2::Zero();
  double min_eigen = 0.0;  ///< lambda_min of G at the feature, (grey/px)^2
};

/// Keeps its gradient and eigenvalue buffers across calls, so that selecting again on images
/// of the same size allocates nothing.
class FeatureSelector {
 public:
  /// Features sorted by decreasing lambda_min; fewer than max_features (possibly none) when the
  /// image lacks texture. Precondition: img is CV_8UC1 and options.validate() is empty.
  const std::vector<SelectedFeature>& select(const cv::Mat& img, const SelectionOptions& options);

 private:
  cv::Mat dx_, dy_, dxx_, dxy_, dyy_, eig_, dilated_;
  std::vector<std::pair<float, int>> candidates_;
  std::vector<SelectedFeature> selected_;
};

/// lambda_min of the window of side `window` centred on pixel (u, v), with the same gradients as
/// the selector (for tests and diagnostics). Precondition: the window and its 1-pixel rim fit.
double minEigenAt(const cv::Mat& img, int u, int v, int window);

}  // namespace seahold::tracking
