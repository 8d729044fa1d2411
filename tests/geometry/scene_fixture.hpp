#pragma once
// Random planar and non-planar two-view scenes for the geometry tests (seeded).
#include <vector>

#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/core/types.hpp"

namespace seahold::geometry::test {

struct TwoViews {
  Mat3 cRd = Mat3::Identity();
  Vec3 ctd = Vec3::Zero();
  Vec3 n_d = Vec3::UnitZ();  ///< plane n_d^T X_d = d (planar scenes)
  double d = 1.0;
  std::vector<Vec3> X_d;     ///< points in D
  std::vector<Vec2> m_d, m_c;
  std::vector<double> Z_d, Z_c;
};

inline Vec3 randomUnit(Rng& rng) {
  Vec3 v(rng.normal(), rng.normal(), rng.normal());
  return v.normalized();
}

/// A unit normal within max_tilt of the optical axis (+Z of D).
inline Vec3 randomNormal(Rng& rng, double max_tilt) {
  const double tilt = rng.uniform(0.0, max_tilt);
  const double az = rng.uniform(-3.14159265358979, 3.14159265358979);
  return Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
}

/// Fills m_d, m_c, Z_d, Z_c from X_d and the motion; false if a point is not in front of both.
inline bool project(TwoViews& s) {
  s.m_d.clear();
  s.m_c.clear();
  s.Z_d.clear();
  s.Z_c.clear();
  for (const Vec3& X : s.X_d) {
    const Vec3 Xc = s.cRd * X + s.ctd;
    if (X.z() < 0.1 || Xc.z() < 0.1) return false;
    s.m_d.push_back(X.hnormalized());
    s.m_c.push_back(Xc.hnormalized());
    s.Z_d.push_back(X.z());
    s.Z_c.push_back(Xc.z());
  }
  return true;
}

/// Points on the plane n_d^T X = d seen inside a +-0.4 normalised field of view of D.
inline void pointsOnPlane(TwoViews& s, Rng& rng, int count) {
  s.X_d.clear();
  for (int i = 0; i < count; ++i) {
    const Vec3 ray(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), 1.0);
    s.X_d.push_back(ray * (s.d / s.n_d.dot(ray)));
  }
}

/// A random planar scene: plane tilted up to 60 deg at d in [1, 4] m, motion of up to 30 deg and
/// up to 0.6 d of translation; retried until every point is in front of both cameras.
inline TwoViews randomPlanarScene(Rng& rng, int count) {
  TwoViews s;
  for (;;) {
    s.n_d = randomNormal(rng, 1.05);
    s.d = rng.uniform(1.0, 4.0);
    s.cRd = rotationFromThetaU(randomUnit(rng) * rng.uniform(0.0, 0.5));
    s.ctd = randomUnit(rng) * rng.uniform(0.05, 0.6) * s.d;
    pointsOnPlane(s, rng, count);
    if (project(s) && s.d + (s.cRd * s.n_d).dot(s.ctd) > 0.2 * s.d) return s;
  }
}

/// A random non-planar scene: depths 2-6 m, motion up to 30 deg, translation 0.3-1 m.
inline TwoViews randomGeneralScene(Rng& rng, int count) {
  TwoViews s;
  for (;;) {
    s.cRd = rotationFromThetaU(randomUnit(rng) * rng.uniform(0.0, 0.5));
    s.ctd = randomUnit(rng) * rng.uniform(0.3, 1.0);
    s.X_d.clear();
    for (int i = 0; i < count; ++i) {
      const double Z = rng.uniform(2.0, 6.0);
      s.X_d.emplace_back(rng.uniform(-0.4, 0.4) * Z, rng.uniform(-0.4, 0.4) * Z, Z);
    }
    if (project(s)) return s;
  }
}

}  // namespace seahold::geometry::test
