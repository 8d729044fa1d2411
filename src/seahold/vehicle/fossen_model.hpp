#pragma once
// The standard six-d.o.f. model of a marine craft in a current (Fossen 2011, "Handbook of
// Marine Craft Hydrodynamics and Motion Control", ch. 6-8), model kind `fossen`:
//
//   M_RB nu_dot + C_RB(nu) nu + M_A nu_r_dot + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau
//
//   nu_r = nu - [v_c; 0], v_c = J1^T Vc_W the current in the body frame (2.28); for a current
//          constant in W, v_c_dot = -omega x v_c, so nu_r_dot = nu_dot - [-omega x v_c; 0];
//   M_RB = [m I, -m S(r_G); m S(r_G), I_o] (Fossen 3.44), I_o the inertia about the origin;
//   M_A  the added mass (positive entries: M_A = -[X_udot ...]); M = M_RB + M_A symmetric
//        positive definite;
//   C(nu) nu for a symmetric M = [M11 M12; M21 M22] (Fossen theorem 3.2):
//        a = M11 nu1 + M12 nu2, b = M21 nu1 + M22 nu2,  C(nu) nu = [nu2 x a; nu1 x a + nu2 x b],
//        applied to M_RB with nu and to M_A with nu_r;
//   D(nu_r) nu_r = D_lin nu_r + D_quad |nu_r| nu_r, D_lin, D_quad diagonal, >= 0;
//   g(eta) (Fossen 4.6) from the weight W, the buoyancy B and the centres r_G, r_B:
//     [ (W-B) s(th); -(W-B) c(th) s(ph); -(W-B) c(th) c(ph);
//       -(y_G W - y_B B) c(th) c(ph) + (z_G W - z_B B) c(th) s(ph);
//        (z_G W - z_B B) s(th) + (x_G W - x_B B) c(th) c(ph);
//       -(x_G W - x_B B) c(th) s(ph) - (y_G W - y_B B) s(th) ];
//   tau = T f(U) from the thruster set (thruster_set.hpp), each command saturated at the ends
//         of its thrust curve.
// Units: SI (kg, kg m^2, N s/m, N s^2/m^2, N, m); thruster commands in their curves' units.
#include <optional>
#include <string>

#include "seahold/vehicle/thruster_set.hpp"
#include "seahold/vehicle/vehicle_model.hpp"

namespace seahold::vehicle {

struct FossenParams {
  double mass_kg = 0.0;
  Mat3 inertia_kgm2 = Mat3::Zero();  ///< I_o about the body origin
  Vec3 r_G_m = Vec3::Zero();
  Vec3 r_B_m = Vec3::Zero();
  Mat6 added_mass = Mat6::Zero();    ///< M_A
  Vec6 linear_damping = Vec6::Zero();     ///< diag D_lin
  Vec6 quadratic_damping = Vec6::Zero();  ///< diag D_quad
  double W = 0.0;  ///< weight, N
  double B = 0.0;  ///< buoyancy, N
  ThrusterSet thrusters;

  /// M_RB (Fossen 3.44).
  Mat6 rigidBodyMass() const;
  /// M_RB + M_A.
  Mat6 massMatrix() const { return rigidBodyMass() + added_mass; }

  /// Finite entries; mass > 0, W > 0, B > 0; damping >= 0; M_A and I_o symmetric; M positive
  /// definite; the thruster set valid (thruster_set.hpp). The first problem found.
  std::optional<ParameterProblem> validate() const;
};

/// C(nu) nu for a symmetric 6x6 M (Fossen theorem 3.2).
Vec6 coriolisTimesVelocity(const Mat6& M, const Vec6& nu);

/// g(eta) of Fossen (4.6).
Vec6 fossenRestoring(const Vec6& eta, double W, double B, const Vec3& r_G, const Vec3& r_B);

class FossenModel final : public VehicleModel {
 public:
  /// Precondition: params.validate() is empty (checked).
  explicit FossenModel(FossenParams params, std::string name = "fossen");

  Vec6 nuDot(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W, const ThrusterVector& U) const override;
  /// nu_dot under a given body wrench tau (N, N m) instead of thruster commands.
  Vec6 nuDotForWrench(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W, const Vec6& tau) const;
  const std::vector<std::string>& thrusterNames() const override { return names_; }
  std::string name() const override { return name_; }
  std::string kind() const override { return "fossen"; }
  Eigen::VectorXd commandTimeConstants() const override;

  const FossenParams& params() const { return params_; }
  const AllocationMatrix& allocationMatrix() const { return T_; }

 private:
  FossenParams params_;
  std::string name_;
  std::vector<std::string> names_;
  AllocationMatrix T_;
  Mat6 M_RB_, M_inv_;
};

}  // namespace seahold::vehicle
