#include "seahold/tracking/selection.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "seahold/core/error.hpp"

namespace seahold::tracking {
namespace {

constexpr float kSobelToPx = 1.0f / 8.0f;

float minEigen(float g11, float g12, float g22) {
  const float h = 0.5f * (g11 - g22);
  return 0.5f * (g11 + g22) - std::sqrt(h * h + g12 * g12);
}

std::string odd(int v) { return std::to_string(v); }

}  // namespace

std::optional<std::string> SelectionOptions::validate() const {
  if (max_features < 1) return "max_features = " + std::to_string(max_features) + ", expected >= 1";
  if (window < 7 || window > 25 || window % 2 == 0)
    return "window = " + odd(window) + ", expected an odd size from 7 to 25 (R4.4)";
  if (block < 3 || block > window || block % 2 == 0)
    return "selection_block = " + odd(block) + ", expected an odd size from 3 to the window (" + odd(window) + ")";
  if (!(min_distance >= 0.0 && min_distance <= 1000.0))
    return "min_distance = " + std::to_string(min_distance) + ", expected in [0, 1000] px";
  if (grid < 0 || grid > 64) return "grid = " + std::to_string(grid) + ", expected 0 (off) to 64 cells a side";
  if (per_cell < 0) return "per_cell = " + std::to_string(per_cell) + ", expected >= 0";
  if (!(quality_level >= 0.0 && quality_level < 1.0))
    return "quality_level = " + std::to_string(quality_level) + ", expected in [0, 1)";
  if (!(min_eigen >= 0.0 && std::isfinite(min_eigen)))
    return "min_eigen = " + std::to_string(min_eigen) + ", expected >= 0";
  if (border < 0) return "border = " + std::to_string(border) + ", expected >= 0";
  return std::nullopt;
}

const std::vector<SelectedFeature>& FeatureSelector::select(const cv::Mat& img, const SelectionOptions& options) {
  static const std::vector<Vec2> kNone;
  return select(img, options, kNone, options.max_features);
}

const std::vector<SelectedFeature>& FeatureSelector::select(const cv::Mat& img, const SelectionOptions& options,
                                                            const std::vector<Vec2>& existing, int n_wanted,
                                                            const cv::Mat& mask) {
  SEAHOLD_CHECK(img.type() == CV_8UC1, "feature selection needs an 8-bit grey image");
  SEAHOLD_CHECK(!options.validate(), options.validate().value_or(""));
  SEAHOLD_CHECK(mask.empty() || (mask.type() == CV_8UC1 && mask.size() == img.size()),
                "feature selection: the mask must be CV_8UC1 of the image's size");
  selected_.clear();
  const int margin = options.window / 2 + 1 + options.border;
  if (n_wanted < 1 || img.cols <= 2 * margin || img.rows <= 2 * margin) return selected_;

  // Block score: cv::cornerMinEigenVal (the score of cv::goodFeaturesToTrack), whose Sobel and box
  // scaling for 8-bit images gives lambda_min * 4 / 255^2 of the mean gradient products over the
  // block; rescaled to (grey/px)^2. Only the interior, plus the 1-pixel rim the 3x3 local-maximum
  // test reads, is scored; pixels outside the image come from BORDER_REPLICATE.
  const cv::Rect inner(margin - 1, margin - 1, img.cols - 2 * margin + 2, img.rows - 2 * margin + 2);
  const int pad = options.block / 2 + 1;
  const cv::Rect padded(inner.x - pad, inner.y - pad, inner.width + 2 * pad, inner.height + 2 * pad);
  cv::cornerMinEigenVal(img(padded & cv::Rect(0, 0, img.cols, img.rows)), score_, options.block, 3,
                        cv::BORDER_REPLICATE);
  const cv::Rect in_score(inner.x - std::max(padded.x, 0), inner.y - std::max(padded.y, 0), inner.width, inner.height);
  const cv::Mat score = score_(in_score);
  constexpr float kToGreyPx = 255.0f * 255.0f / 4.0f;
  double best_raw = 0.0;
  cv::minMaxLoc(score(cv::Rect(1, 1, inner.width - 2, inner.height - 2)), nullptr, &best_raw);
  const float best = static_cast<float>(best_raw);
  if (!(best > 0.0f)) return selected_;
  const float threshold = static_cast<float>(options.quality_level) * best;
  cv::dilate(score, dilated_, cv::Mat());

  candidates_.clear();
  for (int y = 1; y < inner.height - 1; ++y) {
    const float* e = score.ptr<float>(y);
    const float* d = dilated_.ptr<float>(y);
    const int v = inner.y + y;
    const unsigned char* m = mask.empty() ? nullptr : mask.ptr<unsigned char>(v);
    for (int x = 1; x < inner.width - 1; ++x) {
      const int u = inner.x + x;
      if (e[x] > threshold && e[x] == d[x] && (m == nullptr || m[u] != 0)) candidates_.emplace_back(e[x], v * img.cols + u);
    }
  }
  // Decreasing score; ties by decreasing index, as cv::goodFeaturesToTrack orders them. A heap:
  // usually far fewer candidates are examined than there are.
  const auto later = [](const auto& l, const auto& r) {
    return l.first != r.first ? l.first < r.first : l.second < r.second;
  };
  std::make_heap(candidates_.begin(), candidates_.end(), later);

  // Minimum distance: a grid of cells of side min_distance, each a linked list of the positions
  // taken in it, so that a candidate is checked against its 3 x 3 neighbouring cells only.
  const double min_d = options.min_distance;
  const double min_d2 = min_d * min_d;
  const double cell = std::max(min_d, 1.0);
  const int gw = static_cast<int>(std::ceil(img.cols / cell)), gh = static_cast<int>(std::ceil(img.rows / cell));
  cell_head_.assign(static_cast<std::size_t>(gw) * gh, -1);
  next_.clear();
  taken_.clear();
  const int buckets = options.grid;
  const int per_cell = options.per_cell > 0 ? options.per_cell
                                            : (options.max_features + buckets * buckets - 1) / std::max(1, buckets * buckets);
  grid_count_.assign(static_cast<std::size_t>(buckets) * buckets, 0);
  auto bucketOf = [&](const Vec2& p) {
    const int bx = std::clamp(static_cast<int>(p.x() * buckets / img.cols), 0, buckets - 1);
    const int by = std::clamp(static_cast<int>(p.y() * buckets / img.rows), 0, buckets - 1);
    return static_cast<std::size_t>(by * buckets + bx);
  };
  auto cellOf = [&](double x, int n) { return std::clamp(static_cast<int>(std::floor(x / cell)), 0, n - 1); };
  auto take = [&](const Vec2& p) {
    const std::size_t c = static_cast<std::size_t>(cellOf(p.y(), gh) * gw + cellOf(p.x(), gw));
    next_.push_back(cell_head_[c]);
    cell_head_[c] = static_cast<int>(taken_.size());
    taken_.push_back(p);
    if (buckets > 0) ++grid_count_[bucketOf(p)];
  };
  auto farEnough = [&](const Vec2& p) {
    if (min_d <= 0.0) return true;
    const int cx = cellOf(p.x(), gw), cy = cellOf(p.y(), gh);
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, gh - 1); ++y)
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, gw - 1); ++x)
        for (int i = cell_head_[static_cast<std::size_t>(y * gw + x)]; i >= 0; i = next_[static_cast<std::size_t>(i)])
          if ((taken_[static_cast<std::size_t>(i)] - p).squaredNorm() < min_d2) return false;
    return true;
  };
  for (const Vec2& p : existing)
    if (p.allFinite()) take(p);

  for (auto end = candidates_.end(); end != candidates_.begin(); --end) {
    std::pop_heap(candidates_.begin(), end, later);
    const auto [raw, index] = *(end - 1);
    const Vec2 p(index % img.cols, index / img.cols);
    if (!farEnough(p)) continue;
    if (buckets > 0 && grid_count_[bucketOf(p)] >= per_cell) continue;
    // Acceptance: the tracking window must be well conditioned for (5.7).
    const double window_eig = minEigenAt(img, static_cast<int>(p.x()), static_cast<int>(p.y()), options.window);
    if (window_eig < options.min_eigen) continue;
    take(p);
    selected_.push_back({p, window_eig, raw * kToGreyPx});
    if (static_cast<int>(selected_.size()) >= n_wanted) break;
  }
  return selected_;
}

