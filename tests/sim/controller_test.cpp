#include "seahold/sim/controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "seahold/core/rotation.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/sim/laws/law.hpp"

namespace seahold::sim {
namespace {

io::Scenario scenario(const std::string& scheme) {
  return io::loadScenario({.preset = "ch6-run1", .sets = {"control.scheme=" + scheme}});
}

/// Ideal correspondences of four points seen from the desired pose, unmoved.
Correspondences atGoal() {
  Correspondences c;
  for (const Vec2& m : {Vec2(-0.1, -0.1), Vec2(0.1, -0.1), Vec2(0.1, 0.1), Vec2(-0.1, 0.1)}) {
    c.m.push_back(m);
    c.m_star.push_back(m);
    c.pixel.push_back(Vec2::Zero());
    c.pixel_star.push_back(Vec2::Zero());
    c.visible.push_back(1);
  }
  c.num_visible = 4;
  return c;
}

/// The estimate of a camera rotated by cRd about its centre over a level plane, controlled
/// point at the centre of the desired image: m = pi(cRd [0 0 1]), Z/Z* = (cRd [0 0 1])_3.
geometry::PlanarMotionEstimate rotatedCamera(const Mat3& cRd) {
  geometry::PlanarMotionEstimate e;
  e.H = cRd;
  e.det_H = 1.0;
  e.motion.cRd = cRd;
  e.motion.n_d = Vec3::UnitZ();
  const Vec3 ray = cRd * Vec3::UnitZ();
  e.m_star = Vec2::Zero();
  e.m = ray.hnormalized();
  e.Z_ratio = ray.z();
  return e;
}

TEST(LawRegistry, EveryScenarioSchemeIsRegisteredWithItsNeeds) {
  for (io::Scheme s : {io::Scheme::TwoHalfD, io::Scheme::TwoHalfDTiltCompensated, io::Scheme::TwoHalfDFull,
                       io::Scheme::Cog2D, io::Scheme::GroundTruthPid, io::Scheme::ImageBased, io::Scheme::TwoHalfD6Dof})
    EXPECT_NE(laws().find(io::toString(s)), nullptr) << io::toString(s);
  EXPECT_EQ(laws().names().size(), 7u);
  // Only the fully actuated law hands the loop a body wrench; the others, ANGUS's [u v w r].
  for (const std::string& name : laws().names())
    EXPECT_EQ(laws().find(name)->needs.output,
              name == "2.5d-6dof" ? vehicle::DemandKind::BodyWrench : vehicle::DemandKind::Uvwr) << name;
  EXPECT_EQ(laws().find("2.5d-6dof")->needs.input, LawInput::DecomposedHomography);
  EXPECT_EQ(laws().find("2.5d")->needs.input, LawInput::DecomposedHomography);
  EXPECT_EQ(laws().find("2.5d-full")->needs.input, LawInput::DecomposedHomography);
  EXPECT_EQ(laws().find("2d-cog")->needs.input, LawInput::Homography);
  EXPECT_EQ(laws().find("ibvs")->needs.input, LawInput::Homography);
  EXPECT_EQ(laws().find("gt-pid")->needs.input, LawInput::TrueState);
  EXPECT_FALSE(laws().find("gt-pid")->needs.image());
  EXPECT_EQ(laws().find("no-such-law"), nullptr);
}

TEST(LawRegistry, RefusesADuplicateName) {
  LawRegistry r;
  const LawFactory none = [](const io::Scenario&) -> std::unique_ptr<ControlLaw> { return nullptr; };
  r.add("x", {}, none);
  EXPECT_THROW(r.add("x", {}, none), std::logic_error);
}

TEST(Controller, EveryImageLawCommandsNothingAtTheGoal) {
  const Correspondences obs = atGoal();
  const geometry::PlanarMotionEstimate est = rotatedCamera(Mat3::Identity());
  for (const char* scheme : {"2.5d", "2.5d-tilt-compensated", "2.5d-full", "2d-cog", "ibvs"}) {
    Controller c(scenario(scheme));
    const auto out = c.update({.obs = obs, .est = &est});
    ASSERT_TRUE(out) << scheme << ": " << out.message();
    EXPECT_LT(out->demand.norm(), 1e-12) << scheme;
    EXPECT_LT(out->e.norm(), 1e-12) << scheme;
  }
}

TEST(Controller, AnImageLawWithoutAnEstimateFails) {
  Controller c(scenario("2.5d"));
  const auto out = c.update({.obs = atGoal()});
  ASSERT_FALSE(out);
  EXPECT_EQ(out.message(), "no plane estimate");
}

TEST(Controller, TiltCompensationIgnoresRollAndPitchTheThesisTaskSeesThem) {
  // A camera rolled 0.1 rad and pitched -0.05 rad on station (dRc = R(rpy), cRd its
  // transpose): the thesis task (6.14) sees the controlled point move by about tan(angle); the
  // virtual level camera (A9) sees no error.
  const geometry::PlanarMotionEstimate est = rotatedCamera(rotationFromRpy(Vec3(0.1, -0.05, 0.0)).transpose());
  const Correspondences obs = atGoal();
  Controller thesis(scenario("2.5d")), level(scenario("2.5d-tilt-compensated"));
  const auto a = thesis.update({.obs = obs, .est = &est});
  const auto b = level.update({.obs = obs, .est = &est});
  ASSERT_TRUE(a && b);
  EXPECT_GT(a->e.head<2>().norm(), 0.05);
  EXPECT_LT(b->e.norm(), 1e-12);
}

TEST(Controller, TheYawCommandOpposesTheYawError) {
  // A yaw of the camera: e_6 = theta u_z (6.14); the reduced law (6.26) turns back.
  const geometry::PlanarMotionEstimate est = rotatedCamera(rotationFromRpy(Vec3(0.0, 0.0, 0.1)));
  for (const char* scheme : {"2.5d", "2.5d-full"}) {
    Controller c(scenario(scheme));
    const auto out = c.update({.obs = atGoal(), .est = &est});
    ASSERT_TRUE(out) << scheme;
    EXPECT_GT(std::abs(out->e[5]), 0.05) << scheme;
    EXPECT_LT(out->demand[3] * out->e[5], 0.0) << scheme;
  }
}

TEST(Controller, TheCogCommandIsLinearInTheDstarFactor) {
  // (7.7): the command is proportional to Z_g*, which the dstar fault scales.
  Correspondences obs = atGoal();
  for (Vec2& m : obs.m) m += Vec2(0.02, -0.01);
  geometry::PlanarMotionEstimate est = rotatedCamera(Mat3::Identity());
  Controller one(scenario("2d-cog")), two(scenario("2d-cog"));
  const auto a = one.update({.obs = obs, .est = &est, .dstar_factor = 1.0});
  const auto b = two.update({.obs = obs, .est = &est, .dstar_factor = 2.0});
  ASSERT_TRUE(a && b);
  EXPECT_GT(a->demand.head<2>().norm(), 1e-6);
  EXPECT_LT((b->demand - 2.0 * a->demand).norm(), 1e-12);
  EXPECT_EQ(a->demand.tail<2>(), Vec2::Zero());
}

TEST(Controller, TheGroundTruthPidRestoresTheTruePosition) {
  // (7.1) with the restoring sign (A10): the demand opposes the position error, per axis.
  Controller c(scenario("gt-pid"));
  EXPECT_FALSE(c.needs().image());
  const Vec2 x(0.3, -0.2);
  const auto out = c.update({.obs = Correspondences{}, .position_error_W = x, .velocity_W = Vec2::Zero()});
  ASSERT_TRUE(out);
  EXPECT_LT(out->demand[0] * x[0], 0.0);
  EXPECT_LT(out->demand[1] * x[1], 0.0);
  EXPECT_EQ(out->e.head<2>(), x);
}

}  // namespace
}  // namespace seahold::sim
