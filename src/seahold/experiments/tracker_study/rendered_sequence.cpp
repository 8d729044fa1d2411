// Study frames from seahold's renderer.
#include "seahold/experiments/tracker_study/rendered_sequence.hpp"

#include <cmath>

#include "seahold/core/rotation.hpp"

namespace seahold::experiments {

namespace {
constexpr double kStudyFocalPx = 400.0;  ///< photoCamera()'s focal length, the unit of a study pose
}

RenderedSequence::RenderedSequence(const scene::RenderOptions& options) : renderer_(options) {}

Pose RenderedSequence::cameraPose(const PhotoMotion::Pose& pose) const {
  const double Z = renderer_.options().seabed.distance_m;
  Pose wMc;
  const double metres_per_px = Z / renderer_.options().camera.alpha_x;
  wMc.t = Vec3(pose.t.x() * metres_per_px, pose.t.y() * metres_per_px, Z - pose.scale * Z);
  const double tilt = std::atan(kStudyFocalPx * pose.tilt.norm());
  const Vec3 axis = pose.tilt.norm() > 0 ? Vec3(-pose.tilt.y(), pose.tilt.x(), 0.0).normalized() : Vec3::UnitX();
  wMc.R = Eigen::AngleAxisd(pose.theta, Vec3::UnitZ()).toRotationMatrix() * Eigen::AngleAxisd(tilt, axis).toRotationMatrix();
  return wMc;
}

void RenderedSequence::render(const PhotoMotion::Pose& pose, cv::Mat& out, Rng& rng) const {
  if (pose.lamp == 1.0) {
    renderer_.render(cameraPose(pose), out, &rng);
    return;
  }
  scene::RenderOptions dim = renderer_.options();
  dim.lamp.level_percent *= pose.lamp;
  scene::Renderer(dim, renderer_.texture()).render(cameraPose(pose), out, &rng);
}

Mat3 RenderedSequence::truth(const PhotoMotion::Pose& pose0, const PhotoMotion::Pose& posek) const {
  return renderer_.planeHomography(cameraPose(pose0), cameraPose(posek));
}

}  // namespace seahold::experiments
