#pragma once
// The thruster commands of a `fossen` vehicle for a body wrench (DemandKind::BodyWrench):
//   tau (N, N m) -> forces f = allocation::Allocator::allocate(tau) within each thruster's
//   thrust range [curve_i.minThrust(), curve_i.maxThrust()] (allocation/allocator.hpp: the
//   weighted least-norm forces, and under saturation the largest s tau of the same direction)
//   -> commands U_i = curve_i.commandFor(f_i), the inverse of the thrust curve (thrust_curve.hpp).
// The d.o.f. that the vehicle file lists as underactuated are not allocated.
#include "seahold/allocation/allocator.hpp"
#include "seahold/vehicle/fossen_model.hpp"
#include "seahold/vehicle/thruster_allocator.hpp"

namespace seahold::vehicle {

class WrenchAllocator final : public ThrusterAllocator {
 public:
  /// Fails when the thrusters cannot produce an actuated d.o.f. (a FossenModel's thruster set is
  /// validated for that already, so a model's allocator is always created).
  static core::Result<WrenchAllocator> create(const ThrusterSet& thrusters);

  DemandKind input() const override { return DemandKind::BodyWrench; }
  /// A non-finite component of tau is taken as 0 (non_finite_demand); saturated when the forces
  /// of the pseudo-inverse left the thrust ranges (redistributed or scaled).
  AllocatedCommand commandWrench(const Vec6& tau) const override;
  /// Some command at an end of its curve's command range.
  bool atLimit(const ThrusterVector& U) const override;

  const allocation::Allocator& allocator() const { return allocator_; }

 private:
  WrenchAllocator(ThrusterSet thrusters, allocation::Allocator allocator)
      : thrusters_(std::move(thrusters)), allocator_(std::move(allocator)) {}
  ThrusterSet thrusters_;
  allocation::Allocator allocator_;
};

}  // namespace seahold::vehicle
