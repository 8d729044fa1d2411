#include "seahold/tracking/relocaliser.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "seahold/core/error.hpp"
#include "texture.hpp"

namespace seahold::tracking {
namespace {

namespace fs = std::filesystem;

/// Mean |pi(H p) - pi(G p)| over a 20 px grid of the w x h reference image: the transfer error
/// of H against the truth G over the whole image, not only where the features are.
double meanTransferError(const Mat3& H, const Mat3& G, int w, int h) {
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < h; y += 20)
    for (int x = 0; x < w; x += 20) {
      const Vec3 p(x, y, 1);
      sum += ((H * p).hnormalized() - (G * p).hnormalized()).norm();
      ++n;
    }
  return sum / n;
}

Mat3 toMat3(const cv::Mat& m) {
  Mat3 H;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) H(r, c) = m.at<double>(r, c);
  return H;
}

struct Graf {
  cv::Mat img1, img3;
  Mat3 H13;
};

std::optional<Graf> loadGraf() {
  const fs::path dir = test::testDataDir();
  Graf g;
  g.img1 = cv::imread((dir / "graf1.png").string(), cv::IMREAD_GRAYSCALE);
  g.img3 = cv::imread((dir / "graf3.png").string(), cv::IMREAD_GRAYSCALE);
  cv::FileStorage fs((dir / "H1to3p.xml").string(), cv::FileStorage::READ);
  if (g.img1.empty() || g.img3.empty() || !fs.isOpened()) return std::nullopt;
  cv::Mat H;
  fs["H13"] >> H;
  if (H.empty()) return std::nullopt;
  g.H13 = toMat3(H);
  return g;
}

#define LOAD_GRAF_OR_SKIP(g)                                                                           \
  const auto g = loadGraf();                                                                            \
  if (!g) GTEST_SKIP() << "no graf1/graf3/H1to3p in " << test::testDataDir() << ": run scripts/fetch_test_data.sh"

// The wide-baseline pair of OpenCV's test data (a 40 deg change of viewpoint): SIFT estimates
// the homography to within a few pixels of the published ground truth over the whole image.
TEST(Relocaliser, SiftRecoversGraf1ToGraf3) {
  LOAD_GRAF_OR_SKIP(g);
  Relocaliser r({.method = DescriptorMethod::Sift});
  r.setReference(g->img1);
  const auto loc = r.locate(g->img3);
  ASSERT_TRUE(loc) << loc.message();
  const double err = meanTransferError(loc->H_cur_ref, g->H13, g->img1.cols, g->img1.rows);
  std::printf("graf1->graf3 SIFT: %d matches, %d inliers, inlier RMS %.2f px, mean transfer error %.2f px\n",
              loc->matches, loc->inliers, loc->rms_px, err);
  EXPECT_LT(err, 3.0);
}

// ORB is less invariant to the change of viewpoint: it either estimates the homography within a
// few pixels or refuses; it never returns a wrong one.
TEST(Relocaliser, OrbOnGrafIsRightOrRefuses) {
  LOAD_GRAF_OR_SKIP(g);
  Relocaliser r({.method = DescriptorMethod::Orb});
  r.setReference(g->img1);
  const auto loc = r.locate(g->img3);
  if (!loc) {
    std::printf("graf1->graf3 ORB: refused (%s)\n", std::string(loc.message()).c_str());
    SUCCEED();
    return;
  }
  const double err = meanTransferError(loc->H_cur_ref, g->H13, g->img1.cols, g->img1.rows);
  std::printf("graf1->graf3 ORB: %d inliers, mean transfer error %.2f px\n", loc->inliers, err);
  EXPECT_LT(err, 5.0);
}

