#pragma once
// Shared fixtures of the rig tests: the shipped portal and the table 7.1 reduced model.
#include <cstdlib>
#include <filesystem>

#include "seahold/io/rig_file.hpp"
#include "seahold/vehicle/surge_sway_model.hpp"

namespace seahold::rig::test {

inline std::filesystem::path dataDir() {
  const char* env = std::getenv("SEAHOLD_DATA_DIR");
  return env && *env ? std::filesystem::path(env) : std::filesystem::path(SEAHOLD_TEST_DATA_DIR);
}

inline RigParams portal() { return io::loadRigFile(dataDir() / "rigs" / "portal.yaml"); }

inline vehicle::SurgeSwayModel reducedAngus() {
  vehicle::SurgeSwayParams p;
  p.M11 = 1800; p.M22 = 2200; p.B11 = -350; p.B22 = -680; p.D_u = 0.6; p.D_v = 0.6;
  p.a1 = 500; p.a2 = 200; p.a3 = 250;
  return vehicle::SurgeSwayModel(p, "ANGUS 003 (surge/sway)");
}

}  // namespace seahold::rig::test
