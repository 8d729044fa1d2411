// The ground-truth PID of (7.1), restoring sign (A10): "gt-pid", on the true position error
// and velocity, no image.
#include "seahold/servo/control_law.hpp"
#include "seahold/sim/laws/law.hpp"

namespace seahold::sim {

namespace {

class GroundTruthPidLaw final : public ControlLaw {
 public:
  explicit GroundTruthPidLaw(const io::ControlConfig& c) : pid_({.pid = planarPidOptions(c)}) {}

  core::Result<ControlOutput> update(const LawInputs& in) override {
    const Vec2 bg = pid_.update(in.position_error_W, in.velocity_W);
    ControlOutput out;
    out.demand << bg.x(), bg.y(), 0.0, 0.0;
    out.e.head<2>() = in.position_error_W;
    return out;
  }

 private:
  servo::GroundTruthController pid_;
};

}  // namespace

void registerGroundTruthPidLaw(LawRegistry& registry) {
  registry.add("gt-pid", {.input = LawInput::TrueState},
               [](const io::Scenario& sc) { return std::make_unique<GroundTruthPidLaw>(sc.control); });
}

}  // namespace seahold::sim