double minEigenAt(const cv::Mat& img, int u, int v, int window) {
  SEAHOLD_CHECK(img.type() == CV_8UC1, "minEigenAt needs an 8-bit grey image");
  const int half = window / 2;
  SEAHOLD_CHECK(u - half - 1 >= 0 && v - half - 1 >= 0 && u + half + 1 < img.cols && v + half + 1 < img.rows,
                "minEigenAt: window outside the image");
  // Sobel 3x3 sums in integers (exact), accumulated in floats as the selector's box filter does.
  float g11 = 0, g12 = 0, g22 = 0;
  for (int y = v - half; y <= v + half; ++y) {
    const unsigned char* a = img.ptr<unsigned char>(y - 1);
    const unsigned char* b = img.ptr<unsigned char>(y);
    const unsigned char* c = img.ptr<unsigned char>(y + 1);
    for (int x = u - half; x <= u + half; ++x) {
      const int su = (a[x + 1] - a[x - 1]) + 2 * (b[x + 1] - b[x - 1]) + (c[x + 1] - c[x - 1]);
      const int sv = (c[x - 1] - a[x - 1]) + 2 * (c[x] - a[x]) + (c[x + 1] - a[x + 1]);
      const float iu = static_cast<float>(su) * kSobelToPx, iv = static_cast<float>(sv) * kSobelToPx;
      g11 += iu * iu;
      g12 += iu * iv;
      g22 += iv * iv;
    }
  }
  const float n = static_cast<float>(window) * static_cast<float>(window);
  return minEigen(g11 / n, g12 / n, g22 / n);
}

}  // namespace seahold::tracking
