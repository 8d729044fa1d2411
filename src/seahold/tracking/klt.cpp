#include "seahold/tracking/klt.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "seahold/core/error.hpp"
#include "seahold/tracking/patch.hpp"

namespace seahold::tracking {

std::optional<std::string> KltOptions::validate() const {
  if (window < 7 || window > 25 || window % 2 == 0)
    return "window = " + std::to_string(window) + ", expected an odd size from 7 to 25 (R4.4)";
  if (levels < 1 || levels > 6) return "levels = " + std::to_string(levels) + ", expected 1 to 6";
  if (max_iterations < 1) return "max_iterations = " + std::to_string(max_iterations) + ", expected >= 1";
  if (!(epsilon_px > 0.0)) return "epsilon_px = " + std::to_string(epsilon_px) + ", expected > 0";
  if (!(min_eigen >= 0.0)) return "min_eigen = " + std::to_string(min_eigen) + ", expected >= 0";
  if (!(max_residual > 0.0)) return "max_residual = " + std::to_string(max_residual) + ", expected > 0";
  return std::nullopt;
}

void Pyramid::build(const cv::Mat& frame, int levels) {
  SEAHOLD_CHECK(frame.type() == CV_8UC1, "Pyramid::build needs an 8-bit grey image");
  SEAHOLD_CHECK(levels >= 1, "Pyramid::build needs at least one level");
  if (levels_.size() < static_cast<std::size_t>(levels)) levels_.resize(static_cast<std::size_t>(levels));
  frame.copyTo(levels_[0]);
  for (int l = 1; l < levels; ++l) {
    const cv::Mat& fine = levels_[static_cast<std::size_t>(l - 1)];
    cv::Mat& coarse = levels_[static_cast<std::size_t>(l)];
    const int cols = (fine.cols + 1) / 2, rows = (fine.rows + 1) / 2;
    coarse.create(rows, cols, CV_8UC1);  // no-op when the size is unchanged
    // cv::pyrDown: [1 4 6 4 1] / 16 in each direction, reflect-101 border, (sum + 128) >> 8.
    auto reflect = [](int i, int n) { return n == 1 ? 0 : i < 0 ? -i : i >= n ? 2 * n - 2 - i : i; };
    rows_.resize(static_cast<std::size_t>(fine.rows) * cols);
    for (int r = 0; r < fine.rows; ++r) {
      const unsigned char* src = fine.ptr<unsigned char>(r);
      int* h = rows_.data() + static_cast<std::ptrdiff_t>(r) * cols;
      for (int x = 0; x < cols; ++x) {
        const int c = 2 * x;
        if (c >= 2 && c + 2 < fine.cols) {
          h[x] = src[c - 2] + 4 * src[c - 1] + 6 * src[c] + 4 * src[c + 1] + src[c + 2];
        } else {
          const int n = fine.cols;
          h[x] = src[reflect(c - 2, n)] + 4 * src[reflect(c - 1, n)] + 6 * src[reflect(c, n)] +
                 4 * src[reflect(c + 1, n)] + src[reflect(c + 2, n)];
        }
      }
    }
    for (int y = 0; y < rows; ++y) {
      const int r = 2 * y, n = fine.rows;
      const int* h0 = rows_.data() + static_cast<std::ptrdiff_t>(reflect(r - 2, n)) * cols;
      const int* h1 = rows_.data() + static_cast<std::ptrdiff_t>(reflect(r - 1, n)) * cols;
      const int* h2 = rows_.data() + static_cast<std::ptrdiff_t>(reflect(r, n)) * cols;
      const int* h3 = rows_.data() + static_cast<std::ptrdiff_t>(reflect(r + 1, n)) * cols;
      const int* h4 = rows_.data() + static_cast<std::ptrdiff_t>(reflect(r + 2, n)) * cols;
      unsigned char* dst = coarse.ptr<unsigned char>(y);
      for (int x = 0; x < cols; ++x) {
        dst[x] = static_cast<unsigned char>((h0[x] + 4 * h1[x] + 6 * h2[x] + 4 * h3[x] + h4[x] + 128) >> 8);
      }
    }
  }
  n_levels_ = levels;
}

KltTracker::KltTracker(const KltOptions& options) : options_(options) {
  SEAHOLD_CHECK(!options_.validate(), options_.validate().value_or(""));
  const auto w = static_cast<std::size_t>(options_.window);
  padded_.resize((w + 2) * (w + 2));
  t_.resize(w * w);
  tu_.resize(w * w);
  tv_.resize(w * w);
  j_.resize(w * w);
}

KltResult KltTracker::track(const Pyramid& prev, const Pyramid& cur, const Vec2& prev_px, const Vec2& guess_px) {
  SEAHOLD_CHECK(prev.levels() >= options_.levels && cur.levels() >= options_.levels,
                "KltTracker::track: pyramids have fewer levels than the options ask");
  SEAHOLD_CHECK(prev.size() == cur.size(), "KltTracker::track: frames differ in size");
  const int w = options_.window;
  const int h = w / 2;
  const int n = w * w;
  const int wp = w + 2;
  KltResult result;
  result.position_px = guess_px;

  Vec2 q = guess_px / std::ldexp(1.0, options_.levels - 1);
  for (int l = options_.levels - 1; l >= 0; --l) {
    const bool finest = l == 0;
    const cv::Mat& I = prev.level(l);
    const cv::Mat& J = cur.level(l);
    const Vec2 p = prev_px / std::ldexp(1.0, l);

    // Template window and its gradients, from the previous frame only.
    const double tx = p.x() - h - 1, ty = p.y() - h - 1;
    if (patchInside(I, tx, ty, wp, wp)) {
      samplePatch(I, tx, ty, wp, wp, padded_.data());
    } else if (finest) {
      result.reason = LossReason::left_image;
      return result;
    } else {
      samplePatchClamped(I, tx, ty, wp, wp, padded_.data());
    }
    float g11 = 0, g12 = 0, g22 = 0, sum_t = 0, sum_t2 = 0;
    for (int r = 0; r < w; ++r) {
      const float* row = padded_.data() + (r + 1) * wp + 1;
      for (int c = 0; c < w; ++c) {
        const int k = r * w + c;
        const float iu = 0.5f * (row[c + 1] - row[c - 1]);
        const float iv = 0.5f * (row[c + wp] - row[c - wp]);
        t_[k] = row[c];
        tu_[k] = iu;
        tv_[k] = iv;
        g11 += iu * iu;
        g12 += iu * iv;
        g22 += iv * iv;
        sum_t += row[c];
        sum_t2 += row[c] * row[c];
      }
    }
    const float inv_n = 1.0f / static_cast<float>(n);
    const float hh = 0.5f * (g11 - g22) * inv_n;
    const float min_eig = 0.5f * (g11 + g22) * inv_n - std::sqrt(hh * hh + g12 * g12 * inv_n * inv_n);
    const double det = static_cast<double>(g11) * g22 - static_cast<double>(g12) * g12;
    if (finest) {
      result.min_eigen = min_eig;
      if (min_eig < options_.min_eigen || det <= 0.0) {
        result.reason = LossReason::low_texture;
        result.position_px = q;
        return result;
      }
    } else if (det <= 1e-6 * (static_cast<double>(g11) + g22) * (g11 + g22) || min_eig <= 0.0f) {
      q *= 2.0;  // too little texture at this resolution: pass the guess down unchanged
      continue;
    }
    const float mean_t = sum_t * inv_n;
    const float sd_t = std::sqrt(std::max(0.0f, sum_t2 * inv_n - mean_t * mean_t));

    const Vec2 q_start = q;
    double step = 0.0;
    int it = 0;
    double residual2 = 0.0;
    for (; it < options_.max_iterations; ++it) {
      const double jx = q.x() - h, jy = q.y() - h;
      if (patchInside(J, jx, jy, w, w)) {
        samplePatch(J, jx, jy, w, w, j_.data());
      } else if (finest) {
        // Leaving the image within half a window of where this level started, or from a previous
        // position within a window of the border, is the feature leaving; wandering out from
        // further inside is the iterations diverging.
        const double border = std::min({prev_px.x(), prev_px.y(), J.cols - 1 - prev_px.x(), J.rows - 1 - prev_px.y()});
        result.reason = (q - q_start).norm() <= 0.5 * w || border <= w ? LossReason::left_image : LossReason::diverged;
        result.position_px = q;
        return result;
      } else {
        samplePatchClamped(J, jx, jy, w, w, j_.data());
      }
      float gain = 1.0f, offset = 0.0f;
      if (options_.photometric_normalisation) {
        float sj = 0, sj2 = 0;
        for (int k = 0; k < n; ++k) {
          sj += j_[k];
          sj2 += j_[k] * j_[k];
        }
        const float mean_j = sj * inv_n;
        const float sd_j = std::sqrt(std::max(0.0f, sj2 * inv_n - mean_j * mean_j));
        if (sd_j > 1e-3f) {
          gain = sd_t / sd_j;
          offset = mean_t - gain * mean_j;
        }
      }
      float e1 = 0, e2 = 0, r2 = 0;
      for (int k = 0; k < n; ++k) {
        const float diff = t_[k] - (gain * j_[k] + offset);
        e1 += diff * tu_[k];
        e2 += diff * tv_[k];
        r2 += diff * diff;
      }
      residual2 = r2 * inv_n;
      const double du = (static_cast<double>(g22) * e1 - static_cast<double>(g12) * e2) / det;  // (5.7)
      const double dv = (static_cast<double>(g11) * e2 - static_cast<double>(g12) * e1) / det;
      q += Vec2(du, dv);
      step = std::hypot(du, dv);
      if (!std::isfinite(step)) {
        result.reason = LossReason::diverged;
        return result;
      }
      if (step < options_.epsilon_px) {
        ++it;
        break;
      }
    }
    if (finest) {
      result.iterations = it;
      result.residual = std::sqrt(residual2);
      result.position_px = q;
      if ((it >= options_.max_iterations && step > 0.5) || result.residual > options_.max_residual ||
          (q - guess_px).norm() > 2.0 * w * std::ldexp(1.0, options_.levels - 1)) {
        result.reason = LossReason::diverged;
      }
    } else {
      q *= 2.0;
    }
  }
  return result;
}

}  // namespace seahold::tracking
