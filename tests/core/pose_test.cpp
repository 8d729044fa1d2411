#include "seahold/core/pose.hpp"

#include <gtest/gtest.h>

#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold {
namespace {

Pose randomPose(Rng& rng) {
  return {rotationFromRpy({rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3)}),
          {rng.normal(), rng.normal(), rng.normal()}};
}

TEST(Pose, ComposeWithInverseIsIdentity) {
  Rng rng(4);
  for (int i = 0; i < 100; ++i) {
    const Pose aMb = randomPose(rng);
    const Pose aMa = aMb * aMb.inverse();
    EXPECT_LT((aMa.R - Mat3::Identity()).norm(), 1e-12);
    EXPECT_LT(aMa.t.norm(), 1e-12);
  }
}

TEST(Pose, MatrixFormAgreesWithComposition) {
  Rng rng(5);
  const Pose aMb = randomPose(rng), bMc = randomPose(rng);
  EXPECT_LT(((aMb * bMc).matrix() - aMb.matrix() * bMc.matrix()).norm(), 1e-12);
  const Vec3 p_c(0.1, -0.4, 2.0);
  EXPECT_LT(((aMb * bMc) * p_c - aMb * (bMc * p_c)).norm(), 1e-12);
}

TEST(Pose, FromEtaPlacesTheBodyInTheEarthFrame) {
  Vec6 eta;
  eta << 1, 2, 3, 0, 0, M_PI / 2;
  const Pose wMb = poseFromEta(eta);
  // Forward (body x) points to Earth y (east) when psi = 90 deg.
  EXPECT_LT((wMb.R * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-12);
  EXPECT_LT((wMb * Vec3::Zero() - Vec3(1, 2, 3)).norm(), 1e-12);
}

}  // namespace
}  // namespace seahold
