#include "seahold/scene/seabed_plane.hpp"

#include <cmath>

#include "seahold/core/error.hpp"

namespace seahold::scene {

namespace {
Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 rotY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
}  // namespace

SeabedPlane SeabedPlane::fromSlope(double distance_m, double slope_rad, double azimuth_rad) {
  SeabedPlane plane;
  plane.wMs.R = rotZ(azimuth_rad) * rotY(-slope_rad) * rotZ(-azimuth_rad);
  plane.wMs.t = Vec3(0.0, 0.0, distance_m);
  return plane;
}

Vec3 SeabedPlane::pointWorld(const Vec2& uv_s) const { return wMs * Vec3(uv_s.x(), uv_s.y(), 0.0); }

Vec3 SeabedPlane::upNormalWorld() const { return -wMs.R.col(2); }

double SeabedPlane::heightAbove(const Vec3& p_w) const { return upNormalWorld().dot(p_w - wMs.t); }

Mat3 SeabedPlane::pixelFromSeabed(const camera::Intrinsics& K, const Pose& wMc) const {
  const Pose cMs = wMc.inverse() * wMs;
  Mat3 M;
  M.col(0) = cMs.R.col(0);
  M.col(1) = cMs.R.col(1);
  M.col(2) = cMs.t;
  return K.A() * M;
}

Mat3 SeabedPlane::homography(const camera::Intrinsics& K, const Pose& wMc0, const Pose& wMc1) const {
  SEAHOLD_CHECK(heightAbove(wMc0.t) > 0.0 && heightAbove(wMc1.t) > 0.0,
                "plane homography needs both cameras above the seabed");
  Mat3 H = pixelFromSeabed(K, wMc1) * pixelFromSeabed(K, wMc0).inverse();
  return H / H(2, 2);
}

std::optional<Vec3> SeabedPlane::pointAtPixel(const camera::Intrinsics& K, const Pose& wMc,
                                              const Vec2& p) const {
  if (heightAbove(wMc.t) <= 0.0) return std::nullopt;
  const Vec3 m = K.Ainv() * Vec3(p.x(), p.y(), 1.0);
  const Vec3 ray_w = wMc.R * m;
  const Vec3 n_w = upNormalWorld();
  const double denom = n_w.dot(ray_w);
  if (denom >= -1e-12) return std::nullopt;  // ray parallel to the plane or pointing away
  const double lambda = -heightAbove(wMc.t) / denom;
  return wMc.t + lambda * ray_w;
}

}  // namespace seahold::scene
