#pragma once
// Study frames from seahold's underwater renderer (scene/renderer.hpp): the ANGUS camera (table
// 5.1, 512 x 512) 1.1 m above a rendered seabed, lit by its lamp at 50 %. A study pose maps to
// the camera's: the view-centre translation t (pixels) becomes t Z / alpha_x metres over the
// seabed, so that the image moves as many pixels a frame as in the photograph sequences; roll
// theta a yaw of the camera about its optical axis, scale s the altitude s Z, and the tilt a
// rotation of atan(400 |tilt|) about the axis perpendicular to it (400 px: photoCamera()'s focal
// length, so the angle is the photograph sequences' one); the lamp factor scales the lamp's level. The truth is the
// renderer's own plane homography (Renderer::planeHomography).
#include <memory>

#include "seahold/experiments/tracker_study/photo_sequence.hpp"
#include "seahold/scene/renderer.hpp"

namespace seahold::experiments {

class RenderedSequence final : public StudySequence {
 public:
  /// Builds the seabed texture of `options` (about 0.5 s for the procedural ones).
  explicit RenderedSequence(const scene::RenderOptions& options);
  void render(const PhotoMotion::Pose& pose, cv::Mat& out, Rng& rng) const override;
  Mat3 truth(const PhotoMotion::Pose& pose0, const PhotoMotion::Pose& posek) const override;
  camera::Intrinsics camera() const override { return renderer_.options().camera; }
  /// The camera pose of a study pose.
  Pose cameraPose(const PhotoMotion::Pose& pose) const;
  const scene::Renderer& renderer() const { return renderer_; }

 private:
  scene::Renderer renderer_;
};

}  // namespace seahold::experiments
