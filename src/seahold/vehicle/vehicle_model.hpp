#pragma once
// The vehicle-model interface shared by the simulator, the rig emulation and the analyses.
//
// A model gives the body acceleration nu_dot for a state (eta, nu), a sea current Vc_W given in
// the Earth frame (m/s) and the thruster vector U, one command per thruster in the order of
// thrusterNames(): for ANGUS 003 U = [port, starboard, gamma, alpha] (back thrusters, lateral
// thruster, vertical thrusters; each nominally in [-1, 1], see thrusters.hpp); for a `fossen`
// vehicle the commands of its file's thrusters, each in its thrust curve's unit. The kinematics eta_dot = J(eta) nu (2.1) are common to every model and live
// in the propagator. Models are immutable once built, so one instance can be shared by threads.
#include <string>
#include <vector>

#include "seahold/core/types.hpp"

namespace seahold::vehicle {

/// The thruster vector: one command per thruster of the vehicle (its size is the vehicle's).
using ThrusterVector = Eigen::VectorXd;

/// Pose and velocity of a vehicle: eta = [x y z phi theta psi] in W (NED, m, rad),
/// nu = [u v w p q r] in the body frame (m/s, rad/s).
struct VehicleState {
  Vec6 eta = Vec6::Zero();
  Vec6 nu = Vec6::Zero();
};

/// What is wrong with a parameter set: the parameter's name (as in the vehicle file), the
/// offending value and what was expected.
struct ParameterProblem {
  std::string key;
  std::string value;
  std::string expected;
  std::string message() const { return key + " = " + value + ": expected " + expected; }
};

class VehicleModel {
 public:
  virtual ~VehicleModel() = default;

  /// Body acceleration nu_dot (m/s^2, rad/s^2). Precondition: U.size() == thrusterNames().size()
  /// (checked). The ANGUS kinds do not clip U: saturation is the thruster mapping's job, so runs
  /// without saturation are possible; a `fossen` vehicle saturates at its thrust curves' ends.
  virtual Vec6 nuDot(const Vec6& eta, const Vec6& nu, const Vec3& Vc_W, const ThrusterVector& U) const = 0;

  /// The thrusters' names, in the order of U.
  virtual const std::vector<std::string>& thrusterNames() const = 0;

  /// The vehicle's name, e.g. "ANGUS 003".
  virtual std::string name() const = 0;

  /// The model kind as written in vehicle files: "six_dof", "surge_sway" or "fossen".
  virtual std::string kind() const = 0;

  /// Per thruster, the first-order lag of its command in s (thruster_set.hpp), in the order of
  /// U; empty when no thruster lags (the ANGUS kinds: the thesis's thrusters act at once).
  virtual Eigen::VectorXd commandTimeConstants() const { return {}; }
};

/// ANGUS 003's thruster names, the order of its U: port, starboard, gamma, alpha.
const std::vector<std::string>& angusThrusterNames();

}  // namespace seahold::vehicle
