#include "seahold/vehicle/fossen_model.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "seahold/core/error.hpp"
#include "seahold/vehicle/kinematics.hpp"
#include "seahold/vehicle/parameter_checks.hpp"

namespace seahold::vehicle {

namespace {

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0;
  return S;
}

}  // namespace

Mat6 FossenParams::rigidBodyMass() const {
  Mat6 M = Mat6::Zero();  // Fossen (3.44)
  M.topLeftCorner<3, 3>() = mass_kg * Mat3::Identity();
  M.topRightCorner<3, 3>() = -mass_kg * skew(r_G_m);
  M.bottomLeftCorner<3, 3>() = mass_kg * skew(r_G_m);
  M.bottomRightCorner<3, 3>() = inertia_kgm2;
  return M;
}

std::optional<ParameterProblem> FossenParams::validate() const {
  if (!std::isfinite(mass_kg) || !(mass_kg > 0.0)) return ParameterProblem{"mass_kg", numberText(mass_kg), "a positive mass in kg"};
  if (auto p = firstNonFinite("inertia_kgm2", inertia_kgm2)) return p;
  if (auto p = firstNonFinite("r_G_m", r_G_m)) return p;
  if (auto p = firstNonFinite("r_B_m", r_B_m)) return p;
  if (auto p = firstNonFinite("added_mass", added_mass)) return p;
  if (auto p = firstNonFinite("linear_damping", linear_damping)) return p;
  if (auto p = firstNonFinite("quadratic_damping", quadratic_damping)) return p;
  for (int i = 0; i < 6; ++i) {
    if (linear_damping[i] < 0.0)
      return ParameterProblem{"linear_damping[" + std::to_string(i) + "]", numberText(linear_damping[i]), "a damping >= 0"};
    if (quadratic_damping[i] < 0.0)
      return ParameterProblem{"quadratic_damping[" + std::to_string(i) + "]", numberText(quadratic_damping[i]), "a damping >= 0"};
  }
  if (!inertia_kgm2.isApprox(inertia_kgm2.transpose(), 1e-12))
    return ParameterProblem{"inertia_kgm2", "an unsymmetric matrix", "a symmetric inertia tensor"};
  if (!added_mass.isApprox(added_mass.transpose(), 1e-12))
    return ParameterProblem{"added_mass", "an unsymmetric matrix", "a symmetric added-mass matrix (Fossen 6.2)"};
  const Mat6 M = massMatrix();
  const Eigen::LLT<Mat6> llt(M);
  const double min_eig = Eigen::SelfAdjointEigenSolver<Mat6>(M, Eigen::EigenvaluesOnly).eigenvalues()[0];
  if (llt.info() != Eigen::Success || !(min_eig > 1e-9))
    return ParameterProblem{"added_mass", "M = M_RB + M_A with smallest eigenvalue " + numberText(min_eig),
                            "a positive definite mass matrix (check mass_kg, inertia_kgm2, added_mass)"};
  if (!std::isfinite(W) || !(W > 0.0)) return ParameterProblem{"W", numberText(W), "a positive weight in N"};
  if (!std::isfinite(B) || !(B > 0.0)) return ParameterProblem{"B", numberText(B), "a positive buoyancy in N"};
  return thrusters.validate();
}

Vec6 coriolisTimesVelocity(const Mat6& M, const Vec6& nu) {
  const Vec3 nu1 = nu.head<3>(), nu2 = nu.tail<3>();
  const Vec3 a = M.topLeftCorner<3, 3>() * nu1 + M.topRightCorner<3, 3>() * nu2;
  const Vec3 b = M.bottomLeftCorner<3, 3>() * nu1 + M.bottomRightCorner<3, 3>() * nu2;
  Vec6 c;  // Fossen theorem 3.2: C(nu) = [0, -S(a); -S(a), -S(b)]
  c.head<3>() = nu2.cross(a);
  c.tail<3>() = nu1.cross(a) + nu2.cross(b);
  return c;
}

Vec6 fossenRestoring(const Vec6& eta, double W, double B, const Vec3& rG, const Vec3& rB) {
  const EulerTrig t(eta.tail<3>());
  const double xw = rG[0] * W - rB[0] * B, yw = rG[1] * W - rB[1] * B, zw = rG[2] * W - rB[2] * B;
  Vec6 g;  // Fossen (4.6)
  g << (W - B) * t.sth, -(W - B) * t.cth * t.sphi, -(W - B) * t.cth * t.cphi,
      -yw * t.cth * t.cphi + zw * t.cth * t.sphi, zw * t.sth + xw * t.cth * t.cphi,
      -xw * t.cth * t.sphi - yw * t.sth;
  return g;
}

FossenModel::FossenModel(FossenParams params, std::string name) : params_(std::move(params)), name_(std::move(name)) {
  const auto problem = params_.validate();
  SEAHOLD_CHECK(!problem, problem ? problem->message() : std::string());
  for (const Thruster& t : params_.thrusters.thrusters) names_.push_back(t.name);
  T_ = params_.thrusters.allocationMatrix();
  M_RB_ = params_.rigidBodyMass();
  M_inv_ = Eigen::LLT<Mat6>(params_.massMatrix()).solve(Mat6::Identity());
}

Vec6 FossenModel::nuDotForWrench(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W, const Vec6& tau) const {
  const FossenParams& P = params_;
  const Vec3 v_c = bodyCurrent(eta, Vc_W);  // (2.28)
  Vec6 nu_r = nu;
  nu_r.head<3>() -= v_c;
  Vec6 nu_c_dot = Vec6::Zero();  // the body-frame current turns with the body: -omega x v_c
  nu_c_dot.head<3>() = -nu.tail<3>().cross(v_c);
  const Vec6 damping = P.linear_damping.cwiseProduct(nu_r) +
                       P.quadratic_damping.cwiseProduct(nu_r.cwiseAbs().cwiseProduct(nu_r));
  const Vec6 rhs = tau - coriolisTimesVelocity(M_RB_, nu) - coriolisTimesVelocity(P.added_mass, nu_r) - damping -
                   fossenRestoring(eta, P.W, P.B, P.r_G_m, P.r_B_m) + P.added_mass * nu_c_dot;
  return M_inv_ * rhs;
}

Vec6 FossenModel::nuDot(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W, const ThrusterVector& U) const {
  SEAHOLD_CHECK(U.size() == static_cast<Eigen::Index>(names_.size()), "FossenModel: one command per thruster");
  return nuDotForWrench(eta, nu, Vc_W, T_ * params_.thrusters.thrusts(U));
}

Eigen::VectorXd FossenModel::commandTimeConstants() const {
  const auto& th = params_.thrusters.thrusters;
  Eigen::VectorXd tau(static_cast<Eigen::Index>(th.size()));
  for (std::size_t i = 0; i < th.size(); ++i) tau(static_cast<Eigen::Index>(i)) = th[i].time_constant_s;
  if (!(tau.array() > 0.0).any()) return {};
  return tau;
}

}  // namespace seahold::vehicle
