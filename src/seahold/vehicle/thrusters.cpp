#include "seahold/vehicle/thrusters.hpp"

#include <algorithm>
#include <cmath>

namespace seahold::vehicle {

ThrusterCommand thrusterMapping(const Vec4& nu_r_demand, const ThrusterOptions& options) {
  ThrusterCommand out;
  Vec4 d = nu_r_demand;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(d[i])) {
      d[i] = 0.0;
      out.non_finite_demand = true;
    }
  }
  const Vec4 raw(d[0] + d[3], d[0] - d[3], d[1], d[2]);  // SPEC A1
  out.U = raw;
  if (options.saturate) {
    out.U = raw.cwiseMax(-1.0).cwiseMin(1.0);
    out.saturated = (out.U != raw);
  }
  return out;
}

}  // namespace seahold::vehicle
