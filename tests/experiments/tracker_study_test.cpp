// The tracker study's ground truth and its quick run.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "seahold/core/error.hpp"
#include "seahold/experiments/tracker_study.hpp"
#include "seahold/experiments/tracker_study/photo_sequence.hpp"
#include "seahold/experiments/tracker_study/pipelines.hpp"
#include "seahold/experiments/tracker_study/rendered_sequence.hpp"
#include "seahold/io/data_paths.hpp"

namespace seahold::experiments {
namespace {

cv::Mat gravel() { return cv::imread((io::dataDir() / "textures" / "gravel.png").string(), cv::IMREAD_GRAYSCALE); }

WaterOptions clearWater() {
  WaterOptions w;
  w.blur_sigma_px = 0.0;
  w.read_noise = 0.0;
  w.shot_gain = 0.0;
  w.lamp_sigma_frac = 1e6;  // flat lamp
  return w;
}

TEST(PhotoSequence, TruthAgreesWithTheRenderedFrames) {
  // The camera moves 5 px right and 3 px down over the photograph: the scene moves 5 px left and
  // 3 px up in the image, and the truth says so.
  const PhotoSequence seq(gravel(), clearWater());
  const PhotoMotion::Pose p0{}, p1{.t = Vec2(5.0, 3.0)};
  const Mat3 H = seq.truth(p0, p1);
  EXPECT_NEAR(H(0, 2), -5.0, 1e-12);
  EXPECT_NEAR(H(1, 2), -3.0, 1e-12);
  EXPECT_NEAR((H.topLeftCorner<2, 2>() - Eigen::Matrix2d::Identity()).norm(), 0.0, 1e-12);
  Rng rng(1);
  cv::Mat f0, f1;
  seq.render(p0, f0, rng);
  seq.render(p1, f1, rng);
  double max_diff = 0.0;
  for (int v = 10; v < 200; ++v)
    for (int u = 10; u < 300; ++u)
      max_diff = std::max(max_diff, std::abs(double(f1.at<unsigned char>(v - 3, u - 5)) - f0.at<unsigned char>(v, u)));
  EXPECT_LE(max_diff, 1.0);  // 8-bit rounding only
}

TEST(PhotoSequence, RollTruthIsARotationAboutTheFrameCentre) {
  const PhotoSequence seq(gravel(), clearWater());
  const Mat3 H = seq.truth({}, PhotoMotion::Pose{.theta = 0.3});
  const Vec3 c(159.5, 119.5, 1.0);
  EXPECT_NEAR(((H * c).hnormalized() - c.hnormalized()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(std::atan2(H(1, 0), H(0, 0))), 0.3, 1e-12);
}

TEST(PhotoSequence, RefusesATooSmallPhotograph) {
  const cv::Mat small(100, 100, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(PhotoSequence{small}, InputError);
}

TEST(RenderedSequence, TruthFollowsTheSeabedPoints) {
  // The renderer's own truth (the seabed point under a pixel, projected) against the study's.
  const RenderedSequence seq(scene::RenderOptions{});
  const PhotoMotion::Pose p0{}, p1{.t = Vec2(20.0, -10.0), .theta = 0.2, .scale = 1.1, .tilt = Vec2(1e-4, 0.0)};
  const Mat3 H = seq.truth(p0, p1);
  const auto& r = seq.cameraPose(p0);
  const auto& q = seq.cameraPose(p1);
  const scene::Renderer& renderer = seq.renderer();
  for (const Vec2& px : {Vec2(100, 100), Vec2(400, 150), Vec2(256, 400)}) {
    const auto P = renderer.seabedPointAtPixel(r, px);
    ASSERT_TRUE(P);
    const auto p = renderer.project(q, *P);
    ASSERT_TRUE(p);
    EXPECT_NEAR(((H * px.homogeneous()).hnormalized() - *p).norm(), 0.0, 1e-6);
  }
  EXPECT_NEAR(q.t.z(), -0.11, 1e-12);  // 10 % higher over the seabed 1.1 m down
}

TEST(TransferError, IsTheDisplacementOfAShift) {
  Mat3 shifted = Mat3::Identity();
  shifted(0, 2) = 3.0;
  shifted(1, 2) = 4.0;
  const TransferError e = transferError(shifted, Mat3::Identity(), {320, 240});
  EXPECT_NEAR(e.mean_px, 5.0, 1e-12);
  EXPECT_NEAR(e.max_px, 5.0, 1e-12);
  EXPECT_EQ(transferError(Mat3::Identity(), Mat3::Identity(), {320, 240}).max_px, 0.0);
}

TEST(TrackerStudy, QuickRunScoresEveryPipelineOnEverySequence) {
  const auto dir = std::filesystem::temp_directory_path() / "seahold_tracker_study_test";
  std::filesystem::remove_all(dir);
  const auto report = reproduceTrackerStudy({.out_dir = dir, .quick = true, .jobs = 2});
  ASSERT_EQ(report.rows.size(), 20u);  // (3 photographs + the rendered seabed) x 5 motions
  for (const auto& r : report.rows) {
    ASSERT_EQ(r.scores.size(), 4u);
    for (const auto& s : r.scores) {
      EXPECT_EQ(s.frames, 11) << r.photo << " " << r.motion << " " << s.pipeline;
      EXPECT_EQ(s.estimated + s.refused, s.frames);
      EXPECT_GT(s.features_start, 0);
    }
    if (r.motion == "slow") {
      // One pixel a frame over a textured photograph: every pipeline estimates every frame, well.
      for (const auto& s : r.scores) {
        EXPECT_EQ(s.estimated, s.frames) << r.photo << " " << s.pipeline;
        EXPECT_LT(s.mean_error_px, 1.0) << r.photo << " " << s.pipeline;
      }
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "tracker_study.csv"));
  EXPECT_NE(report.markdown.find("### roll"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seahold::experiments
