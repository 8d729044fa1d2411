#include "seahold/tracking/selection.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "seahold/core/error.hpp"

namespace seahold::tracking {
namespace {

float minEigen(float g11, float g12, float g22) {
  const float h = 0.5f * (g11 - g22);
  return 0.5f * (g11 + g22) - std::sqrt(h * h + g12 * g12);
}

}  // namespace

std::optional<std::string> SelectionOptions::validate() const {
  if (max_features < 1) return "max_features = " + std::to_string(max_features) + ", expected >= 1";
  if (window < 7 || window > 25 || window % 2 == 0)
    return "window = " + std::to_string(window) + ", expected an odd size from 7 to 25 (R4.4)";
  if (!(min_distance >= 0.0)) return "min_distance = " + std::to_string(min_distance) + ", expected >= 0";
  if (!(quality_level >= 0.0 && quality_level < 1.0))
    return "quality_level = " + std::to_string(quality_level) + ", expected in [0, 1)";
  if (!(min_eigen >= 0.0)) return "min_eigen = " + std::to_string(min_eigen) + ", expected >= 0";
  if (border < 0) return "border = " + std::to_string(border) + ", expected >= 0";
  return std::nullopt;
}

const std::vector<SelectedFeature>& FeatureSelector::select(const cv::Mat& img,
                                                            const SelectionOptions& options) {
  SEAHOLD_CHECK(img.type() == CV_8UC1, "feature selection needs an 8-bit grey image");
  SEAHOLD_CHECK(!options.validate(), options.validate().value_or(""));
  selected_.clear();
  const int half = options.window / 2;
  const int margin = half + 1 + options.border;
  if (img.cols <= 2 * margin || img.rows <= 2 * margin) return selected_;

  constexpr double kSobelToPx = 1.0 / 8.0;
  cv::Sobel(img, dx_, CV_32F, 1, 0, 3, kSobelToPx, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(img, dy_, CV_32F, 0, 1, 3, kSobelToPx, 0.0, cv::BORDER_REPLICATE);
  cv::multiply(dx_, dx_, dxx_);
  cv::multiply(dx_, dy_, dxy_);
  cv::multiply(dy_, dy_, dyy_);
  const cv::Size box(options.window, options.window);
  cv::boxFilter(dxx_, dxx_, -1, box, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
  cv::boxFilter(dxy_, dxy_, -1, box, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
  cv::boxFilter(dyy_, dyy_, -1, box, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
  eig_.create(img.size(), CV_32F);
  float best = 0.0f;
  for (int v = 0; v < img.rows; ++v) {
    const float* a = dxx_.ptr<float>(v);
    const float* b = dxy_.ptr<float>(v);
    const float* c = dyy_.ptr<float>(v);
    float* e = eig_.ptr<float>(v);
    for (int u = 0; u < img.cols; ++u) {
      e[u] = minEigen(a[u], b[u], c[u]);
      if (u >= margin && u < img.cols - margin && v >= margin && v < img.rows - margin) best = std::max(best, e[u]);
    }
  }
  const float threshold =
      std::max(static_cast<float>(options.min_eigen), static_cast<float>(options.quality_level) * best);
  if (best < threshold || best <= 0.0f) return selected_;
  cv::dilate(eig_, dilated_, cv::Mat());

  candidates_.clear();
  for (int v = margin; v < img.rows - margin; ++v) {
    const float* e = eig_.ptr<float>(v);
    const float* d = dilated_.ptr<float>(v);
    for (int u = margin; u < img.cols - margin; ++u) {
      if (e[u] >= threshold && e[u] == d[u]) candidates_.emplace_back(e[u], v * img.cols + u);
    }
  }
  std::stable_sort(candidates_.begin(), candidates_.end(),
                   [](const auto& l, const auto& r) { return l.first > r.first; });

  const double min_d2 = options.min_distance * options.min_distance;
  for (const auto& [eig, index] : candidates_) {
    const Vec2 p(index % img.cols, index / img.cols);
    bool far_enough = true;
    for (const auto& s : selected_) {
      if ((s.position_px - p).squaredNorm() < min_d2) {
        far_enough = false;
        break;
      }
    }
    if (!far_enough) continue;
    selected_.push_back({p, eig});
    if (static_cast<int>(selected_.size()) >= options.max_features) break;
  }
  return selected_;
}

double minEigenAt(const cv::Mat& img, int u, int v, int window) {
  SEAHOLD_CHECK(img.type() == CV_8UC1, "minEigenAt needs an 8-bit grey image");
  const int half = window / 2;
  SEAHOLD_CHECK(u - half - 1 >= 0 && v - half - 1 >= 0 && u + half + 1 < img.cols && v + half + 1 < img.rows,
                "minEigenAt: window outside the image");
  double g11 = 0, g12 = 0, g22 = 0;
  for (int y = v - half; y <= v + half; ++y) {
    for (int x = u - half; x <= u + half; ++x) {
      auto at = [&](int xx, int yy) { return static_cast<double>(img.at<unsigned char>(yy, xx)); };
      const double iu = ((at(x + 1, y - 1) - at(x - 1, y - 1)) + 2.0 * (at(x + 1, y) - at(x - 1, y)) +
                         (at(x + 1, y + 1) - at(x - 1, y + 1))) / 8.0;
      const double iv = ((at(x - 1, y + 1) - at(x - 1, y - 1)) + 2.0 * (at(x, y + 1) - at(x, y - 1)) +
                         (at(x + 1, y + 1) - at(x + 1, y - 1))) / 8.0;
      g11 += iu * iu;
      g12 += iu * iv;
      g22 += iv * iv;
    }
  }
  const double n = static_cast<double>(window) * window;
  return minEigen(static_cast<float>(g11 / n), static_cast<float>(g12 / n), static_cast<float>(g22 / n));
}

}  // namespace seahold::tracking
