#pragma once
// What a sensor gives the estimator each period: for every feature (a target point or a tracked
// seabed feature), its normalised co-ordinates in the desired image and now, its pixels, and
// whether it is still seen. Lost features are dropped from both sets (R5.4).
#include <vector>

#include "seahold/core/types.hpp"

namespace seahold::sim {

struct Correspondences {
  std::vector<Vec2> m_star;     ///< desired image, normalised
  std::vector<Vec2> m;          ///< current image, normalised (valid where visible)
  /// Desired pixel. For a point outside a bounded image at the start: its projection, outside
  /// the image (the point is never visible). NaN marks a point that was never projected (behind
  /// the camera at the start); every entry is defined.
  std::vector<Vec2> pixel_star;
  std::vector<Vec2> pixel;      ///< current pixel (pixel_star where not visible)
  std::vector<char> visible;
  int num_visible = 0;
  std::size_t size() const { return m.size(); }
};

}  // namespace seahold::sim
