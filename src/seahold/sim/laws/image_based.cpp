// Classical image-based visual servoing (1.9): "ibvs", every depth taken as d* det H (the
// desired depth scaled by d_c / d*).
#include "seahold/servo/control_law.hpp"
#include "seahold/sim/laws/law.hpp"

namespace seahold::sim {

namespace {

class ImageBasedLaw final : public ControlLaw {
 public:
  explicit ImageBasedLaw(const io::ControlConfig& c) : lambda_(c.lambda), dstar_(c.dstar) {}

  core::Result<ControlOutput> update(const LawInputs& in) override {
    visibleFeatures(in.obs, s_, s_star_);
    Z_.assign(s_.size(), in.dstar_factor * dstar_ * in.est->det_H);
    auto cmd = servo::imageBasedLaw(s_, s_star_, Z_, {.lambda = lambda_});
    if (!cmd) return cmd.error();
    ControlOutput out;
    const Vec6& T = cmd->T_c;
    out.demand << T[0], T[1], T[2], T[5];
    out.e.head<2>() = cmd->e.head<2>();
    return out;
  }

 private:
  double lambda_, dstar_;
  std::vector<Vec2> s_, s_star_;
  std::vector<double> Z_;
};

}  // namespace

void registerImageBasedLaw(LawRegistry& registry) {
  registry.add("ibvs", {.input = LawInput::Homography},
               [](const io::Scenario& sc) { return std::make_unique<ImageBasedLaw>(sc.control); });
}

}  // namespace seahold::sim
