#pragma once
// The control-law interface of the loop and its registry, keyed by the scenario's
// control.scheme name. Each law declares what it needs from the loop (LawNeeds): the loop runs
// the estimator only as far as the law needs and has no law-specific branch. Adding a law is
// one file (a class implementing ControlLaw and a registerXxx function) plus one line in
// law_registry.cpp.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "seahold/core/result.hpp"
#include "seahold/core/types.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/servo/pid.hpp"
#include "seahold/sim/correspondences.hpp"
#include "seahold/vehicle/thruster_allocator.hpp"

namespace seahold::sim {

/// What a law takes from the loop.
enum class LawInput {
  DecomposedHomography,  ///< H, Tsai's decomposition and the depth ratio (the 2 1/2 D laws)
  Homography,            ///< H and det H only, with the image features (2-D laws)
  TrueState,             ///< the true position error and velocity, no image (ground-truth PID)
};

struct LawNeeds {
  LawInput input = LawInput::DecomposedHomography;
  /// What the law hands the loop: ANGUS's [u v w r] (ControlOutput::demand) or a body wrench
  /// (ControlOutput::wrench). The loop refuses a vehicle whose allocator takes the other.
  vehicle::DemandKind output = vehicle::DemandKind::Uvwr;
  bool image() const { return input != LawInput::TrueState; }
  bool decomposition() const { return input == LawInput::DecomposedHomography; }
};

struct ControlOutput {
  Vec4 demand = Vec4::Zero();   ///< [u v w r] thrust demand (A1: the thruster mapping's input)
  Vec6 wrench = Vec6::Zero();   ///< body wrench [X Y Z K M N], N and N m (a law whose output is BodyWrench)
  Vec6 e = Vec6::Zero();        ///< the task function (2-D schemes: e_x, e_y in the first two)
  Vec6 integral = Vec6::Zero(); ///< the PID's integral of e after this sample (2-D: first two; zero without a PID)
};

/// One period's input to a law. est is null for a law whose input is TrueState.
struct LawInputs {
  const Correspondences& obs;
  const geometry::PlanarMotionEstimate* est = nullptr;
  Vec2 position_error_W = Vec2::Zero();  ///< true horizontal position minus the station (W)
  Vec2 velocity_W = Vec2::Zero();        ///< true horizontal velocity (W)
  /// The dstar fault's factor on the law's d* (2.5d, ibvs) or Z_g* (2d-cog).
  double dstar_factor = 1.0;
};

/// Thrown by a law when it cannot go on at all (a caller's law that raised): the loop stops the
/// run with status `error` and this message (a law that merely has no command returns a failure).
class LawError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  /// One sample; fails, with the reason, when no command can be computed.
  virtual core::Result<ControlOutput> update(const LawInputs& in) = 0;
};

using LawFactory = std::function<std::unique_ptr<ControlLaw>(const io::Scenario&)>;

struct LawEntry {
  std::string name;
  LawNeeds needs;
  LawFactory make;
};

class LawRegistry {
 public:
  /// Precondition: the name is not registered yet (checked).
  void add(std::string name, LawNeeds needs, LawFactory make);
  /// nullptr when no law has that name.
  const LawEntry* find(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  std::vector<LawEntry> entries_;
};

/// The registry of the built-in laws (law_registry.cpp).
const LawRegistry& laws();

/// The 2-D laws' PID: the surge and sway entries of the scenario's 6-vector gains.
servo::PidOptions<2> planarPidOptions(const io::ControlConfig& c);

/// The visible features of obs: current and desired normalised points, in order.
void visibleFeatures(const Correspondences& obs, std::vector<Vec2>& s, std::vector<Vec2>& s_star);

}  // namespace seahold::sim
