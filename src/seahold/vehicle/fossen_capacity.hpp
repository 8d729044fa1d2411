#pragma once
// Static current capacity of a `fossen` vehicle, one body axis at a time: the largest current
// speed v along (or against) the axis that the thrusters hold the vehicle still in, level and at
// rest. Then nu = 0, nu_r = -v e (e the axis), the Coriolis terms vanish for a diagonal added
// mass, and the thrusters must give
//   tau = d(v) e + g(0),   d(v) = D_lin,e v + D_quad,e v^2 (the drag of the flow v),
//   g(0) = [0 0 -(W - B) 0 0 0] (the hover, Fossen 4.6 at eta = 0),
// within their limits. The largest such tau along e is found by bisection on the allocation
// module's attainability (allocation/allocator.hpp), and v from d(v) = that force.
#include <vector>

#include "seahold/core/result.hpp"
#include "seahold/vehicle/fossen_model.hpp"

namespace seahold::vehicle {

struct AxisCurrentCapacity {
  int dof = 0;             ///< 0 surge, 1 sway, 2 heave
  double sign = 1.0;       ///< +1: the current flows along +e (pushing the vehicle along it), -1: against
  double max_force_N = 0;  ///< the most force the thrusters give against it, with the hover held
  double speed_mps = 0;    ///< the largest current speed held
};

/// Surge, sway and heave, both signs (6 rows). Fails when the thrusters cannot hover.
core::Result<std::vector<AxisCurrentCapacity>> fossenCurrentCapacity(const FossenParams& params);

/// The relative flow speed above which a level vehicle diverges in pitch (flow along x, dof 4)
/// or in roll (flow along y, dof 3). Linearised about level at rest in a flow U, the added-mass
/// Coriolis (Munk) moment (m_A,33 - m_A,ii) u_r w_r (Fossen 2011, 6.5; ii = 11 for pitch, 22 for
/// roll) turns the vehicle broadside to the flow against the hydrostatic stiffness
/// z_G W - z_B B (4.6) and any attitude stiffness k_extra (N m/rad) a controller adds:
///   k(U) = z_G W - z_B B + k_extra - (m_A,33 - m_A,ii) U^2,  U_div = sqrt((z_G W - z_B B + k_extra) / (m_A,33 - m_A,ii)).
/// Infinity when the heave added mass is not the larger (no divergence), 0 when the vehicle is
/// unstable at rest. Precondition (checked): dof is 3 or 4.
double munkDivergenceSpeed(const FossenParams& params, int dof, double k_extra = 0.0);

}  // namespace seahold::vehicle
