#pragma once
// A vehicle's thrusters as data (Fossen 2011, sec. 11.2): thruster i sits at r_i in the body
// frame and pushes along the unit vector d_i with the thrust f_i = curve_i(command_i), so the
// body wrench is
//   tau = T f,   T = [ d_1 ... d_N ; r_1 x d_1 ... r_N x d_N ]   (6 x N)
// T is computed from the positions and directions, never typed in. Saturation is each
// curve's command range, so thrust i lies in [curve_i.minThrust(), curve_i.maxThrust()].
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "seahold/vehicle/thrust_curve.hpp"

namespace seahold::vehicle {

using AllocationMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct Thruster {
  std::string name;
  Vec3 position_m = Vec3::Zero();  ///< r_i, body frame
  Vec3 direction = Vec3::UnitX();  ///< d_i, unit, body frame (the direction of positive thrust)
  ThrustCurve curve;
  /// First-order lag of the command (the motor's speed response), s: the command acting
  /// approaches the one given as dU/dt = (U_given - U) / time_constant_s. 0: none.
  double time_constant_s = 0.0;
};

/// The d.o.f. names in the order of tau = [X Y Z K M N]: surge sway heave roll pitch yaw.
const std::vector<std::string>& dofNames();

struct ThrusterSet {
  std::vector<Thruster> thrusters;
  /// D.o.f. (indices into dofNames()) that the thrusters are declared unable to produce.
  std::vector<int> underactuated;

  int size() const { return static_cast<int>(thrusters.size()); }
  AllocationMatrix allocationMatrix() const;
  /// f_i = curve_i(U_i), N. Precondition: U.size() == size() (checked).
  Eigen::VectorXd thrusts(const Eigen::VectorXd& U) const;
  /// tau = T thrusts(U).
  Vec6 wrench(const Eigen::VectorXd& U) const;

  /// At least one thruster; unique non-empty names; finite positions; directions of
  /// non-zero length (normalised by the reader, not here); valid curves; the actuated d.o.f.
  /// (those not listed in underactuated) reachable: the rows of T for them have full rank,
  /// and a listed d.o.f. is a valid index. Keys as in the vehicle file (thrusters[i].direction, ...).
  std::optional<ParameterProblem> validate() const;
};

}  // namespace seahold::vehicle
