#pragma once
// Shi-Tomasi feature selection (R4.1, 5.2.2): a pixel is a good feature when the 2x2 gradient
// matrix over a window W,
//
//   G = (1/|W|) sum_W [ I_u^2    I_u I_v ]
//                     [ I_u I_v  I_v^2   ]                                    (5.7)
//
// has a large smallest eigenvalue lambda_min = (g11+g22)/2 - sqrt(((g11-g22)/2)^2 + g12^2),
// i.e. (5.7) is well conditioned there. I_u, I_v are Sobel 3x3 gradients scaled to grey levels
// per pixel (divided by 8), so lambda_min is in (grey/px)^2 and independent of the window size.
//
// Two windows are used. Candidates are SCORED by lambda_min over a small block (`block`, 3 or
// 5 px, as cv::goodFeaturesToTrack's blockSize): the score peaks at corners, so the features
// spread over the texture. Scored over the whole tracking window instead, the score is a
// smoothed map whose maxima pile up where the texture has most contrast (under the lamp), and a
// homography fitted to a cluster extrapolates badly. The tracking window's lambda_min is then an
// ACCEPTANCE test only: a candidate whose window lambda_min is below min_eigen cannot be tracked
// by (5.7) and is rejected.
//
// The threshold is implied by the number wanted (the thesis's choice): the N strongest local
// maxima (3x3) of the block score, above quality_level * (best block score), at least
// min_distance apart (and from the existing features given), optionally at most per_cell in
// each cell of a grid x grid bucketing of the image. With block = B, min_eigen = 0 and no grid
// this is cv::goodFeaturesToTrack(blockSize = B) restricted to the margin (tests).
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "seahold/core/types.hpp"

namespace seahold::tracking {

struct SelectionOptions {
  int max_features = 20;       ///< N, the number of features wanted
  int window = 21;             ///< odd side of the tracking window W in pixels, 7..25 (R4.4)
  int block = 3;               ///< odd side of the scoring block, 3..window
  double min_distance = 10.0;  ///< minimum spacing of two features, px
  int grid = 0;                ///< > 0: the image is cut into grid x grid cells ...
  int per_cell = 0;            ///< ... holding at most this many features each (0: ceil(N / grid^2))
  double quality_level = 0.01; ///< relative threshold on the block score, of the best one
  double min_eigen = 5.0;      ///< acceptance: window lambda_min below it is "no texture", (grey/px)^2
  int border = 2;              ///< extra margin beyond the half window kept free of features, px
  /// Empty when valid, else a sentence naming the field, its value and what is expected.
  std::optional<std::string> validate() const;
};

struct SelectedFeature {
  Vec2 position_px = Vec2::Zero();
  double min_eigen = 0.0;  ///< lambda_min of G over the tracking window at the feature, (grey/px)^2
  double score = 0.0;      ///< lambda_min of G over the scoring block, (grey/px)^2
};

/// Keeps its score, candidate and grid buffers across calls, so that selecting again on images
/// of the same size allocates nothing.
class FeatureSelector {
 public:
  /// Up to options.max_features features sorted by decreasing score; fewer (possibly none) when
  /// the image lacks texture. Preconditions: img is CV_8UC1 and options.validate() is empty.
  const std::vector<SelectedFeature>& select(const cv::Mat& img, const SelectionOptions& options);

  /// Adds features where coverage is thin: up to n_wanted NEW features, each at least
  /// options.min_distance from every position in `existing` (pixels of img) and from each other,
  /// and where `mask` (empty, or CV_8UC1 of img's size) is non-zero. The grid, when on, counts
  /// the existing positions in their cells. The quality threshold is relative to the best score
  /// in the whole image, as for select(img, options). options.max_features is ignored.
  /// The result holds the new features only, sorted by decreasing score.
  const std::vector<SelectedFeature>& select(const cv::Mat& img, const SelectionOptions& options,
                                             const std::vector<Vec2>& existing, int n_wanted,
                                             const cv::Mat& mask = cv::Mat());

 private:
  cv::Mat score_, dilated_;
  std::vector<std::pair<float, int>> candidates_;
  std::vector<int> cell_head_, next_, grid_count_;
  std::vector<Vec2> taken_;
  std::vector<SelectedFeature> selected_;
};

/// lambda_min of the window of side `window` centred on pixel (u, v), with the same gradients as
/// the selector: the acceptance test. Precondition: the window and its 1-pixel rim fit in img.
double minEigenAt(const cv::Mat& img, int u, int v, int window);

}  // namespace seahold::tracking
