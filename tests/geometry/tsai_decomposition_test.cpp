#include "seahold/geometry/tsai_decomposition.hpp"

#include <cmath>
#include <limits>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "scene_fixture.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/geometry/homography.hpp"

namespace seahold::geometry {
namespace {

using test::randomPlanarScene;

double maxAbs(const Eigen::MatrixXd& M) { return M.cwiseAbs().maxCoeff(); }

/// Every candidate must reproduce H exactly with a proper rotation and a unit normal.
void expectCandidatesExplain(const TsaiDecomposition& r, const Mat3& H, double tol) {
  const double sigma2 = r.sigma(1);
  for (const PlanarMotion& m : r.candidates()) {
    EXPECT_TRUE(isRotation(m.cRd, 1e-9));
    if (r.normal_observable) {
      EXPECT_NEAR(m.n_d.norm(), 1.0, 1e-12);
      EXPECT_LT(maxAbs(homographyFromMotion(m.cRd, m.ctd_over_d, m.n_d) - H / sigma2), tol);
    } else {
      EXPECT_LT(maxAbs(m.cRd - H / sigma2), tol);
    }
  }
}

bool sameMotion(const PlanarMotion& a, const Mat3& R, const Vec3& t, const Vec3& n, double tol) {
  return maxAbs(a.cRd - R) < tol && maxAbs(a.ctd_over_d - t) < tol && maxAbs(a.n_d - n) < tol;
}

struct CvSolutions {
  std::vector<Mat3> R;
  std::vector<Vec3> t, n;
};

CvSolutions openCvDecompose(const Mat3& H) {
  cv::Mat Hcv(3, 3, CV_64F), K = cv::Mat::eye(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hcv.at<double>(r, c) = H(r, c);
  std::vector<cv::Mat> Rs, ts, ns;
  cv::decomposeHomographyMat(Hcv, K, Rs, ts, ns);
  CvSolutions out;
  for (std::size_t i = 0; i < Rs.size(); ++i) {
    Mat3 R;
    Vec3 t, n;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R(r, c) = Rs[i].at<double>(r, c);
      t(r) = ts[i].at<double>(r);
      n(r) = ns[i].at<double>(r);
    }
    if (!R.allFinite() || !t.allFinite() || !n.allFinite()) continue;  // see TranslationAlongNormal...
    out.R.push_back(R);
    out.t.push_back(t);
    out.n.push_back(n);
  }
  return out;
}

double openCvDistance(const CvSolutions& cv, const PlanarMotion& m) {
  double best = 1e300;
  for (std::size_t i = 0; i < cv.R.size(); ++i)
    best = std::min(best, std::max({maxAbs(m.cRd - cv.R[i]), maxAbs(m.ctd_over_d - cv.t[i]), maxAbs(m.n_d - cv.n[i])}));
  return best;
}

bool openCvHas(const CvSolutions& cv, const PlanarMotion& m, double tol) {
  for (std::size_t i = 0; i < cv.R.size(); ++i)
    if (sameMotion(m, cv.R[i], cv.t[i], cv.n[i], tol)) return true;
  return false;
}

/// Prior: the true normal tilted by a few degrees (the "previous estimate").
Vec3 perturbedPrior(Rng& rng, const Vec3& n) {
  return rotationFromThetaU(test::randomUnit(rng) * 0.05) * n;
}

TEST(Tsai, RecoversRandomGeneralPoses) {
  Rng rng(500);
  int selected_with_perturbed_prior = 0;
  for (int k = 0; k < 500; ++k) {
    const auto s = randomPlanarScene(rng, 5);
    const Mat3 H = homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d);
    const auto decomposed = decomposeHomographyTsai(H);
    ASSERT_TRUE(decomposed) << decomposed.message();
    const TsaiDecomposition& r = *decomposed;
    EXPECT_EQ(r.multiplicity, 1);
    EXPECT_EQ(r.count, 4);
    expectCandidatesExplain(r, H, 1e-10);
    bool truth_found = false;
    for (const PlanarMotion& c : r.candidates()) truth_found = truth_found || sameMotion(c, s.cRd, s.ctd / s.d, s.n_d, 1e-9);
    EXPECT_TRUE(truth_found) << "pose " << k;
    const auto m = selectMotion(r, s.m_d, s.n_d);
    ASSERT_TRUE(m) << k;
    EXPECT_TRUE(sameMotion(*m, s.cRd, s.ctd / s.d, s.n_d, 1e-9)) << "pose " << k;
    // A prior a few degrees off still selects the truth unless the other visible solution is
    // nearly as close (pose with sigma_2 ~ sigma_3): count, do not require.
    const auto m_perturbed = selectMotion(r, s.m_d, perturbedPrior(rng, s.n_d));
    ASSERT_TRUE(m_perturbed);
    selected_with_perturbed_prior += sameMotion(*m_perturbed, s.cRd, s.ctd / s.d, s.n_d, 1e-9);
    // The oracle: OpenCV's decomposition (Malis & Vargas) returns the same motions. Its
    // accuracy degrades near repeated singular values (about 1e-8 / gap), ours does not.
    const double gap = std::min(r.sigma(0) - r.sigma(1), r.sigma(1) - r.sigma(2));
    const double cv_tol = 1e-9 + 1e-10 / gap;
    const auto cv = openCvDecompose(H);
    EXPECT_TRUE(openCvHas(cv, *m, cv_tol)) << "pose " << k;
    for (const PlanarMotion& c : r.candidates()) EXPECT_TRUE(openCvHas(cv, c, cv_tol)) << "pose " << k;
  }
  EXPECT_GE(selected_with_perturbed_prior, 490);
}

TEST(Tsai, ExactFivePointHomographyGivesExactMotion) {
  // A6: with noise-free points the whole chain DLT -> Tsai is exact in double precision.
  Rng rng(6);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const auto s = randomPlanarScene(rng, 5);
    const auto fit = fitHomographyDlt(s.m_d, s.m_c);
    ASSERT_TRUE(fit);
    const auto m = selectMotion(decomposeHomographyTsai(fit->H).value(), s.m_d, s.n_d);
    ASSERT_TRUE(m);
    worst = std::max({worst, maxAbs(m->cRd - s.cRd), maxAbs(m->ctd_over_d - s.ctd / s.d), maxAbs(m->n_d - s.n_d)});
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Tsai, PureRotationIsMultiplicityThree) {
  Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    const Mat3 R = rotationFromThetaU(test::randomUnit(rng) * rng.uniform(0.0, 1.0));
    const Mat3 H = 1.7 * R;
    const auto decomposed = decomposeHomographyTsai(H);
    ASSERT_TRUE(decomposed) << decomposed.message();
    const TsaiDecomposition& r = *decomposed;
    EXPECT_EQ(r.multiplicity, 3);
    EXPECT_FALSE(r.normal_observable);
    EXPECT_EQ(r.count, 1);
    expectCandidatesExplain(r, H, 1e-12);
    const Vec3 prior = Vec3(0.1, -0.2, 1.0);
    const std::vector<Vec2> pts = {Vec2(0.1, 0.1), Vec2(-0.2, 0.3)};
    const auto m = selectMotion(r, pts, prior);
    ASSERT_TRUE(m);
    EXPECT_LT(maxAbs(m->cRd - R), 1e-12);
    EXPECT_EQ(m->ctd_over_d, Vec3::Zero());
    EXPECT_LT(maxAbs(m->n_d - prior.normalized()), 1e-15);
    const auto cv = openCvDecompose(R);
    bool found = false;
    for (const Mat3& Rcv : cv.R) found = found || maxAbs(Rcv - R) < 1e-10;
    EXPECT_TRUE(found);
  }
}

