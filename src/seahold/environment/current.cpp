#include "seahold/environment/current.hpp"

#include <algorithm>
#include <cmath>

namespace seahold::environment {

namespace {

Vec3 fromSpeedAngles(double speed, double azimuth, double elevation) {
  return speed * Vec3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
}

Vec3 tidal(const CurrentSpec& s, double t) {
  double u = 0.0;
  for (const auto& c : s.tide) u += c.amplitude_mps * std::cos(2.0 * M_PI * t / c.period_s - c.phase_rad);
  const double az = u >= 0.0 ? s.flood_azimuth_rad : s.ebb_azimuth_rad;
  return std::abs(u) * Vec3(std::cos(az), std::sin(az), 0.0);
}

}  // namespace

const char* toString(CurrentModel model) {
  switch (model) {
    case CurrentModel::Constant: return "constant";
    case CurrentModel::Step: return "step";
    case CurrentModel::Ramp: return "ramp";
    case CurrentModel::GaussMarkov: return "gauss-markov";
    case CurrentModel::Profile: return "profile";
  }
  return "?";
}

Vec3 CurrentSpec::nominal() const {
  switch (model) {
    case CurrentModel::Constant: return value;
    case CurrentModel::Step:
    case CurrentModel::Ramp: return from;
    case CurrentModel::GaussMarkov: return fromSpeedAngles(speed.mean, azimuth_rad.mean, elevation_rad.mean);
    case CurrentModel::Profile: return (profile ? profile->at(station_depth_m) : Vec3::Zero()) + tidal(*this, 0.0);
  }
  return value;
}

Current::Current(CurrentSpec spec, Rng rng) : spec_(std::move(spec)), rng_(std::move(rng)) {
  if (spec_.model == CurrentModel::GaussMarkov) {
    for (const auto* o : {&spec_.speed, &spec_.azimuth_rad, &spec_.elevation_rad}) processes_.emplace_back(*o, rng_);
  } else if (spec_.model == CurrentModel::Profile && spec_.row_variation && spec_.profile) {
    GaussMarkovOptions o = *spec_.row_variation;
    o.mean = 0.0;
    for (std::size_t i = 0; i < 3 * spec_.profile->rows().size(); ++i) processes_.emplace_back(o, rng_);
  }
}

Vec3 Current::at(double t_s, double z_m) {
  const double dt = std::max(0.0, t_s - t_);
  t_ = std::max(t_, t_s);
  for (auto& p : processes_) p.step(dt, rng_);
  switch (spec_.model) {
    case CurrentModel::Constant: return spec_.value;
    case CurrentModel::Step: return t_s < spec_.start_s ? spec_.from : spec_.to;
    case CurrentModel::Ramp: {
      const double w = std::clamp((t_s - spec_.start_s) / spec_.duration_s, 0.0, 1.0);
      return (1.0 - w) * spec_.from + w * spec_.to;
    }
    case CurrentModel::GaussMarkov:
      return fromSpeedAngles(processes_[0].value(), processes_[1].value(), processes_[2].value());
    case CurrentModel::Profile: {
      const CurrentProfile& p = *spec_.profile;
      const double depth = spec_.station_depth_m + z_m;
      Vec3 v = p.at(depth);
      if (!processes_.empty()) {
        const auto [i, w] = p.bracket(depth);
        const auto row = [&](std::size_t r) {
          return Vec3(processes_[3 * r].value(), processes_[3 * r + 1].value(), processes_[3 * r + 2].value());
        };
        v += w == 0.0 ? row(i) : Vec3((1.0 - w) * row(i) + w * row(i + 1));
      }
      return v + tidal(spec_, t_s);
    }
  }
  return spec_.value;
}

}  // namespace seahold::environment
