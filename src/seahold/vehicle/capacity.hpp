#pragma once
// Static station-keeping capacity (SPEC A15): the strongest steady current a vehicle can hold
// station against with its inputs within [-1, 1].
//
// Holding station at heading psi in a current Vc_W means nu = 0 and nu_dot = 0. Roll and pitch
// are not actuated on ANGUS: they settle where the restoring moment balances the drag and
// thrust moments. The unknowns x = [phi, theta, port, starboard, gamma, alpha] solve
//   model.nuDot([0 0 0 phi theta psi], 0, Vc_W, U) = 0,
// six equations in six unknowns for the six-d.o.f. model (the surge/sway model leaves phi,
// theta, alpha and port - starboard free; the solver takes the minimum-norm solution).
// For ANGUS 003 on one axis at a time this reduces to, e.g. in X with full forward thrust,
// 350 u(u + 0.6) = 250 + 250 + 100 + 100 = 700 N, u = 1.15 m/s; in Y 680 v(v + 0.6) = 250 N,
// v = 0.38 m/s; in Z against an upward current 1300 w(w + 0.4) = 400 + 50 - 4 N, w = 0.42 m/s.
// The full solve adds the couplings (pitch from B(5,1) and E(5,1..2), the yaw moment from
// B(6,2) that the back thrusters must cancel), which change these by a few per cent.
#include <array>
#include <optional>

#include "seahold/vehicle/vehicle_model.hpp"

namespace seahold::vehicle {

struct HoldOptions {
  double tolerance = 1e-10;  ///< on max |nu_dot| (m/s^2, rad/s^2) at the solution
  int max_iterations = 60;   ///< Gauss-Newton iterations
};

/// A station-keeping equilibrium: attitude and the inputs that hold nu = 0.
struct HoldEquilibrium {
  double phi = 0.0, theta = 0.0;  ///< rad
  Vec4 U = Vec4::Zero();          ///< [port, starboard, gamma, alpha], not clipped
  double residual = 0.0;          ///< max |nu_dot| at the solution
  int iterations = 0;
};

/// Solves for the equilibrium in the current Vc_W (W frame, m/s) at heading psi (rad) by
/// Gauss-Newton with central finite differences and minimum-norm steps. Empty when it does not
/// converge (e.g. a current so strong that the attitude would pass +-90 degrees).
std::optional<HoldEquilibrium> holdEquilibrium(const VehicleModel& model, const Vec3& Vc_W,
                                               double psi = 0.0, const HoldOptions& options = {});

struct CapacityOptions {
  double max_speed = 5.0;     ///< m/s: the search stops here
  double resolution = 1e-6;   ///< m/s: bisection width
  double input_limit = 1.0;   ///< |U_i| allowed
  HoldOptions hold;
};

/// The limit along one direction of one axis.
struct AxisCapacity {
  double speed = 0.0;     ///< largest current speed (m/s) held with every |U_i| <= input_limit
  bool limited = false;   ///< false: held up to CapacityOptions::max_speed (axis not opposed)
  int limiting_input = -1;  ///< index into U of the input that reaches the limit, -1 if none
  HoldEquilibrium at_limit;  ///< the equilibrium at that speed
};

/// negative[i]: current Vc_W = -s e_i (the thesis's currents are negative: X_c < 0 needs forward
/// thrust); positive[i]: Vc_W = +s e_i. Axes X, Y, Z of W at heading psi = 0.
struct CurrentCapacity {
  std::array<AxisCapacity, 3> negative, positive;
};

CurrentCapacity currentCapacity(const VehicleModel& model, const CapacityOptions& options = {});

}  // namespace seahold::vehicle
