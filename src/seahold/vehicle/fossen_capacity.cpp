#include "seahold/vehicle/fossen_capacity.hpp"

#include <cmath>

#include "seahold/core/error.hpp"
#include "seahold/vehicle/thrust_allocator.hpp"

namespace seahold::vehicle {

core::Result<std::vector<AxisCurrentCapacity>> fossenCurrentCapacity(const FossenParams& P) {
  auto allocator = thrustAllocator(P.thrusters);
  if (!allocator) return core::fail(allocator.failure(), std::string(allocator.message()));
  const Vec6 hover = fossenRestoring(Vec6::Zero(), P.W, P.B, P.r_G_m, P.r_B_m);
  const auto holds = [&](const Vec6& tau) {
    const auto a = allocator->allocate(tau);
    return a && a->mode != allocation::AllocationMode::Scaled && a->mode != allocation::AllocationMode::Prioritised;
  };
  if (!holds(hover)) return core::fail(core::Failure::DegenerateConfiguration, "the thrusters cannot hover the vehicle");
  std::vector<AxisCurrentCapacity> out;
  for (int dof = 0; dof < 3; ++dof) {
    for (double sign : {1.0, -1.0}) {
      // A current along sign e drags the vehicle along it: the thrusters push along -sign e.
      Vec6 e = Vec6::Zero();
      e[dof] = -sign;
      const auto reach = allocator->maxAlong(e);
      double lo = 0.0, hi = (reach ? *reach : 0.0) + hover.norm() + 1.0;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (holds(mid * e + hover) ? lo : hi) = mid;
      }
      const double Dl = P.linear_damping[dof], Dq = P.quadratic_damping[dof];
      const double v = Dq > 0.0 ? (-Dl + std::sqrt(Dl * Dl + 4.0 * Dq * lo)) / (2.0 * Dq) : (Dl > 0.0 ? lo / Dl : INFINITY);
      out.push_back({dof, sign, lo, v});
    }
  }
  return out;
}

double munkDivergenceSpeed(const FossenParams& P, int dof, double k_extra) {
  SEAHOLD_CHECK(dof == 3 || dof == 4, "munkDivergenceSpeed: dof is 3 (roll) or 4 (pitch)");
  const double stiffness = P.r_G_m.z() * P.W - P.r_B_m.z() * P.B + k_extra;
  const double munk = P.added_mass(2, 2) - P.added_mass(dof == 4 ? 0 : 1, dof == 4 ? 0 : 1);
  if (stiffness <= 0.0) return 0.0;
  return munk > 0.0 ? std::sqrt(stiffness / munk) : INFINITY;
}

}  // namespace seahold::vehicle
