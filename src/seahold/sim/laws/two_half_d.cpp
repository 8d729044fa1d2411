// The reduced 2 1/2 D law (6.26) on the task function (6.14): "2.5d" with the thesis's task,
// "2.5d-tilt-compensated" with the virtual level camera of A9.
#include "seahold/servo/control_law.hpp"
#include "seahold/servo/task_function.hpp"
#include "seahold/sim/controller.hpp"
#include "seahold/sim/laws/law.hpp"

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

class ReducedTwoHalfDLaw final : public ControlLaw {
 public:
  ReducedTwoHalfDLaw(const io::ControlConfig& c, servo::TaskVariant variant)
      : task_options_{.variant = variant, .d_star = c.dstar}, reduced_(reducedOptions(c)) {}

  core::Result<ControlOutput> update(const LawInputs& in) override {
    auto task = twoHalfDTaskOf(in, task_options_);
    if (!task) return core::fail(task.failure(), std::string(task.message()));
    auto cmd = reduced_.update(*task);  // (6.26)
    if (!cmd) return core::fail(cmd.failure(), "reduced law undefined: " + std::string(cmd.message()));
    ControlOutput out;
    out.e = task->e;
    out.demand = cmd->nu_r;
    out.integral = cmd->pid.integral;
    return out;
  }

 private:
  servo::TaskOptions task_options_;
  servo::ReducedTwoHalfDController reduced_;
};

}  // namespace

void registerTwoHalfDLaws(LawRegistry& registry) {
  registry.add("2.5d", {.input = LawInput::DecomposedHomography}, [](const io::Scenario& sc) {
    return std::make_unique<ReducedTwoHalfDLaw>(sc.control, servo::TaskVariant::thesis);
  });
  registry.add("2.5d-tilt-compensated", {.input = LawInput::DecomposedHomography}, [](const io::Scenario& sc) {
    return std::make_unique<ReducedTwoHalfDLaw>(sc.control, servo::TaskVariant::tilt_compensated);
  });
}

}  // namespace seahold::sim
