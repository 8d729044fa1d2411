#include "seahold/vehicle/kinematics.hpp"

#include <gtest/gtest.h>

#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::vehicle {
namespace {

Vec3 randomRpy(Rng& rng) { return {rng.uniform(-3, 3), rng.uniform(-1.4, 1.4), rng.uniform(-3, 3)}; }

TEST(Kinematics, J1IsARotationEqualToRotationFromRpy) {
  Rng rng(11);
  for (int i = 0; i < 200; ++i) {
    const Vec3 rpy = randomRpy(rng);
    const Mat3 R = J1(rpy);
    EXPECT_TRUE(isRotation(R, 1e-12));
    EXPECT_LT((R - rotationFromRpy(rpy)).norm(), 1e-15);
  }
}

TEST(Kinematics, J1IsZyxComposition) {
  const Vec3 rpy(0.3, -0.2, 1.1);
  const Mat3 R = (Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy[0], Vec3::UnitX()))
                     .toRotationMatrix();
  EXPECT_LT((J1(rpy) - R).norm(), 1e-14);
}

// The Euler-angle derivative of R(t) = R0 exp(t [omega]x), a constant body rate, is J2 omega.
TEST(Kinematics, J2MatchesFiniteDifferencesOfEulerAngles) {
  Rng rng(12);
  for (int i = 0; i < 100; ++i) {
    const Vec3 rpy = {rng.uniform(-3, 3), rng.uniform(-1.3, 1.3), rng.uniform(-3, 3)};
    const Vec3 omega_B(rng.normal(), rng.normal(), rng.normal());
    const Mat3 R0 = J1(rpy);
    const double dt = 1e-6;
    const Vec3 rpy_plus = rpyFromRotation(R0 * rotationFromThetaU(omega_B * dt));
    const Vec3 rpy_minus = rpyFromRotation(R0 * rotationFromThetaU(-omega_B * dt));
    Vec3 d = rpy_plus - rpy_minus;
    for (int k = 0; k < 3; ++k) d[k] = std::remainder(d[k], 2.0 * M_PI);  // atan2 wrap
    const Vec3 fd = d / (2.0 * dt);
    EXPECT_LT((fd - J2(rpy) * omega_B).norm(), 1e-6 * (1.0 + omega_B.norm() / std::cos(rpy[1])))
        << "rpy " << rpy.transpose();
  }
}

TEST(Kinematics, EtaDotIsBlockDiagonalJ) {
  Rng rng(13);
  const Vec6 eta = (Vec6() << 1, 2, 3, randomRpy(rng)).finished();
  Vec6 nu;
  for (int k = 0; k < 6; ++k) nu[k] = rng.normal();
  EXPECT_LT((etaDot(eta, nu) - J(eta) * nu).norm(), 1e-14);
  EXPECT_LT((etaDot(eta, nu).head<3>() - J1(eta.tail<3>()) * nu.head<3>()).norm(), 1e-14);
  EXPECT_TRUE((J(eta).topRightCorner<3, 3>().isZero()));
  EXPECT_TRUE((J(eta).bottomLeftCorner<3, 3>().isZero()));
}

TEST(Kinematics, BodyCurrentIsEarthCurrentRotatedIntoTheBody) {
  // Heading psi = 90 deg (facing east): a current flowing north is felt from the port side,
  // i.e. along -y in the body frame.
  Vec6 eta = Vec6::Zero();
  eta[5] = M_PI / 2;
  EXPECT_LT((bodyCurrent(eta, Vec3(1, 0, 0)) - Vec3(0, -1, 0)).norm(), 1e-15);
  // In general J1 maps it back.
  Rng rng(14);
  const Vec6 eta2 = (Vec6() << 0, 0, 0, randomRpy(rng)).finished();
  const Vec3 Vc_W(-0.6, -0.2, -0.2);
  EXPECT_LT((J1(eta2.tail<3>()) * bodyCurrent(eta2, Vc_W) - Vc_W).norm(), 1e-15);
  const Vec6 nu = (Vec6() << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished();
  const Vec6 nu_t = relativeVelocity(eta2, nu, Vc_W);
  // In the Earth frame the relative velocity is the vehicle's less the water's.
  EXPECT_LT((J1(eta2.tail<3>()) * nu_t.head<3>() - (J1(eta2.tail<3>()) * nu.head<3>() - Vc_W)).norm(), 1e-14);  // rounding of two 3x3 products
  EXPECT_EQ(nu_t.tail<3>(), nu.tail<3>());
}

}  // namespace
}  // namespace seahold::vehicle
