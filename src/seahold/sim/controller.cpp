#include "seahold/sim/controller.hpp"

namespace seahold::sim {

namespace {

servo::ReducedLawOptions reducedOptions(const io::ControlConfig& c) {
  servo::ReducedLawOptions o;
  o.lambda = c.lambda;
  o.pid.K_P = c.Kp;
  o.pid.K_D = c.Kd;
  o.pid.K_I = c.Ki;
  o.pid.T_s = c.Ts;
  if (c.integral_limit) o.pid.integral_limit = Vec6::Constant(*c.integral_limit);
  return o;
}

/// The 2-D schemes take the surge and sway entries of the 6-vector gains.
servo::PidOptions<2> planarPid(const io::ControlConfig& c) {
  servo::PidOptions<2> o;
  o.K_P = c.Kp.head<2>();
  o.K_D = c.Kd.head<2>();
  o.K_I = c.Ki.head<2>();
  o.T_s = c.Ts;
  if (c.integral_limit) o.integral_limit = Eigen::Vector2d::Constant(*c.integral_limit);
  return o;
}

}  // namespace

servo::TwoHalfDMeasurement twoHalfDMeasurement(const geometry::PlanarMotionEstimate& est) {
  return {.cRd = est.motion.cRd,
          .n_d = est.motion.n_d,
          .det_H = est.det_H,
          .m = est.m,
          .m_star = est.m_star,
          .Z_ratio = est.Z_ratio};
}

Controller::Controller(const io::Scenario& sc)
    : scheme_(sc.control.scheme),
      lambda_(sc.control.lambda),
      Kp_(sc.control.Kp),
      task_options_{.variant = sc.control.scheme == io::Scheme::TwoHalfDTiltCompensated
                                   ? servo::TaskVariant::tilt_compensated
                                   : servo::TaskVariant::thesis,
                    .d_star = sc.control.dstar},
      reduced_(reducedOptions(sc.control)),
      cog_({.pid = planarPid(sc.control), .Z_g_star = sc.control.Zg_star, .lambda = sc.control.lambda}),
      ground_truth_({.pid = planarPid(sc.control)}),
      dstar_(sc.control.dstar) {}

core::Result<ControlOutput> Controller::update(const Correspondences& obs, const geometry::PlanarMotionEstimate* est,
                                              const Vec2& position_error_W, const Vec2& velocity_W,
                                              double dstar_factor) {
  ControlOutput out;
  if (scheme_ == io::Scheme::GroundTruthPid) {  // (7.1), restoring sign (A10)
    const Vec2 bg = ground_truth_.update(position_error_W, velocity_W);
    out.demand << bg.x(), bg.y(), 0.0, 0.0;
    out.e.head<2>() = position_error_W;
    return out;
  }
  if (!est) return core::fail(core::Failure::NoValidSolution, "no plane estimate");
  s_.clear();
  s_star_.clear();
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (obs.visible[i]) s_.push_back(obs.m[i]), s_star_.push_back(obs.m_star[i]);

  switch (scheme_) {
    case io::Scheme::Cog2D: {  // (7.6), (7.7)
      auto cmd = cog_.update(s_, s_star_, est->det_H);
      if (!cmd) return cmd.error();
      const Vec2 bg = dstar_factor * cmd->beta_gamma;
      out.demand << bg.x(), bg.y(), 0.0, 0.0;
      out.e.head<2>() = cmd->pid.e;
      out.integral.head<2>() = cmd->pid.integral;
      return out;
    }
    case io::Scheme::ImageBased: {  // (1.9): depths taken as d* (the desired depth)
      Z_.assign(s_.size(), dstar_factor * dstar_ * est->det_H);
      auto cmd = servo::imageBasedLaw(s_, s_star_, Z_, {.lambda = lambda_});
      if (!cmd) return cmd.error();
      const Vec6& T = cmd->T_c;
      out.demand << T[0], T[1], T[2], T[5];
      out.e.head<2>() = cmd->e.head<2>();
      return out;
    }
    default: break;
  }
  servo::TaskOptions task_options = task_options_;
  task_options.d_star *= dstar_factor;
  auto task = servo::twoHalfDTask(twoHalfDMeasurement(*est), task_options);  // (6.14)
  if (!task) return core::fail(task.failure(), "task function undefined: " + std::string(task.message()));
  out.e = task->e;
  if (scheme_ == io::Scheme::TwoHalfDFull) {  // (6.19)-(6.21)
    auto cmd = servo::proportionalLaw(*task, Kp_, lambda_);
    if (!cmd) return core::fail(cmd.failure(), "6-d.o.f. law undefined: " + std::string(cmd.message()));
    out.demand = cmd->nu_r;
    return out;
  }
  auto cmd = reduced_.update(*task);  // (6.26)
  if (!cmd) return core::fail(cmd.failure(), "reduced law undefined: " + std::string(cmd.message()));
  out.demand = cmd->nu_r;
  out.integral = cmd->pid.integral;
  return out;
}

}  // namespace seahold::sim