TEST(Tsai, DltOfAPureRotationIsMultiplicityThree) {
  // A vehicle on station (H = I up to DLT rounding) or turning in place: the gaps are rounding,
  // below rotation_tol, so the prior normal is kept instead of one made of noise.
  Rng rng(14);
  for (int k = 0; k < 50; ++k) {
    test::TwoViews s;
    s.n_d = test::randomNormal(rng, 0.5);
    s.d = 3.0;
    s.cRd = (k == 0) ? Mat3::Identity() : rotationFromThetaU(test::randomUnit(rng) * rng.uniform(0.0, 0.3));
    s.ctd.setZero();
    test::pointsOnPlane(s, rng, 5);
    ASSERT_TRUE(test::project(s));
    const auto fit = fitHomographyDlt(s.m_d, s.m_c);
    ASSERT_TRUE(fit);
    const auto decomposed = decomposeHomographyTsai(fit->H);
    ASSERT_TRUE(decomposed) << decomposed.message();
    const TsaiDecomposition& r = *decomposed;
    EXPECT_EQ(r.multiplicity, 3) << k << " sigma " << r.sigma.transpose();
    const auto m = selectMotion(r, s.m_d, s.n_d);
    ASSERT_TRUE(m);
    EXPECT_LT(maxAbs(m->cRd - s.cRd), 1e-9);
    EXPECT_EQ(m->n_d, s.n_d.normalized());
  }
}

