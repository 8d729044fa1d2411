#pragma once
// Test scenes for the tracker: a procedural band-limited texture (blurred seeded noise at two
// scales, like gravel on sand) rendered at any sub-pixel translation, and a reader for the real
// sequences of scripts/fetch_test_data.sh.
#include <cmath>
#include <cstdlib>
#include <vector>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "seahold/core/random.hpp"

namespace seahold::tracking::test {

/// A float texture of size `size` (grey levels, mean ~128, s.d. ~40), smooth enough that
/// bilinear interpolation is accurate to a few hundredths of a pixel.
inline cv::Mat makeTexture(cv::Size size, std::uint64_t seed, double fine_sigma = 2.0) {
  Rng rng(seed);
  cv::Mat fine(size, CV_32F), coarse(size, CV_32F);
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) {
      fine.at<float>(r, c) = static_cast<float>(rng.normal());
      coarse.at<float>(r, c) = static_cast<float>(rng.normal());
    }
  }
  cv::GaussianBlur(fine, fine, cv::Size(), fine_sigma);
  cv::GaussianBlur(coarse, coarse, cv::Size(), 6.0);
  cv::Scalar m1, s1, m2, s2;
  cv::meanStdDev(fine, m1, s1);
  cv::meanStdDev(coarse, m2, s2);
  cv::Mat out = 128.0 + 30.0 * (fine - m1[0]) / s1[0] + 25.0 * (coarse - m2[0]) / s2[0];
  return out;
}

/// The texture translated by (du, dv) pixels (a point at p in `texture` appears at p + (du, dv)),
/// bicubic on floats, then rounded to 8 bits, plus optional Gaussian noise of s.d. noise_sd.
inline cv::Mat shifted(const cv::Mat& texture, double du, double dv, double noise_sd = 0.0, Rng* rng = nullptr) {
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, du, 0, 1, dv);
  cv::Mat warped;
  cv::warpAffine(texture, warped, M, texture.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  if (noise_sd > 0.0 && rng != nullptr) {
    for (int r = 0; r < warped.rows; ++r) {
      for (int c = 0; c < warped.cols; ++c) warped.at<float>(r, c) += static_cast<float>(rng->normal(0.0, noise_sd));
    }
  }
  cv::Mat out;
  warped.convertTo(out, CV_8U);
  return out;
}

/// An exactly shifted texture: a sum of 40 seeded plane waves of wavelengths 5 to 40 px,
/// evaluated at (u - du, v - dv), so that a point at p appears at p + (du, dv) with no
/// interpolation error in the truth; 8-bit rounded.
inline cv::Mat wavesImage(cv::Size size, double du, double dv, std::uint64_t seed) {
  Rng rng(seed);
  struct Wave { double ku, kv, phase, amplitude; };
  std::vector<Wave> waves;
  for (int i = 0; i < 40; ++i) {
    const double lambda = 5.0 * std::pow(8.0, rng.uniform());
    const double theta = rng.uniform(0.0, 2.0 * M_PI);
    waves.push_back({2.0 * M_PI / lambda * std::cos(theta), 2.0 * M_PI / lambda * std::sin(theta),
                     rng.uniform(0.0, 2.0 * M_PI), rng.uniform(4.0, 12.0)});
  }
  cv::Mat out(size, CV_8UC1);
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) {
      double value = 128.0;
      for (const Wave& w : waves) value += w.amplitude * std::sin(w.ku * (c - du) + w.kv * (r - dv) + w.phase);
      out.at<unsigned char>(r, c) = cv::saturate_cast<unsigned char>(value);
    }
  }
  return out;
}

/// The folder scripts/fetch_test_data.sh filled: $SEAHOLD_TESTDATA_DIR, else the build's default.
inline std::filesystem::path testDataDir() {
  if (const char* env = std::getenv("SEAHOLD_TESTDATA_DIR"); env != nullptr && *env != '\0') return env;
#ifdef SEAHOLD_TESTDATA_DIR
  return SEAHOLD_TESTDATA_DIR;
#else
  return "build/testdata";
#endif
}

}  // namespace seahold::tracking::test
