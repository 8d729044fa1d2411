#include "seahold/servo/control_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/QR>

#include "scene_fixture.hpp"
#include "seahold/core/random.hpp"
#include "seahold/core/rotation.hpp"

namespace seahold::servo {
namespace {

using test::measure;
using test::PlanarScene;
using test::poseFromRpyAndPosition;
using test::se3Exp;

// R6.3: M1 = (0.25, 0.25) on the plane Z = 3 m, n* = [0 0 1], d* = 3 m.
const PlanarScene kM1Scene = test::sceneWithPoint(Vec3::UnitZ(), 3.0, Vec2(0.25 / 3.0, 0.25 / 3.0));

TwoHalfDTask taskAt(const Pose& dMc, TaskVariant variant, const PlanarScene& scene = kM1Scene) {
  const auto task = twoHalfDTask(measure(scene, dMc), {.variant = variant, .d_star = scene.d_star});
  EXPECT_TRUE(task.has_value());
  return *task;
}

// ------------------------------------------------------------------------------------------ (6.26)

struct Displacement {
  Vec3 t;
  double psi;
  int component;  // of nu_r = [u v w r] that must oppose it
  double sign;    // of the displacement along that component
};

TEST(ReducedLaw, DemandOpposesEachDisplacementWithTheThesisGains) {
  const Displacement cases[] = {
      {{0.1, 0, 0}, 0, 0, 1},  {{-0.1, 0, 0}, 0, 0, -1}, {{0, 0.1, 0}, 0, 1, 1},  {{0, -0.1, 0}, 0, 1, -1},
      {{0, 0, 0.1}, 0, 2, 1},  {{0, 0, -0.1}, 0, 2, -1}, {{0, 0, 0}, 0.1, 3, 1},  {{0, 0, 0}, -0.1, 3, -1},
  };
  for (TaskVariant variant : {TaskVariant::thesis, TaskVariant::tilt_compensated}) {
    for (const Displacement& c : cases) {
      ReducedTwoHalfDController ctrl;  // thesis gains, lambda = 1
      const TwoHalfDTask task = taskAt(poseFromRpyAndPosition(Vec3(0, 0, c.psi), c.t), variant);
      // Several samples at the same pose: P and I push back, D is zero.
      for (int k = 0; k < 3; ++k) {
        const auto cmd = ctrl.update(task);
        ASSERT_TRUE(cmd.has_value());
        EXPECT_LT(c.sign * cmd->nu_r[c.component], 0.0)
            << "variant " << static_cast<int>(variant) << " t " << c.t.transpose() << " psi " << c.psi
            << " nu_r " << cmd->nu_r.transpose();
      }
    }
  }
}

TEST(ReducedLaw, KinematicLoopReturnsToTheStart) {
  // nu_s = J_r nu_r applied as a velocity: e_dot = L_r nu_r = -lambda L_r L_r^+ K e.
  for (TaskVariant variant : {TaskVariant::thesis, TaskVariant::tilt_compensated}) {
    ReducedLawOptions opt;
    opt.pid.K_P << 1, 1, 1, 0, 0, 1;
    opt.pid.K_D.setZero();
    opt.pid.K_I.setZero();
    opt.pid.T_s = 0.1;
    ReducedTwoHalfDController ctrl(opt);
    Pose dMc = poseFromRpyAndPosition(Vec3(0, 0, 0.3), Vec3(0.3, -0.2, 0.25));
    for (int k = 0; k < 400; ++k) {
      const auto cmd = ctrl.update(taskAt(dMc, variant));
      ASSERT_TRUE(cmd.has_value());
      dMc = dMc * se3Exp(reductionMatrix() * cmd->nu_r * opt.pid.T_s);
    }
    EXPECT_LT(dMc.t.norm(), 1e-6);
    EXPECT_LT(thetaUFromRotation(dMc.R).norm(), 1e-6);
  }
}

TEST(ReducedLaw, UnderAPersistentTiltOnlyTheCompensatedTaskHoldsStation) {
  // A9: roll and pitch held by the plant (not by the law) at -0.9 and +2.7 deg. The thesis
  // task is zeroed d* tan(tilt) off station; the tilt-compensated task at the station.
  const double phi = -0.9 * M_PI / 180.0, theta = 2.7 * M_PI / 180.0;
  for (TaskVariant variant : {TaskVariant::thesis, TaskVariant::tilt_compensated}) {
    ReducedLawOptions opt;
    opt.pid.K_P << 1, 1, 1, 0, 0, 1;
    opt.pid.K_D.setZero();
    opt.pid.K_I.setZero();
    opt.pid.T_s = 0.1;
    ReducedTwoHalfDController ctrl(opt);
    Vec3 p = Vec3::Zero();
    double psi = 0.0;
    for (int k = 0; k < 600; ++k) {
      const Pose dMc = poseFromRpyAndPosition(Vec3(phi, theta, psi), p);
      const auto cmd = ctrl.update(taskAt(dMc, variant));
      ASSERT_TRUE(cmd.has_value());
      p += dMc.R * cmd->nu_r.head<3>() * opt.pid.T_s;
      psi += cmd->nu_r[3] * opt.pid.T_s;
    }
    if (variant == TaskVariant::thesis) {
      // Zero image error and log-depth: the tilted camera sees M1 where the level one did,
      // R^T (M1 - p) = M1, so p = M1 - R M1 (about -d* tan(theta), d* tan(phi)).
      const Vec3 M1(0.25, 0.25, 3.0), p_star = M1 - rotationFromRpy(Vec3(phi, theta, psi)) * M1;
      EXPECT_LT((p - p_star).norm(), 1e-6) << p.transpose() << " vs " << p_star.transpose();
    } else {
      EXPECT_LT(p.norm(), 1e-6);
      EXPECT_LT(std::abs(psi), 1e-6);
    }
  }
}

TEST(ReducedLaw, SingularReducedMatrixFailsAndLeavesThePidAlone) {
  ReducedTwoHalfDController ctrl;
  TwoHalfDTask singular = taskAt(poseFromRpyAndPosition(Vec3::Zero(), Vec3(0.1, 0, 0)), TaskVariant::thesis);
  singular.L.col(5).setZero();
  const auto failed = ctrl.update(singular);
  EXPECT_FALSE(failed.has_value());
  EXPECT_EQ(failed.failure(), core::Failure::SingularInteraction);
  const TwoHalfDTask task = taskAt(poseFromRpyAndPosition(Vec3::Zero(), Vec3(0.1, 0, 0)), TaskVariant::thesis);
  const auto cmd = ctrl.update(task);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_LT((cmd->pid.integral - task.e * 0.2).norm(), 1e-15);
  EXPECT_LT(cmd->pid.e_dot.norm(), 1e-15);
}

TEST(ReducedLaw, FreeFunctionIsTheLeastSquaresVelocity) {
  // (6.26) solves L_r nu_r = -lambda term in the least-squares sense: a term that L_r can
  // produce (term = L_r y) gives back nu_r = -lambda y exactly; a term orthogonal to L_r's
  // columns asks for no motion at all.
  const TwoHalfDTask task = taskAt(poseFromRpyAndPosition(Vec3(0, 0, 0.1), Vec3(0.1, 0.2, 0)), TaskVariant::thesis);
  const Mat64 L_r = reducedInteraction(task.L);
  const Mat46 pinv = *reducedPseudoInverse(L_r);
  const Vec4 y(0.3, -0.2, 0.1, 0.05);
  EXPECT_LT((reducedLaw(pinv, L_r * y, 0.5) + 0.5 * y).norm(), 1e-12);
  const Eigen::FullPivHouseholderQR<Mat64> qr(L_r);
  const Vec6 orthogonal = Mat6(qr.matrixQ()).col(5);  // spans the complement of L_r's range
  EXPECT_LT((L_r.transpose() * orthogonal).norm(), 1e-12);
  EXPECT_LT(reducedLaw(pinv, orthogonal, 0.5).norm(), 1e-12);
}

// ------------------------------------------------------------------------------------ (6.19-6.21)

TEST(ProportionalLaw, InvertsLAndLeavesOmegaLUnchanged) {
  Rng rng(5);
  for (int i = 0; i < 30; ++i) {
    const PlanarScene scene = test::randomScene(rng);
    const Pose dMc = poseFromRpyAndPosition(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1, 1)),
                                            Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)));
    const TwoHalfDTask task = taskAt(dMc, TaskVariant::thesis, scene);
    const double lambda = 0.7;
    const auto cmd = proportionalLaw(task, Vec6::Ones(), lambda);
    ASSERT_TRUE(cmd.has_value());
    EXPECT_LT((task.L * cmd->nu + lambda * task.e).norm(), 1e-12);                  // (6.18) with K = I
    EXPECT_LT((cmd->nu.tail<3>() + lambda * task.e.tail<3>()).norm(), 1e-12);        // (6.21)
  }
}