TEST(Tsai, TranslationAlongNormalIsMultiplicityTwo) {
  Rng rng(8);
  int opencv_nan = 0;
  for (int k = 0; k < 100; ++k) {
    test::TwoViews s;
    s.n_d = test::randomNormal(rng, 0.8);
    s.d = rng.uniform(1.0, 3.0);
    s.cRd = Mat3::Identity();
    // H = I + tau n_d n_d^T has singular values {1 + tau, 1, 1}: k even (tau > 0) gives
    // sigma_1 > sigma_2 = sigma_3, k odd (tau < 0) sigma_1 = sigma_2 > sigma_3.
    const double tau = (k % 2 == 0 ? 1.0 : -1.0) * rng.uniform(0.05, 0.5);
    s.ctd = s.cRd * s.n_d * tau * s.d;
    test::pointsOnPlane(s, rng, 5);
    ASSERT_TRUE(test::project(s));
    const Mat3 H = homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d);
    const auto decomposed = decomposeHomographyTsai(H);
    ASSERT_TRUE(decomposed) << decomposed.message();
    const TsaiDecomposition& r = *decomposed;
    EXPECT_EQ(r.multiplicity, 2) << r.sigma.transpose();
    if (k % 2 == 0) {
      EXPECT_NEAR(r.sigma(1), r.sigma(2), 1e-12);
    } else {
      EXPECT_NEAR(r.sigma(0), r.sigma(1), 1e-12);
    }
    EXPECT_EQ(r.count, 2);
    expectCandidatesExplain(r, H, 1e-12);
    const auto m = selectMotion(r, s.m_d, Vec3::UnitZ());
    ASSERT_TRUE(m);
    EXPECT_TRUE(sameMotion(*m, s.cRd, s.ctd / s.d, s.n_d, 1e-10)) << k;
    // OpenCV 4.6 (Malis & Vargas) is the oracle where its solutions are finite; at exactly
    // repeated singular values it takes square roots of rounding errors and returns NaN.
    const auto cv = openCvDecompose(H);
    if (cv.R.empty()) {
      ++opencv_nan;
    } else {
      EXPECT_TRUE(openCvHas(cv, *m, 1e-7)) << k << " " << openCvDistance(cv, *m);
    }
  }
  std::cout << "OpenCV returned NaN for " << opencv_nan << " of 100 translations along the normal\n";
}

TEST(Tsai, RotationAndTranslationAlongCurrentNormalIsMultiplicityTwo) {
  // ctd parallel to n_c = cRd n_d makes H = cRd (I + tau n_d n_d^T): still two equal singular values.
  Rng rng(9);
  for (int k = 0; k < 100; ++k) {
    test::TwoViews s;
    s.n_d = test::randomNormal(rng, 0.6);
    s.d = 2.0;
    s.cRd = rotationFromThetaU(test::randomUnit(rng) * 0.3);
    s.ctd = s.cRd * s.n_d * ((k % 2 == 0 ? 1.0 : -1.0) * 0.3 * s.d);
    test::pointsOnPlane(s, rng, 5);
    if (!test::project(s)) continue;
    const Mat3 H = homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d);
    const auto decomposed = decomposeHomographyTsai(H);
    ASSERT_TRUE(decomposed) << decomposed.message();
    const TsaiDecomposition& r = *decomposed;
    EXPECT_EQ(r.multiplicity, 2);
    const auto m = selectMotion(r, s.m_d, s.n_d);
    ASSERT_TRUE(m);
    EXPECT_TRUE(sameMotion(*m, s.cRd, s.ctd / s.d, s.n_d, 1e-10)) << k;
    const auto cv = openCvDecompose(H);
    if (!cv.R.empty()) {
      EXPECT_LT(openCvDistance(cv, *m), 1e-7) << k;
    }
  }
}