// A known warp of a real image (rotation 30 deg, scale 0.8, a perspective term): both methods
// recover it to within 1 px on average over the image.
TEST(Relocaliser, RecoversAKnownWarp) {
  LOAD_GRAF_OR_SKIP(g);
  const double a = 30.0 * M_PI / 180.0, s = 0.8;
  Mat3 G;
  G << s * std::cos(a), -s * std::sin(a), 250.0, s * std::sin(a), s * std::cos(a), -80.0, 5e-5, -3e-5, 1.0;
  cv::Mat Gcv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Gcv.at<double>(r, c) = G(r, c);
  cv::Mat warped;
  cv::warpPerspective(g->img1, warped, Gcv, g->img1.size(), cv::INTER_LINEAR);
  for (DescriptorMethod m : {DescriptorMethod::Sift, DescriptorMethod::Orb}) {
    Relocaliser r({.method = m});
    r.setReference(g->img1);
    const auto loc = r.locate(warped);
    ASSERT_TRUE(loc) << toString(m) << ": " << loc.message();
    // Over the part of the reference that stays in view (its centre).
    const double err = meanTransferError(loc->H_cur_ref, G, g->img1.cols, g->img1.rows);
    EXPECT_LT(err, 1.0) << toString(m);
  }
}

// Unrelated images are refused: a ViSP target against the graffiti, white noise, a blank image.
TEST(Relocaliser, RefusesUnrelatedNoiseAndBlankImages) {
  LOAD_GRAF_OR_SKIP(g);
  cv::Mat noise(g->img1.size(), CV_8UC1), blank(g->img1.size(), CV_8UC1, cv::Scalar(128));
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  std::vector<std::pair<std::string, cv::Mat>> others{{"noise", noise}, {"blank", blank}};
  const cv::Mat mire = cv::imread((test::testDataDir() / "mire-2" / "image.0001.pgm").string(), cv::IMREAD_GRAYSCALE);
  if (!mire.empty()) others.emplace_back("mire-2", mire);
  cv::Mat texture;
  test::makeTexture(g->img1.size(), 11).convertTo(texture, CV_8U);
  others.emplace_back("random texture", texture);
  // With a permissive ratio test (0.95) many false matches pass: RANSAC and the gate refuse them.
  for (double ratio : {0.75, 0.95})
    for (DescriptorMethod m : {DescriptorMethod::Sift, DescriptorMethod::Orb}) {
      Relocaliser r({.method = m, .ratio = ratio});
      r.setReference(g->img1);
      for (const auto& [name, img] : others) {
        const auto loc = r.locate(img);
        EXPECT_FALSE(loc) << toString(m) << " vs " << name << ": accepted with " << (loc ? loc->inliers : 0) << " inliers";
        if (!loc)
          std::printf("%s, ratio %.2f, vs %s: %s\n", std::string(toString(m)).c_str(), ratio, name.c_str(),
                      std::string(loc.message()).c_str());
      }
    }
}

TEST(Relocaliser, OptionsAreValidated) {
  EXPECT_FALSE(RelocaliserOptions{}.validate());
  EXPECT_TRUE(RelocaliserOptions{.ratio = 1.0}.validate());
  EXPECT_TRUE(RelocaliserOptions{.ransac_px = 0.0}.validate());
  EXPECT_TRUE(RelocaliserOptions{.min_inliers = 4}.validate());
  EXPECT_TRUE(RelocaliserOptions{.max_scale = 1.0}.validate());
  EXPECT_THROW(Relocaliser(RelocaliserOptions{.ratio = -0.5}), InputError);
  EXPECT_EQ(descriptorMethodFromString("orb"), DescriptorMethod::Orb);
  EXPECT_FALSE(descriptorMethodFromString("surf"));
  Relocaliser r;
  r.setReference(cv::Mat(64, 64, CV_8UC1, cv::Scalar(0)));
  EXPECT_EQ(r.locate(cv::Mat(64, 64, CV_32FC1, cv::Scalar(0))).failure(), core::Failure::NonFiniteInput);
}

}  // namespace
}  // namespace seahold::tracking
