#pragma once
// The sea current seen by the vehicle, in the Earth frame (NED), as a function of time and depth
// (scenario key `current`, SPEC 2.28). Models:
//   constant      the thesis's current, switched on at t = 0
//   step          `from` until `start`, `to` after it
//   ramp          `from` until `start`, linear to `to` over `duration`, then `to`
//   gauss-markov  speed and the two direction angles (azimuth from north towards east,
//                 elevation positive downwards) each a Gauss-Markov process (gauss_markov.hpp):
//                 V = speed [cos(el) cos(az), cos(el) sin(az), sin(el)]
//   profile       a depth profile (current_profile.hpp) at the vehicle's depth
//                 (station_depth_m + z), optionally each row's components varying as zero-mean
//                 Gauss-Markov processes, plus an optional tide: sum_i A_i cos(2 pi t / T_i - phi_i)
//                 along the flood azimuth when positive and the ebb azimuth when negative.
// The loop samples the current once per control period and holds it over the period
// (zero-order hold, as the thruster inputs; SPEC A13). Random draws come from the Rng given at
// construction (the scenario's "current" stream), so a run is deterministic by seed.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seahold/core/random.hpp"
#include "seahold/core/types.hpp"
#include "seahold/environment/current_profile.hpp"
#include "seahold/environment/gauss_markov.hpp"

namespace seahold::environment {

enum class CurrentModel { Constant, Step, Ramp, GaussMarkov, Profile };

struct TidalConstituent {
  std::string name;         ///< e.g. M2 (12.4206 h), S2 (12 h)
  double amplitude_mps = 0.0;
  double phase_rad = 0.0;
  double period_s = 0.0;    ///< > 0
};

struct CurrentSpec {
  CurrentModel model = CurrentModel::Constant;
  Vec3 value = Vec3::Zero();  ///< constant
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  ///< step, ramp
  double start_s = 0.0, duration_s = 0.0;       ///< step (start), ramp (start, duration > 0)
  GaussMarkovOptions speed, azimuth_rad, elevation_rad;  ///< gauss-markov
  std::shared_ptr<const CurrentProfile> profile;         ///< profile
  double station_depth_m = 0.0;                          ///< depth of the world origin
  std::optional<GaussMarkovOptions> row_variation;       ///< mean ignored (zero)
  std::vector<TidalConstituent> tide;
  double flood_azimuth_rad = 0.0, ebb_azimuth_rad = M_PI;

  /// The current at t = 0 with every random term at its mean: the scenario's nominal current.
  Vec3 nominal() const;
};

const char* toString(CurrentModel model);

class Current {
 public:
  /// Precondition: the spec was validated by its reader (io).
  Current(CurrentSpec spec, Rng rng);
  /// The current at time t_s (non-decreasing over calls) and depth `depth_m` (of the world
  /// origin plus the vehicle's z), NED, m/s.
  Vec3 at(double t_s, double z_m);
  const CurrentSpec& spec() const { return spec_; }

 private:
  CurrentSpec spec_;
  Rng rng_;
  double t_ = 0.0;
  std::vector<GaussMarkov> processes_;  ///< gauss-markov: speed, az, el; profile: 3 per row
};

}  // namespace seahold::environment
