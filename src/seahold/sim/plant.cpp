#include "seahold/sim/plant.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "seahold/core/error.hpp"
#include "seahold/io/rig_file.hpp"
#include "seahold/vehicle/kinematics.hpp"

namespace seahold::sim {

Plant::Plant(const io::Scenario& sc, const vehicle::VehicleModel& model)
    : scenario_(sc),
      model_(model),
      state_{sc.eta0, sc.nu0},
      time_constants_(model.commandTimeConstants()),
      acting_(vehicle::ThrusterVector::Zero(static_cast<Eigen::Index>(model.thrusterNames().size()))),
      jitter_rng_(Rng::stream(sc.seed, "fault.jitter")) {
  if (sc.plant == io::Plant::Rig) {
    if (model_.thrusterNames() != vehicle::angusThrusterNames())
      throw InputError(sc.vehicle_file.string(), "plant", "rig", "a vehicle model: the rig emulation carries ANGUS 003 (its 4 thrusters), not " + model_.name());
    rig::RigParams params = io::loadRigFile(sc.rig_file);
    params.emulation.T_vs_s = sc.control.Ts;
    params.emulation.jitter.enabled = sc.rig_jitter;
    rig_ = std::make_unique<rig::RigEmulation>(model_, params, sc.seed, state_);
    syncFromRig();
  }
}

void Plant::syncFromRig() {
  // The camera rides on the robot: its position, level attitude; the model's body velocity.
  const Vec2 xy = rig_->robotTruePosition();
  state_.eta = scenario_.eta0;
  state_.eta.head<2>() = xy;
  state_.eta.tail<3>().setZero();
  state_.nu = rig_->model().nu;
}

Vec2 Plant::velocityW() const {
  if (rig_) return rig_->robotTrueVelocity();
  return (vehicle::J1(state_.eta.tail<3>()) * state_.nu.head<3>()).head<2>();
}

double Plant::nextPeriod(std::optional<double> jitter_severity) {
  constexpr double kMeanS = 0.213, kSdS = 0.115;  // R2.4
  if (jitter_severity && *jitter_severity == 0.0) return kMeanS;
  if (jitter_severity)
    return std::max(scenario_.integration_step, jitter_rng_.normal(kMeanS, kSdS * *jitter_severity));
  return rig_ ? rig_->nextPeriod() : scenario_.control.Ts;
}

std::optional<std::string> Plant::advance(const vehicle::ThrusterVector& U, const Vec3& Vc_W, double T_s) {
  if (rig_) {
    acting_ = U;
    const rig::StepResult r = rig_->period(Vec4(U), Vc_W, T_s);  // the rig carries ANGUS (checked on building)
    syncFromRig();
    if (!r.ok()) return "the rig stopped: " + r.message;
    return std::nullopt;
  }
  if (time_constants_.size() == 0) {
    acting_ = U;
    const auto prop = vehicle::propagate(model_, state_, Vc_W, U, T_s, scenario_.integration_step);
    if (!prop) return std::string("the vehicle state became non-finite or singular");
    return std::nullopt;
  }
  const double h_max = scenario_.integration_step;
  const long steps = std::max(1L, static_cast<long>(std::ceil(T_s / h_max - 1e-9)));  // T_s / h, bounded by the scenario
  const double h = T_s / static_cast<double>(steps);
  for (long k = 0; k < steps; ++k) {
    vehicle::ThrusterVector mean = U;
    for (Eigen::Index i = 0; i < U.size(); ++i) {
      const double tau = time_constants_(i);
      if (!(tau > 0.0)) {
        acting_(i) = U(i);
        continue;
      }
      const double decay = std::exp(-h / tau);
      mean(i) = U(i) + (acting_(i) - U(i)) * tau / h * (1.0 - decay);
      acting_(i) = U(i) + (acting_(i) - U(i)) * decay;
    }
    if (!vehicle::propagate(model_, state_, Vc_W, mean, h, h))
      return std::string("the vehicle state became non-finite or singular");
  }
  return std::nullopt;
}

}  // namespace seahold::sim
