#pragma once
// The shipped ANGUS 003 vehicle files, for tests.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "seahold/io/vehicle_file.hpp"

namespace seahold::vehicle::test {

inline std::filesystem::path vehicleDataFile(const std::string& name) {
  const char* env = std::getenv("SEAHOLD_DATA_DIR");
  const std::filesystem::path dir = env ? std::filesystem::path(env) : std::filesystem::path(SEAHOLD_DATA_DIR);
  return dir / "vehicles" / (name + ".yaml");
}

inline SixDofParams angusParams() {
  return std::get<SixDofParams>(io::readVehicleFile(vehicleDataFile("angus003")).params);
}

inline SurgeSwayParams angusReducedParams() {
  return std::get<SurgeSwayParams>(io::readVehicleFile(vehicleDataFile("angus003-reduced")).params);
}

}  // namespace seahold::vehicle::test
