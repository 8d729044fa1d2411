// The 6-d.o.f. proportional 2 1/2 D law (6.19)-(6.21): "2.5d-full".
#include "seahold/servo/control_law.hpp"
#include "seahold/servo/task_function.hpp"
#include "seahold/sim/controller.hpp"
#include "seahold/sim/laws/law.hpp"

namespace seahold::sim {

namespace {

class FullTwoHalfDLaw final : public ControlLaw {
 public:
  explicit FullTwoHalfDLaw(const io::ControlConfig& c)
      : task_options_{.variant = servo::TaskVariant::thesis, .d_star = c.dstar}, Kp_(c.Kp), lambda_(c.lambda) {}

  core::Result<ControlOutput> update(const LawInputs& in) override {
    auto task = twoHalfDTaskOf(in, task_options_);
    if (!task) return core::fail(task.failure(), std::string(task.message()));
    auto cmd = servo::proportionalLaw(*task, Kp_, lambda_);
    if (!cmd) return core::fail(cmd.failure(), "6-d.o.f. law undefined: " + std::string(cmd.message()));
    ControlOutput out;
    out.e = task->e;
    out.demand = cmd->nu_r;
    return out;
  }

 private:
  servo::TaskOptions task_options_;
  Vec6 Kp_;
  double lambda_;
};

}  // namespace

void registerTwoHalfDFullLaw(LawRegistry& registry) {
  registry.add("2.5d-full", {.input = LawInput::DecomposedHomography},
               [](const io::Scenario& sc) { return std::make_unique<FullTwoHalfDLaw>(sc.control); });
}

}  // namespace seahold::sim
