// The 2-D law on the centres of gravity of the features (7.6), (7.7): "2d-cog". Its command is
// linear in Z_g*, so the dstar fault scales the demand.
#include "seahold/servo/control_law.hpp"
#include "seahold/sim/laws/law.hpp"

namespace seahold::sim {

namespace {

class CogLaw final : public ControlLaw {
 public:
  explicit CogLaw(const io::ControlConfig& c)
      : cog_({.pid = planarPidOptions(c), .Z_g_star = c.Zg_star, .lambda = c.lambda}) {}

  core::Result<ControlOutput> update(const LawInputs& in) override {
    visibleFeatures(in.obs, s_, s_star_);
    auto cmd = cog_.update(s_, s_star_, in.est->det_H);
    if (!cmd) return cmd.error();
    ControlOutput out;
    const Vec2 bg = in.dstar_factor * cmd->beta_gamma;
    out.demand << bg.x(), bg.y(), 0.0, 0.0;
    out.e.head<2>() = cmd->pid.e;
    out.integral.head<2>() = cmd->pid.integral;
    return out;
  }

 private:
  servo::CogController cog_;
  std::vector<Vec2> s_, s_star_;
};

}  // namespace

void registerCogLaw(LawRegistry& registry) {
  registry.add("2d-cog", {.input = LawInput::Homography},
               [](const io::Scenario& sc) { return std::make_unique<CogLaw>(sc.control); });
}

}  // namespace seahold::sim