TEST(ProportionalLaw, DemandsRollAndPitchRatesTheVehicleCannotApply) {
  // A rolled and pitched camera at the start: the six-d.o.f. law asks for p and q (6.2.1).
  const TwoHalfDTask task = taskAt(poseFromRpyAndPosition(Vec3(0.05, -0.04, 0), Vec3::Zero()), TaskVariant::thesis);
  const auto cmd = proportionalLaw(task);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_LT(cmd->pq[0], 0.0);  // rolled +: roll back
  EXPECT_GT(cmd->pq[1], 0.0);  // pitched -: pitch back
  EXPECT_EQ(cmd->nu_r, Vec4(cmd->nu[0], cmd->nu[1], cmd->nu[2], cmd->nu[5]));
}

TEST(ProportionalLaw, TiltCompensatedTaskHasNoInverse) {
  const auto cmd = proportionalLaw(taskAt(Pose::identity(), TaskVariant::tilt_compensated));
  EXPECT_FALSE(cmd.has_value());
  EXPECT_EQ(cmd.failure(), core::Failure::SingularInteraction);
}

// ---------------------------------------------------------------------------------- (7.5-7.7, 7.1)

// A fronto-parallel scene Z_g* = 1.1 m below the start camera (7.3.1).
struct Ch7Scene {
  std::vector<Vec3> points;  // in D
  std::vector<Vec2> desired;
  explicit Ch7Scene(Rng& rng) {
    for (int i = 0; i < 12; ++i) {
      points.emplace_back(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 1.1);
      desired.push_back(points.back().head<2>() / 1.1);
    }
  }
  std::vector<Vec2> seenFrom(const Vec2& position) const {
    std::vector<Vec2> s;
    for (const Vec3& p : points) s.push_back((p.head<2>() - position) / p.z());
    return s;
  }
};

