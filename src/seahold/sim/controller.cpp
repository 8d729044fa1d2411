#include "seahold/sim/controller.hpp"

#include "seahold/core/error.hpp"

namespace seahold::sim {

servo::TwoHalfDMeasurement twoHalfDMeasurement(const geometry::PlanarMotionEstimate& est) {
  return {.cRd = est.motion.cRd,
          .n_d = est.motion.n_d,
          .det_H = est.det_H,
          .m = est.m,
          .m_star = est.m_star,
          .Z_ratio = est.Z_ratio};
}

Controller::Controller(const io::Scenario& sc) {
  const std::string name = io::toString(sc.control.scheme);
  const LawEntry* entry = laws().find(name);
  SEAHOLD_CHECK(entry != nullptr, "no control law is registered as " + name);
  needs_ = entry->needs;
  law_ = entry->make(sc);
}

core::Result<ControlOutput> Controller::update(const LawInputs& in) {
  if (needs_.image() && !in.est) return core::fail(core::Failure::NoValidSolution, "no plane estimate");
  return law_->update(in);
}

}  // namespace seahold::sim
