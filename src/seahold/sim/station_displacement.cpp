#include "seahold/sim/station_displacement.hpp"

namespace seahold::sim {

Pose stationDisplacement(const geometry::PlanarMotion& m, double dstar_m) {
  const Pose cMd{m.cRd, m.ctd_over_d * dstar_m};
  return cMd.inverse();
}

}  // namespace seahold::sim
