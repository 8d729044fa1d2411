#pragma once
// The seabed as a plane in the world frame W (NED, z down).
//
// The seabed frame S has its origin on the plane, directly below the world origin at depth
// distance_m (so a level camera at the origin is distance_m above it), x_s and y_s in the plane
// and z_s the plane's normal pointing down, into the seabed. Seabed (texture) co-ordinates
// uv_s = (x_s, y_s) are metres on the plane.
//
//   wRs = Rz(azimuth) Ry(-slope) Rz(-azimuth),   wts = [0 0 distance]^T
//
// so with slope = 0, wRs = I and uv_s = (x_w, y_w); a slope tilts the plane about the horizontal
// axis perpendicular to the azimuth, the seabed getting deeper along the azimuth direction.
//
// Image of the plane: a seabed point p_s = [u v 0] projects through the camera pose wMc to the
// pixel p ~ G [u v 1]^T with
//
//   G = A [r1 r2 t],   cMs = wMc^-1 wMs = [cRs | cts], r1, r2 the first two columns of cRs, t = cts,
//
// and between two camera poses the plane induces the pixel homography (4.3.1)
//
//   1H0 = G1 G0^-1 = A (1R0 + 1t0 n0^T / d0) A^-1,
//
// normalised here so that h33 = 1.
#include <optional>

#include "seahold/camera/pinhole.hpp"
#include "seahold/core/pose.hpp"

namespace seahold::scene {

struct SeabedPlane {
  Pose wMs;  ///< pose of the seabed frame S in the world

  /// Plane at depth distance_m below the world origin, tilted by slope_rad (0 <= slope < pi/2)
  /// towards azimuth_rad (measured from x_w towards y_w).
  static SeabedPlane fromSlope(double distance_m, double slope_rad, double azimuth_rad);

  /// World point of seabed co-ordinates uv_s (metres).
  Vec3 pointWorld(const Vec2& uv_s) const;
  /// Unit normal pointing up, out of the seabed into the water, in W.
  Vec3 upNormalWorld() const;
  /// Signed height of p_w above the plane, metres (positive on the water side).
  double heightAbove(const Vec3& p_w) const;

  /// G = A [r1 r2 t]: homogeneous map from seabed co-ordinates (metres) to pixels.
  Mat3 pixelFromSeabed(const camera::Intrinsics& K, const Pose& wMc) const;
  /// 1H0 = G1 G0^-1, pixels of camera 0 to pixels of camera 1, h33 = 1. Precondition: both cameras
  /// above the plane (heightAbove > 0).
  Mat3 homography(const camera::Intrinsics& K, const Pose& wMc0, const Pose& wMc1) const;
  /// Seabed point seen at pixel p (back-projection); nullopt when the ray does not reach the plane
  /// in front of the camera or the camera is not above it.
  std::optional<Vec3> pointAtPixel(const camera::Intrinsics& K, const Pose& wMc, const Vec2& p) const;
};

}  // namespace seahold::scene
