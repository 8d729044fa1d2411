#pragma once
// Thruster mapping with saturation (fig. 6.1, SPEC A1).
//
// The controller's demand is nu_r = [u v w r] (surge, sway, heave, yaw; normalised thrust, as in
// (6.26) and (7.6) the PID output is used directly as the demand). It maps to the ANGUS inputs
// U = [port, starboard, gamma, alpha]:
//   port = sat(nu_r1 + nu_r4),  starboard = sat(nu_r1 - nu_r4),
//   gamma = sat(nu_r2),         alpha = sat(nu_r3),          sat(x) = clamp(x, -1, 1).
// Forward thrust is (port + starboard)/2 (fig. 6.23) and port > starboard gives a positive
// (clockwise seen from above, NED) yaw moment, since E(6,1) = +100 and E(6,2) = -100 (app. A).
#include "seahold/core/types.hpp"

namespace seahold::vehicle {

struct ThrusterOptions {
  /// Clip each input to [-1, 1]. Off: the mapping is linear and unbounded (SPEC A5 studies
  /// the chapter 7 case with and without saturation).
  bool saturate = true;
};

struct ThrusterCommand {
  Vec4 U = Vec4::Zero();           ///< [port, starboard, gamma, alpha]
  bool saturated = false;          ///< at least one input was clipped
  bool non_finite_demand = false;  ///< a demand component was NaN or infinite; it was taken as 0
};

/// Maps the demand [u v w r] to U = [port, starboard, gamma, alpha] (SPEC A1). A non-finite
/// demand component is replaced by 0 (no thrust on that channel) and reported.
ThrusterCommand thrusterMapping(const Vec4& nu_r_demand, const ThrusterOptions& options = {});

}  // namespace seahold::vehicle
