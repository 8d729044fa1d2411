#pragma once
// Bilinear sampling of image windows, the inner loop of the tracker. Only the pixels of the
// windows are touched: no whole-image gradient is ever computed.
//
// Bilinear interpolation of an 8-bit image I at a sub-pixel point (x, y), with
// x = i + a, y = j + b, 0 <= a, b < 1:
//   I(x, y) = (1-a)(1-b) I(i, j) + a(1-b) I(i+1, j) + (1-a) b I(i, j+1) + a b I(i+1, j+1).
// Gradients of a window are central differences of the interpolated samples,
//   I_u(x, y) = (I(x+1, y) - I(x-1, y)) / 2, in grey levels per pixel.
#include <opencv2/core.hpp>

namespace seahold::tracking {

/// True if the bilinear support of every sample of a w x h window with top-left sample at
/// (x, y) lies inside img (margin extra pixels on each side).
bool patchInside(const cv::Mat& img, double x, double y, int w, int h, int margin = 0);

/// Samples the w x h window whose top-left sample is at (x, y) into out (row-major, w*h
/// floats). Precondition: img is CV_8UC1 and patchInside(img, x, y, w, h). All samples share
/// the same bilinear weights, so this costs four multiply-adds a sample.
void samplePatch(const cv::Mat& img, double x, double y, int w, int h, float* out);

/// Same as samplePatch, for windows that may cross the border: co-ordinates are clamped to the
/// image (border replication). Used on the coarse pyramid levels only.
void samplePatchClamped(const cv::Mat& img, double x, double y, int w, int h, float* out);

/// Bilinear sample at one point; precondition: 0 <= x < cols-1, 0 <= y < rows-1.
inline float sampleBilinear(const cv::Mat& img, float x, float y) {
  const int i = static_cast<int>(x);
  const int j = static_cast<int>(y);
  const float a = x - static_cast<float>(i);
  const float b = y - static_cast<float>(j);
  const unsigned char* r0 = img.ptr<unsigned char>(j) + i;
  const unsigned char* r1 = r0 + img.step[0];
  return (1.0f - b) * ((1.0f - a) * r0[0] + a * r0[1]) + b * ((1.0f - a) * r1[0] + a * r1[1]);
}

}  // namespace seahold::tracking
