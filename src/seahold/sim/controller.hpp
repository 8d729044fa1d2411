#pragma once
// The control law of the loop, chosen by the scenario's control.scheme: from the sensor's
// correspondences (and the plane estimate) or the true state, a thrust demand [u v w r]
// (A1: used directly as the thruster mapping's input) and the task function for the record.
#include <optional>
#include <string>

#include "seahold/core/result.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/servo/control_law.hpp"
#include "seahold/sim/correspondences.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"

namespace seahold::sim {

struct ControlOutput {
  Vec4 demand = Vec4::Zero();   ///< [u v w r] thrust demand
  Vec6 e = Vec6::Zero();        ///< the task function (2-D schemes: e_x, e_y in the first two)
  Vec6 integral = Vec6::Zero(); ///< the PID's integral of e after this sample (2-D: first two; zero without a PID)
};

/// The 2 1/2 D measurement (6.6), (6.13) of a planar-motion estimate.
servo::TwoHalfDMeasurement twoHalfDMeasurement(const geometry::PlanarMotionEstimate& est);

class Controller {
 public:
  explicit Controller(const io::Scenario& scenario);
  /// True when the scheme needs the homography (all but the ground-truth PID).
  bool needsImage() const { return scheme_ != io::Scheme::GroundTruthPid; }
  /// One sample: est is the plane estimate of this period (absent for the ground-truth PID).
  /// dstar_factor scales the law's d* (2.5d, ibvs) or Z_g* (2d-cog), the dstar fault; the 2d-cog
  /// command is linear in Z_g* (7.6), (7.7), so its demand is scaled.
  /// Fails, with the reason, when no command can be computed.
  core::Result<ControlOutput> update(const Correspondences& obs, const geometry::PlanarMotionEstimate* est,
                                     const Vec2& position_error_W, const Vec2& velocity_W, double dstar_factor = 1.0);

 private:
  io::Scheme scheme_;
  double lambda_;
  Vec6 Kp_;
  servo::TaskOptions task_options_;
  servo::ReducedTwoHalfDController reduced_;
  servo::CogController cog_;
  servo::GroundTruthController ground_truth_;
  double dstar_;
  std::vector<Vec2> s_, s_star_;
  std::vector<double> Z_;
};

}  // namespace seahold::sim
