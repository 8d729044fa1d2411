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

core::Result<servo::TwoHalfDTask> twoHalfDTaskOf(const LawInputs& in, servo::TaskOptions options) {
  options.d_star *= in.dstar_factor;
  auto task = servo::twoHalfDTask(twoHalfDMeasurement(*in.est), options);  // (6.14)
  if (!task) return core::fail(task.failure(), "task function undefined: " + std::string(task.message()));
  return task;
}

namespace {

const LawEntry& schemeLaw(const io::Scenario& sc) {
  const std::string name = io::toString(sc.control.scheme);
  const LawEntry* entry = laws().find(name);
  SEAHOLD_CHECK(entry != nullptr, "no control law is registered as " + name);
  return *entry;
}

}  // namespace

Controller::Controller(const io::Scenario& sc) : Controller(sc, schemeLaw(sc)) {}

Controller::Controller(const io::Scenario& sc, const LawEntry& law) : needs_(law.needs), law_(law.make(sc)) {
  SEAHOLD_CHECK(law_ != nullptr, "the law " + law.name + " made no controller");
}

core::Result<ControlOutput> Controller::update(const LawInputs& in) {
  if (needs_.image() && !in.est) return core::fail(core::Failure::NoValidSolution, "no plane estimate");
  return law_->update(in);
}

}  // namespace seahold::sim
