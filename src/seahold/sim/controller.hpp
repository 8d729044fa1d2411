#pragma once
// The control law of the loop, built by the law registry (laws/law.hpp) from the scenario's
// control.scheme: from the sensor's correspondences and the planar-motion estimate (or the
// true state), a thrust demand [u v w r] (A1: used directly as the thruster mapping's input)
// and the task function for the record.
#include <memory>

#include "seahold/core/result.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/servo/task_function.hpp"
#include "seahold/sim/correspondences.hpp"
#include "seahold/sim/laws/law.hpp"

namespace seahold::sim {

/// The 2 1/2 D measurement (6.6), (6.13) of a planar-motion estimate.
servo::TwoHalfDMeasurement twoHalfDMeasurement(const geometry::PlanarMotionEstimate& est);

/// The 2 1/2 D task (6.14) of a period's estimate (in.est, not null), d* scaled by the dstar
/// fault's factor; a failure says the task function is undefined and why.
core::Result<servo::TwoHalfDTask> twoHalfDTaskOf(const LawInputs& in, servo::TaskOptions options);

class Controller {
 public:
  /// Precondition: the scheme is registered (the scenario loader accepts only registered names;
  /// checked).
  explicit Controller(const io::Scenario& scenario);
  /// The given law instead of the scenario's (its needs decide what the loop estimates).
  Controller(const io::Scenario& scenario, const LawEntry& law);
  /// What the law takes from the loop.
  const LawNeeds& needs() const { return needs_; }
  /// One sample. Fails, with the reason, when no command can be computed (including a law
  /// that needs an image given no estimate).
  core::Result<ControlOutput> update(const LawInputs& in);

 private:
  LawNeeds needs_;
  std::unique_ptr<ControlLaw> law_;
};

}  // namespace seahold::sim
