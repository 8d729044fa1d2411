#include "seahold/sim/laws/law.hpp"

#include "seahold/core/error.hpp"

namespace seahold::sim {

// One registration function per law file.
void registerTwoHalfDLaws(LawRegistry& registry);
void registerTwoHalfDFullLaw(LawRegistry& registry);
void registerCogLaw(LawRegistry& registry);
void registerImageBasedLaw(LawRegistry& registry);
void registerGroundTruthPidLaw(LawRegistry& registry);
void registerTwoHalfD6DofLaw(LawRegistry& registry);

const LawRegistry& laws() {
  static const LawRegistry registry = [] {
    LawRegistry r;
    registerTwoHalfDLaws(r);       // 2.5d, 2.5d-tilt-compensated (6.26)
    registerTwoHalfDFullLaw(r);    // 2.5d-full (6.19)-(6.21)
    registerCogLaw(r);             // 2d-cog (7.6), (7.7)
    registerImageBasedLaw(r);      // ibvs (1.9)
    registerGroundTruthPidLaw(r);  // gt-pid (7.1)
    registerTwoHalfD6DofLaw(r);    // 2.5d-6dof: the full task to a body wrench (servo/wrench_law.hpp)
    return r;
  }();
  return registry;
}

void LawRegistry::add(std::string name, LawNeeds needs, LawFactory make) {
  SEAHOLD_CHECK(find(name) == nullptr, "control law registered twice: " + name);
  SEAHOLD_CHECK(static_cast<bool>(make), "control law without a factory: " + name);
  entries_.push_back({std::move(name), needs, std::move(make)});
}

const LawEntry* LawRegistry::find(std::string_view name) const {
  for (const LawEntry& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> LawRegistry::names() const {
  std::vector<std::string> out;
  for (const LawEntry& e : entries_) out.push_back(e.name);
  return out;
}

servo::PidOptions<2> planarPidOptions(const io::ControlConfig& c) {
  servo::PidOptions<2> o;
  o.K_P = c.Kp.head<2>();
  o.K_D = c.Kd.head<2>();
  o.K_I = c.Ki.head<2>();
  o.T_s = c.Ts;
  if (c.integral_limit) o.integral_limit = Eigen::Vector2d::Constant(*c.integral_limit);
  return o;
}

void visibleFeatures(const Correspondences& obs, std::vector<Vec2>& s, std::vector<Vec2>& s_star) {
  s.clear();
  s_star.clear();
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (obs.visible[i]) s.push_back(obs.m[i]), s_star.push_back(obs.m_star[i]);
}

}  // namespace seahold::sim
