#include "seahold/vehicle/thruster_set.hpp"

#include <set>
#include <sstream>

#include "seahold/core/error.hpp"
#include "seahold/vehicle/thrust_allocator.hpp"

namespace seahold::vehicle {

namespace {
std::string str(const Vec3& v) {
  std::ostringstream s;
  s << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
  return s.str();
}
}  // namespace

const std::vector<std::string>& dofNames() {
  static const std::vector<std::string> names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return names;
}

AllocationMatrix ThrusterSet::allocationMatrix() const {
  std::vector<Vec3> positions, directions;
  for (const Thruster& t : thrusters) positions.push_back(t.position_m), directions.push_back(t.direction);
  return allocation::allocationMatrix(positions, directions);
}

Eigen::VectorXd ThrusterSet::thrusts(const Eigen::VectorXd& U) const {
  SEAHOLD_CHECK(U.size() == size(), "ThrusterSet: one command per thruster");
  Eigen::VectorXd f(size());
  for (int i = 0; i < size(); ++i) f[i] = thrusters[static_cast<std::size_t>(i)].curve.thrust(U[i]);
  return f;
}

Vec6 ThrusterSet::wrench(const Eigen::VectorXd& U) const { return allocationMatrix() * thrusts(U); }

std::optional<ParameterProblem> ThrusterSet::validate() const {
  if (thrusters.empty()) return ParameterProblem{"thrusters", "[]", "at least one thruster"};
  std::set<std::string> seen;
  for (std::size_t i = 0; i < thrusters.size(); ++i) {
    const Thruster& t = thrusters[i];
    const std::string key = "thrusters[" + std::to_string(i) + "]";
    if (t.name.empty()) return ParameterProblem{key + ".name", "\"\"", "a non-empty name"};
    if (!seen.insert(t.name).second) return ParameterProblem{key + ".name", t.name, "a name no other thruster has"};
    if (!t.position_m.allFinite()) return ParameterProblem{key + ".position_m", str(t.position_m), "3 finite numbers"};
    if (!t.direction.allFinite() || !(t.direction.norm() > 1e-9))
      return ParameterProblem{key + ".direction", str(t.direction), "a direction of non-zero length"};
    if (auto p = t.curve.validate(key + ".curve")) return p;
    if (!(t.time_constant_s >= 0.0 && t.time_constant_s <= 10.0))
      return ParameterProblem{key + ".time_constant_s", std::to_string(t.time_constant_s), "a lag in [0, 10] s"};
  }
  for (int d : underactuated)
    if (d < 0 || d > 5) return ParameterProblem{"underactuated", std::to_string(d), "d.o.f. names: surge sway heave roll pitch yaw"};
  if (underactuated.size() >= 6) return ParameterProblem{"underactuated", "every d.o.f.", "at least one d.o.f. the thrusters produce"};
  // The rank on the d.o.f. not declared underactuated (the allocation module names a lost one).
  const auto allocator = thrustAllocator(*this);
  if (!allocator)
    return ParameterProblem{"thrusters", std::string(allocator.message()),
                            "thrusters that produce every d.o.f., or the d.o.f. they cannot produce listed in "
                            "underactuated: [..]"};
  return std::nullopt;
}

}  // namespace seahold::vehicle
