#include "seahold/tracking/patch.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "texture.hpp"

namespace seahold::tracking {

TEST(Patch, BilinearSamplingAgreesWithRemap) {
  const cv::Mat tex = test::shifted(test::makeTexture({64, 64}, 3), 0, 0);
  const double x = 10.37, y = 20.81;
  const int w = 9, h = 7;
  ASSERT_TRUE(patchInside(tex, x, y, w, h));
  std::vector<float> out(static_cast<std::size_t>(w * h));
  samplePatch(tex, x, y, w, h, out.data());
  cv::Mat mapx(h, w, CV_32F), mapy(h, w, CV_32F), ref;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      mapx.at<float>(r, c) = static_cast<float>(x + c);
      mapy.at<float>(r, c) = static_cast<float>(y + r);
    }
  }
  cv::Mat texf;
  tex.convertTo(texf, CV_32F);
  cv::remap(texf, ref, mapx, mapy, cv::INTER_LINEAR);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      // remap quantises its weights to 1/32: agreement to a fraction of a grey level.
      EXPECT_NEAR(out[static_cast<std::size_t>(r * w + c)], ref.at<float>(r, c), 0.5);
      EXPECT_NEAR(sampleBilinear(tex, static_cast<float>(x + c), static_cast<float>(y + r)), ref.at<float>(r, c), 0.5);
    }
  }
}

TEST(Patch, ClampedSamplingEqualsPlainInsideAndReplicatesOutside) {
  const cv::Mat tex = test::shifted(test::makeTexture({32, 32}, 4), 0, 0);
  std::vector<float> a(25), b(25);
  samplePatch(tex, 3.25, 4.5, 5, 5, a.data());
  samplePatchClamped(tex, 3.25, 4.5, 5, 5, b.data());
  for (int k = 0; k < 25; ++k) EXPECT_FLOAT_EQ(a[static_cast<std::size_t>(k)], b[static_cast<std::size_t>(k)]);
  EXPECT_FALSE(patchInside(tex, -2.0, 0.0, 5, 5));
  EXPECT_FALSE(patchInside(tex, 28.0, 0.0, 5, 5));  // the bilinear support of column 31 is outside
  samplePatchClamped(tex, -10.0, -10.0, 5, 5, b.data());
  EXPECT_FLOAT_EQ(b[0], tex.at<unsigned char>(0, 0));
}

}  // namespace seahold::tracking
