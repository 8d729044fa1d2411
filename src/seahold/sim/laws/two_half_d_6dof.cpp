// The 2 1/2 D law of a fully actuated vehicle (servo/wrench_law.hpp): "2.5d-6dof". The task is
// the thesis's (6.14) with its full interaction matrix; the output is a body wrench (N, N m)
// for the vehicle's allocator, with control.Kp, Kd, Ki as per-axis gains in physical units
// (x y z in N/m, N s/m, N/(m s); roll pitch yaw in N m/rad, N m s/rad, N m/(rad s)). The
// feed-forward is the hover wrench g(0) = [0 0 -(W - B) 0 0 0] of a `fossen` vehicle file.
#include "seahold/io/vehicle_file.hpp"
#include "seahold/servo/task_function.hpp"
#include "seahold/servo/wrench_law.hpp"
#include "seahold/sim/controller.hpp"
#include "seahold/sim/laws/law.hpp"
#include "seahold/vehicle/fossen_model.hpp"

namespace seahold::sim {

namespace {

servo::WrenchLawOptions wrenchOptions(const io::Scenario& sc) {
  const io::ControlConfig& c = sc.control;
  servo::WrenchLawOptions o;
  o.pid.K_P = c.Kp;
  o.pid.K_D = c.Kd;
  o.pid.K_I = c.Ki;
  o.pid.T_s = c.Ts;
  if (c.integral_limit) o.pid.integral_limit = Vec6::Constant(*c.integral_limit);
  const auto model = io::loadScenarioVehicle(sc);
  if (const auto* fossen = dynamic_cast<const vehicle::FossenModel*>(model.get()))
    o.feed_forward[2] = -(fossen->params().W - fossen->params().B);  // g(0), Fossen (4.6)
  return o;
}

class FullyActuatedTwoHalfDLaw final : public ControlLaw {
 public:
  explicit FullyActuatedTwoHalfDLaw(const io::Scenario& sc)
      : task_options_{.variant = servo::TaskVariant::thesis, .d_star = sc.control.dstar}, law_(wrenchOptions(sc)) {}

  core::Result<ControlOutput> update(const LawInputs& in) override {
    auto task = twoHalfDTaskOf(in, task_options_);
    if (!task) return core::fail(task.failure(), std::string(task.message()));
    auto cmd = law_.update(*task);
    if (!cmd) return core::fail(cmd.failure(), "6-d.o.f. wrench law undefined: " + std::string(cmd.message()));
    ControlOutput out;
    out.e = task->e;
    out.wrench = cmd->tau;
    out.integral = cmd->pid.integral;
    return out;
  }

 private:
  servo::TaskOptions task_options_;
  servo::FullyActuatedTwoHalfDController law_;
};

}  // namespace

void registerTwoHalfD6DofLaw(LawRegistry& registry) {
  registry.add("2.5d-6dof", {.input = LawInput::DecomposedHomography, .output = vehicle::DemandKind::BodyWrench},
               [](const io::Scenario& sc) { return std::make_unique<FullyActuatedTwoHalfDLaw>(sc); });
}

}  // namespace seahold::sim
