#pragma once
// Hartley's isotropic normalisation of image points (4.15), used by the DLT homography and the
// 8-point algorithm: the points are centred on their centroid c and scaled by 1/s, with
//   s = (1 / (n sqrt 2)) sum_i |m_i - c|,
// so that their mean distance to the origin is sqrt 2. In homogeneous co-ordinates
//
//       [ 1/s  0   -c_x/s ]                   [ s  0  c_x ]
//   T = [ 0   1/s  -c_y/s ],           T^-1 = [ 0  s  c_y ].
//       [ 0    0    1     ]                   [ 0  0  1   ]
#include <optional>
#include <span>

#include "seahold/core/types.hpp"

namespace seahold::geometry {

struct HartleyTransform {
  Vec2 centroid = Vec2::Zero();
  double scale = 1.0;  ///< s above (same unit as the points)

  /// Normalised point T m.
  Vec2 apply(const Vec2& m) const { return (m - centroid) / scale; }
  Mat3 T() const;
  Mat3 Tinv() const;
};

/// T of (4.15) for the points; nullopt when the set is empty, non-finite or all points coincide
/// (s <= min_scale), where no normalisation exists.
std::optional<HartleyTransform> hartleyTransform(std::span<const Vec2> points, double min_scale = 1e-12);

}  // namespace seahold::geometry
