#pragma once
// Depth of a plane point in the current view from the homography (6.6) and (6.13).
//
// For a point on the plane n_d^T X_d = d seen at m~_d = [x_d y_d 1]^T in D and m~_c in C
// (normalised co-ordinates), Z_d = d / (n_d^T m~_d) and Z_c = d_c / (n_c^T m~_c), where
// n_c = cRd n_d is the normal in the CURRENT frame (A11: Tsai returns n in the desired frame)
// and d_c / d = det H for H normalised as in homography.hpp. Hence
//
//   Z_c / Z_d = det(H) (n_d^T m~_d) / (n_c^T m~_c)                              (6.6)
//   Z_c = rho d,   rho = det(H) / (n_c^T m~_c)                                  (6.13)
//
// Both are dimensionless. Preconditions: H normalised (middle singular value 1, positive-depth
// sign), n_d of unit length.
#include <optional>

#include "seahold/core/types.hpp"

namespace seahold::geometry {

/// Z/Z* of (6.6) (Z = Z_c, Z* = Z_d). nullopt when either denominator n^T m~ is not positive
/// (the point would be behind a camera) or the result is not finite and positive.
std::optional<double> depthRatio(const Mat3& H, const Mat3& cRd, const Vec3& n_d, const Vec2& m_d, const Vec2& m_c);

/// rho of (6.13): Z_c = rho d, with d the desired camera-plane distance. nullopt when
/// n_c^T m~_c is not positive or the result is not finite and positive.
std::optional<double> depthOverDesiredDistance(const Mat3& H, const Mat3& cRd, const Vec3& n_d, const Vec2& m_c);

}  // namespace seahold::geometry