// Reduced surge/sway model of table 7.1 (linear part of the drag at rest, no current) with
// saturated thrust, integrated at 10 ms under a controller sampled every T_s.
template <class Law>
double peakDistanceAfter(const Vec2& start, double T_end, Law law) {
  Vec2 x = start, v = Vec2::Zero(), thrust = Vec2::Zero();
  double peak = 0.0;
  const double dt = 0.01;
  const int per_sample = 20;
  for (int k = 0; static_cast<double>(k) * dt < T_end; ++k) {
    if (k % per_sample == 0) thrust = law(x, v).cwiseMax(-1.0).cwiseMin(1.0);
    const double fu = -350.0 * v.x() * (std::abs(v.x()) + 0.6) + 500.0 * thrust.x() + 200.0 * std::abs(thrust.x());
    const double fv = -680.0 * v.y() * (std::abs(v.y()) + 0.6) + 250.0 * thrust.y();
    v += dt * Vec2(fu / 1800.0, fv / 2200.0);
    x += dt * v;
    if (static_cast<double>(k) * dt > T_end - 20.0) peak = std::max(peak, x.norm());
    if (x.norm() > 10.0) return x.norm();
  }
  return peak;
}

TEST(CentresOfGravity, MeansAndTooFewPoints) {
  const std::vector<Vec2> s{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec2> d{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const auto g = centresOfGravity(s, d);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->s_g, Vec2(0.5, 0.5));
  EXPECT_EQ(g->s_g_star, Vec2(1.0, 1.0));
  EXPECT_EQ(g->count, 4);
  const auto few = centresOfGravity(std::span(s).first(3), std::span(d).first(3));
  EXPECT_FALSE(few.has_value());
  EXPECT_EQ(few.failure(), core::Failure::TooFewPoints);
  CogController ctrl;
  const auto cmd = ctrl.update(std::span(s).first(3), std::span(d).first(3), 1.0);
  EXPECT_EQ(cmd.failure(), core::Failure::TooFewPoints);
}

TEST(CogLaw, RestoringSignOpposesTheDisplacementAndThePrintedSignDoesNot) {
  Rng rng(7);
  const Ch7Scene scene(rng);
  for (const Vec2& dx : {Vec2(0.05, 0.0), Vec2(0.0, 0.05), Vec2(-0.05, 0.0), Vec2(0.0, -0.05)}) {
    CogController restoring;
    CogController printed(CogLawOptions{.printed_sign = true});
    const std::vector<Vec2> s = scene.seenFrom(dx);
    const auto a = restoring.update(s, scene.desired, 1.0);
    const auto b = printed.update(s, scene.desired, 1.0);
    ASSERT_TRUE(a.has_value() && b.has_value());
    EXPECT_NEAR(a->Z_g, 1.1, 1e-15);
    const int i = dx.x() != 0.0 ? 0 : 1;
    EXPECT_LT(a->beta_gamma[i] * dx[i], 0.0);
    EXPECT_GT(b->beta_gamma[i] * dx[i], 0.0);
    // -lambda L^+ e = +Z_g e (A10): the proportional part is -K_p dx exactly on a flat scene.
    const double Kp = thesisCogGains().K_P[i];
    const double Ki = thesisCogGains().K_I[i];
    EXPECT_NEAR(a->beta_gamma[i], -(Kp + Ki * 0.2) * dx[i], 1e-12);
  }
}

TEST(CogLaw, DepthFollowsDetH) {
  CogController ctrl;
  const auto cmd = ctrl.update(Vec2(0.01, 0), Vec2::Zero(), 0.9);
  ASSERT_TRUE(cmd.has_value());
  EXPECT_NEAR(cmd->Z_g, 1.1 * 0.9, 1e-15);  // (7.7)
  EXPECT_EQ(ctrl.update(Vec2::Zero(), Vec2::Zero(), 0.0).failure(), core::Failure::PointBehindCamera);
}

TEST(CogLaw, ClosedLoopRestoresWithTheCorrectedSignAndDivergesWithThePrinted) {
  Rng rng(8);
  const Ch7Scene scene(rng);
  auto loop = [&](bool printed_sign) {
    CogController ctrl(CogLawOptions{.printed_sign = printed_sign});
    return peakDistanceAfter(Vec2(0.1, -0.05), 150.0, [&](const Vec2& x, const Vec2&) {
      return ctrl.update(scene.seenFrom(x), scene.desired, 1.0)->beta_gamma;
    });
  };
  EXPECT_LT(loop(false), 0.01);
  EXPECT_GT(loop(true), 1.0);
}

TEST(GroundTruthPid, RestoringSignAndClosedLoop) {
  GroundTruthController ctrl;
  const Vec2 u = ctrl.update(Vec2(0.1, -0.1), Vec2::Zero());
  EXPECT_LT(u.x(), 0.0);
  EXPECT_GT(u.y(), 0.0);
  EXPECT_NEAR(u.x(), -(1.0 * 0.1 + 0.01 * 0.1 * 0.2), 1e-15);
  GroundTruthController moving;
  EXPECT_LT(moving.update(Vec2::Zero(), Vec2(0.2, 0.0)).x(), 0.0);  // damping opposes the velocity
  GroundTruthController printed(GroundTruthOptions{.printed_sign = true});
  EXPECT_GT(printed.update(Vec2(0.1, -0.1), Vec2::Zero()).x(), 0.0);

  auto loop = [](bool printed_sign) {
    GroundTruthController c(GroundTruthOptions{.printed_sign = printed_sign});
    return peakDistanceAfter(Vec2(0.1, -0.05), 150.0, [&](const Vec2& x, const Vec2& v) { return c.update(x, v); });
  };
  EXPECT_LT(loop(false), 0.01);
  EXPECT_GT(loop(true), 1.0);
}

// ------------------------------------------------------------------------------------- (1.9, 7.4)

struct PointTarget {
  std::vector<Vec3> P_d{{0.2, 0.2, 1.0}, {-0.2, 0.2, 1.0}, {-0.2, -0.2, 1.0}, {0.2, -0.2, 1.0}};
  std::vector<Vec2> desired() const {
    std::vector<Vec2> s;
    for (const Vec3& p : P_d) s.push_back(p.head<2>() / p.z());
    return s;
  }
};

TEST(ImageBasedLaw, KinematicLoopConvergesToTheDesiredPose) {
  const PointTarget target;
  const std::vector<Vec2> s_star = target.desired();
  Pose dMc = poseFromRpyAndPosition(Vec3(0.05, -0.08, 0.2), Vec3(0.05, -0.04, 0.1));
  const double dt = 0.05;
  for (int k = 0; k < 600; ++k) {
    std::vector<Vec2> s;
    std::vector<double> Z;
    for (const Vec3& p : target.P_d) {
      const Vec3 X_c = dMc.inverse() * p;
      s.push_back(X_c.head<2>() / X_c.z());
      Z.push_back(X_c.z());
    }
    const auto cmd = imageBasedLaw(s, s_star, Z);
    ASSERT_TRUE(cmd.has_value());
    // Least squares: L^T (L T_c + lambda e) = 0.
    EXPECT_LT((cmd->L.transpose() * (cmd->L * cmd->T_c + cmd->e)).norm(), 1e-10);
    dMc = dMc * se3Exp(cmd->T_c * dt);
  }
  EXPECT_LT(dMc.t.norm(), 1e-6);
  EXPECT_LT(thetaUFromRotation(dMc.R).norm(), 1e-6);
}

TEST(ImageBasedLaw, ExpectedFailuresComeBackWithAReason) {
  const PointTarget target;
  const std::vector<Vec2> s = target.desired();
  const std::vector<double> Z(4, 1.0);
  EXPECT_EQ(imageBasedLaw(std::span(s).first(3), std::span(s).first(3), std::span(Z).first(3)).failure(),
            core::Failure::TooFewPoints);
  const std::vector<Vec2> same(4, Vec2(0.1, 0.1));
  EXPECT_EQ(imageBasedLaw(same, same, Z).failure(), core::Failure::SingularInteraction);
  const std::vector<double> behind{1.0, 1.0, -1.0, 1.0};
  EXPECT_EQ(imageBasedLaw(s, s, behind).failure(), core::Failure::PointBehindCamera);
  const auto at_goal = imageBasedLaw(s, s, Z);
  ASSERT_TRUE(at_goal.has_value());
  EXPECT_LT(at_goal->T_c.norm(), 1e-15);
}

TEST(LawOptions, ValidateNamesTheProblem) {
  EXPECT_FALSE(ReducedLawOptions{}.validate());
  EXPECT_TRUE(ReducedLawOptions{.lambda = 0.0}.validate());
  EXPECT_TRUE(CogLawOptions{.Z_g_star = -1.0}.validate());
  EXPECT_TRUE(ImageBasedOptions{.min_points = 2}.validate());
  EXPECT_FALSE(GroundTruthOptions{}.validate());
}

}  // namespace
}  // namespace seahold::servo