TEST(Tsai, NearlyRepeatedSingularValuesStayAccurate) {
  // Translation nearly along the normal: the gap sigma_2 - sigma_3 shrinks as off^2. Either
  // branch must stay accurate on both sides of multiplicity_tol.
  Rng rng(10);
  for (const double off : {1e-3, 1e-5, 1e-6, 1e-7, 1e-9}) {
    test::TwoViews s;
    s.n_d = Vec3::UnitZ();
    s.d = 2.0;
    s.cRd = Mat3::Identity();
    s.ctd = Vec3(off, 0.0, 0.4);
    test::pointsOnPlane(s, rng, 5);
    ASSERT_TRUE(test::project(s));
    const Mat3 H = homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d);
    const auto decomposed = decomposeHomographyTsai(H);
    ASSERT_TRUE(decomposed) << decomposed.message();
    const TsaiDecomposition& r = *decomposed;
    expectCandidatesExplain(r, H, 1e-9);
    const auto m = selectMotion(r, s.m_d, s.n_d);
    ASSERT_TRUE(m);
    EXPECT_TRUE(sameMotion(*m, s.cRd, s.ctd / s.d, s.n_d, 1e-6)) << off << " mult " << r.multiplicity << " sigma " << r.sigma.transpose()
      << " errs " << maxAbs(m->cRd - s.cRd) << " " << maxAbs(m->ctd_over_d - s.ctd / s.d) << " " << maxAbs(m->n_d - s.n_d);
  }
}

TEST(Tsai, SelectionKeepsOnlyVisibleCandidates) {
  Rng rng(12);
  for (int k = 0; k < 100; ++k) {
    const auto s = randomPlanarScene(rng, 5);
    const Mat3 H = homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d);
    const auto decomposed = decomposeHomographyTsai(H);
    ASSERT_TRUE(decomposed) << decomposed.message();
    const TsaiDecomposition& r = *decomposed;
    int visible = 0;
    for (const PlanarMotion& m : r.candidates()) {
      bool all = true;
      for (const Vec2& p : s.m_d) all = all && m.n_d.dot(p.homogeneous()) > 0.0;
      visible += all;
    }
    EXPECT_GE(visible, 1);
    EXPECT_LE(visible, 2);  // each pair (n, -n) has at most one in front
    // The selected motion is the visible candidate nearest the prior, whichever prior is given.
    const auto m = selectMotion(r, s.m_d, -s.n_d + Vec3(0, 0, 2.5));
    ASSERT_TRUE(m);
    for (const Vec2& p : s.m_d) EXPECT_GT(m->n_d.dot(p.homogeneous()), 0.0);
  }
}

TEST(Tsai, NegatedHomographyHasNoVisibleSolution) {
  Rng rng(13);
  const auto s = randomPlanarScene(rng, 5);
  const Mat3 H = -homographyFromMotion(s.cRd, s.ctd / s.d, s.n_d);
  const auto decomposed = decomposeHomographyTsai(H);
  ASSERT_TRUE(decomposed) << decomposed.message();
  const TsaiDecomposition& r = *decomposed;
  expectCandidatesExplain(r, H, 1e-10);
  EXPECT_FALSE(selectMotion(r, s.m_d, s.n_d));
}

TEST(Tsai, SingularOrNonFiniteHomographyFails) {
  Mat3 H = Mat3::Identity();
  H(2, 2) = 0.0;
  auto r = decomposeHomographyTsai(H);
  EXPECT_FALSE(r);
  EXPECT_EQ(r.failure(), core::Failure::SingularMatrix);
  EXPECT_FALSE(selectMotion(TsaiDecomposition{}, {}, Vec3::UnitZ()));  // no candidates
  H(2, 2) = std::numeric_limits<double>::quiet_NaN();
  r = decomposeHomographyTsai(H);
  EXPECT_EQ(r.failure(), core::Failure::NonFiniteInput);
  EXPECT_EQ(decomposeHomographyTsai(Mat3::Zero()).failure(), core::Failure::SingularMatrix);
  // A reflection through the centre
  EXPECT_EQ(decomposeHomographyTsai(-Mat3::Identity()).failure(), core::Failure::NoValidSolution);
}

TEST(Tsai, OptionsValidate) {
  EXPECT_FALSE(TsaiOptions{}.validate());
  EXPECT_TRUE(TsaiOptions{.multiplicity_tol = -1.0}.validate());
  EXPECT_TRUE((TsaiOptions{.multiplicity_tol = 1e-6, .rotation_tol = 1e-8}.validate()));
}

}  // namespace
}  // namespace seahold::geometry
