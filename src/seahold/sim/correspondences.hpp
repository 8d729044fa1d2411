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
  std::vector<Vec2> pixel_star;
  std::vector<Vec2> pixel;      ///< current pixel (last known where lost)
  std::vector<char> visible;
  int num_visible = 0;
  std::size_t size() const { return m.size(); }
};

}  // namespace seahold::sim
