#include "seahold/sim/image_sensor.hpp"
#include "seahold/io/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>

namespace seahold::sim {
namespace {

// Noise-free frames of the gravel seabed 1.1 m below a level camera (table 5.1 intrinsics), a
// 1 m tile so the texture builds quickly.
ImageSensorOptions quietOptions() {
  ImageSensorOptions o;
  o.render.seabed.texture.tile_texels_log2 = 10;
  o.sensor_noise = false;
  o.tracker.max_features = 20;
  o.tracker.window = 21;
  return o;
}

Pose cameraAt(const Vec3& t) { return {Mat3::Identity(), t}; }

// Where OpenCV's pinhole projection puts the seabed point seen at pixel p from the start pose
// (camera at the origin, level: W = C), once the camera has moved by t: the point is
// X = Z A^-1 p on the plane Z = d, seen from t with rvec = 0, tvec = -t.
Vec2 projectedAfterMove(const camera::Intrinsics& K, const Vec2& p, double d, const Vec3& t) {
  const Vec2 m = camera::normalisedFromPixel(K, p);
  const std::vector<cv::Point3d> X{{m.x() * d, m.y() * d, d}};
  const cv::Matx33d A(K.alpha_x, K.skew, K.x0, 0, K.alpha_y, K.y0, 0, 0, 1);
  std::vector<cv::Point2d> q;
  cv::projectPoints(X, cv::Vec3d(0, 0, 0), cv::Vec3d(-t.x(), -t.y(), -t.z()), A, cv::noArray(), q);
  return {q[0].x, q[0].y};
}

TEST(ImageSensor, AStaticCameraSeesNoMotion) {
  ImageSensor sensor(quietOptions());
  Rng rng(1);
  sensor.observe(Pose::identity(), 0.0, rng);
  for (int k = 1; k <= 3; ++k) {
    const Correspondences& c = sensor.observe(Pose::identity(), 0.2 * k, rng);
    ASSERT_GE(c.num_visible, 18);
    for (std::size_t i = 0; i < c.size(); ++i) {
      ASSERT_TRUE(c.visible[i]);
      // The same noise-free frame: the KLT step (5.7) solves G d = 0 at once.
      EXPECT_LT((c.pixel[i] - c.pixel_star[i]).norm(), 1e-9) << i;
      EXPECT_LT((c.m[i] - c.m_star[i]).norm(), 1e-12) << i;
    }
  }
}

TEST(ImageSensor, ACameraTranslationMovesEachFeatureByItsProjectedDisplacement) {
  const ImageSensorOptions o = quietOptions();
  const double d = o.render.seabed.distance_m;
  ImageSensor sensor(o);
  Rng rng(1);
  sensor.observe(Pose::identity(), 0.0, rng);
  // 12 frames of (1.0, -0.6, 0.5) mm: ~0.7 px a frame, 8.7 px and a 0.5 % scale change in all.
  const Vec3 step(1.0e-3, -0.6e-3, 0.5e-3);
  Vec3 t = Vec3::Zero();
  for (int k = 1; k <= 12; ++k) {
    t += step;
    sensor.observe(cameraAt(t), 0.2 * k, rng);
  }
  const Correspondences& c = sensor.observe(cameraAt(t), 2.6, rng);
  ASSERT_GE(c.num_visible, 15);
  double worst = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.visible[i]) continue;
    const Vec2 expected = projectedAfterMove(o.render.camera, c.pixel_star[i], d, t);
    // The same with the product's own projection: the pinhole of (4.8).
    const Vec2 m = camera::normalisedFromPixel(o.render.camera, c.pixel_star[i]);
    const Vec3 X_c = Vec3(m.x() * d, m.y() * d, d) - t;
    ASSERT_LT((camera::pixelFromNormalised(o.render.camera, X_c.head<2>() / X_c.z()) - expected).norm(), 1e-9);
    const double err = (c.pixel[i] - expected).norm();
    worst = std::max(worst, err);
    sum2 += err * err;
  }
  const double rms = std::sqrt(sum2 / c.num_visible);
  // Translational KLT on exact frames: the error comes from the window's 0.5 % scale change
  // (0.5 % of a 10 px half-window = 0.05 px at its edge, averaged over it) and the trilinear
  // texture; measured 0.037 px worst, 0.021 px RMS over 20 features.
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(rms, 0.03);
}

TEST(ImageSensor, AFrozenCameraRepeatsItsLastFrame) {
  ImageSensor sensor(quietOptions());
  Rng rng(1);
  sensor.observe(Pose::identity(), 0.0, rng);
  const cv::Mat first = sensor.frame().clone();
  const Correspondences& c = sensor.observe(cameraAt({5e-3, 0, 0}), 0.2, rng, {.frozen = true});
  EXPECT_EQ(cv::norm(first, sensor.frame(), cv::NORM_INF), 0.0);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_LT((c.pixel[i] - c.pixel_star[i]).norm(), 1e-9);
  // Unfrozen, the 5 mm move shows as alpha_x 5 mm / 1.1 m = 3.6 px to the left.
  const Correspondences& moved = sensor.observe(cameraAt({5e-3, 0, 0}), 0.4, rng);
  double mean_du = 0.0;
  for (std::size_t i = 0; i < moved.size(); ++i) mean_du += (moved.pixel[i] - moved.pixel_star[i]).x() / moved.size();
  EXPECT_NEAR(mean_du, -801.6 * 5e-3 / 1.1, 0.05);
}

TEST(ImageSensor, TheScenarioDefaultsAreTheRecommendedTracker) {
  // data/scenarios/defaults.yaml's tracker section and tracking::recommendedTrackerOptions() (the
  // defaults of `seahold track` and of the tracker study) are the same perception.
  const io::TrackerConfig t = io::loadScenario({}).tracker;
  const tracking::TrackerOptions r = tracking::recommendedTrackerOptions();
  EXPECT_EQ(t.features, r.max_features);
  EXPECT_EQ(t.window, r.window);
  EXPECT_EQ(t.levels, r.levels);
  EXPECT_EQ(t.selection_block, r.selection_block);
  EXPECT_EQ(t.min_distance, r.min_distance);
  EXPECT_EQ(t.grid, r.grid);
  EXPECT_EQ(t.photometric, r.photometric_normalisation);
  EXPECT_EQ(t.reference, r.reference_registration);
  EXPECT_EQ(t.x84_frames, r.x84_frames);
  EXPECT_TRUE(t.reacquire);
  EXPECT_EQ(t.reacquire_below, r.reacquire_below);
}

}  // namespace
}  // namespace seahold::sim
