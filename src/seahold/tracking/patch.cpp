#include "seahold/tracking/patch.hpp"

#include <algorithm>
#include <cmath>

namespace seahold::tracking {

bool patchInside(const cv::Mat& img, double x, double y, int w, int h, int margin) {
  const double x0 = std::floor(x);
  const double y0 = std::floor(y);
  return x0 - margin >= 0.0 && y0 - margin >= 0.0 && x0 + w + margin <= img.cols - 1 &&
         y0 + h + margin <= img.rows - 1;
}

void samplePatch(const cv::Mat& img, double x, double y, int w, int h, float* out) {
  const int i = static_cast<int>(std::floor(x));
  const int j = static_cast<int>(std::floor(y));
  const float a = static_cast<float>(x - i);
  const float b = static_cast<float>(y - j);
  const float w00 = (1.0f - a) * (1.0f - b), w01 = a * (1.0f - b);
  const float w10 = (1.0f - a) * b, w11 = a * b;
  const std::size_t step = img.step[0];
  for (int r = 0; r < h; ++r) {
    const unsigned char* r0 = img.ptr<unsigned char>(j + r) + i;
    const unsigned char* r1 = r0 + step;
    float* o = out + static_cast<std::ptrdiff_t>(r) * w;
    for (int c = 0; c < w; ++c) {
      o[c] = w00 * r0[c] + w01 * r0[c + 1] + w10 * r1[c] + w11 * r1[c + 1];
    }
  }
}

void samplePatchClamped(const cv::Mat& img, double x, double y, int w, int h, float* out) {
  const int i = static_cast<int>(std::floor(x));
  const int j = static_cast<int>(std::floor(y));
  const float a = static_cast<float>(x - i);
  const float b = static_cast<float>(y - j);
  const int maxc = img.cols - 1, maxr = img.rows - 1;
  for (int r = 0; r < h; ++r) {
    const unsigned char* r0 = img.ptr<unsigned char>(std::clamp(j + r, 0, maxr));
    const unsigned char* r1 = img.ptr<unsigned char>(std::clamp(j + r + 1, 0, maxr));
    float* o = out + static_cast<std::ptrdiff_t>(r) * w;
    for (int c = 0; c < w; ++c) {
      const int c0 = std::clamp(i + c, 0, maxc), c1 = std::clamp(i + c + 1, 0, maxc);
      o[c] = (1.0f - b) * ((1.0f - a) * r0[c0] + a * r0[c1]) + b * ((1.0f - a) * r1[c0] + a * r1[c1]);
    }
  }
}

}  // namespace seahold::tracking
