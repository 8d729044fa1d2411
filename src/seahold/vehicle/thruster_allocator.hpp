#pragma once
// The vehicle's mapping from a control law's demand to its thruster commands (fig. 6.1): the
// loop asks the allocator of its vehicle, never a particular mapping. A law hands the loop one
// of two demands (DemandKind), and each allocator takes one:
//  - ANGUS 003's A1 mapping (thrusters.hpp) takes the normalised [u v w r] of the thesis's laws;
//  - a `fossen` vehicle's allocator (wrench_allocator.hpp) takes a body wrench in N and N m.
#include <memory>

#include "seahold/vehicle/thrusters.hpp"
#include "seahold/vehicle/vehicle_model.hpp"

namespace seahold::vehicle {

/// What a control law's demand is.
enum class DemandKind {
  Uvwr,        ///< [u v w r], each nominally in [-1, 1] (A1; ControlOutput::demand)
  BodyWrench,  ///< tau = [X Y Z K M N] in the body frame, N and N m (ControlOutput::wrench)
};

/// "[u v w r]" or "body wrench", for messages.
const char* toString(DemandKind kind);

struct AllocatedCommand {
  ThrusterVector U;                ///< one command per thruster, in the model's thrusterNames() order
  bool saturated = false;          ///< at least one command was clipped
  bool non_finite_demand = false;  ///< a demand component was NaN or infinite; it was taken as 0
};

class ThrusterAllocator {
 public:
  virtual ~ThrusterAllocator() = default;
  /// The demand this allocator takes.
  virtual DemandKind input() const = 0;
  /// Commands for the law's demand [u v w r] (ControlOutput::demand). Precondition: input() is
  /// Uvwr (checked).
  virtual AllocatedCommand command(const Vec4& demand) const;
  /// Commands for a body wrench, N and N m (ControlOutput::wrench). Precondition: input() is
  /// BodyWrench (checked).
  virtual AllocatedCommand commandWrench(const Vec6& tau) const;
  /// Whether a command saturates the thrusters (the loop's saturated fraction).
  virtual bool atLimit(const ThrusterVector& U) const = 0;
};

/// ANGUS 003's A1 mapping: port = sat(u + r), starboard = sat(u - r), gamma = sat(v), alpha = sat(w).
class AngusA1Allocator final : public ThrusterAllocator {
 public:
  explicit AngusA1Allocator(ThrusterOptions options) : options_(options) {}
  DemandKind input() const override { return DemandKind::Uvwr; }
  AllocatedCommand command(const Vec4& demand) const override;
  bool atLimit(const ThrusterVector& U) const override { return U.cwiseAbs().maxCoeff() >= 1.0; }

 private:
  ThrusterOptions options_;
};

/// The allocator of a model: A1 for the ANGUS kinds (six_dof, surge_sway); the wrench allocator
/// of wrench_allocator.hpp for a `fossen` model (options unused: its thrusters always saturate
/// at the ends of their curves); null for a kind that has none.
std::unique_ptr<ThrusterAllocator> makeAllocator(const VehicleModel& model, const ThrusterOptions& options);

}  // namespace seahold::vehicle
