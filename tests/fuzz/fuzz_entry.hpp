#pragma once
// The entry functions shared by the libFuzzer harnesses (tests/fuzz/libfuzzer) and the replay
// test (replay_test.cpp): one input, given as bytes, goes through one of seahold's loaders of
// user files. The contract under test: every input either loads or is refused with
// seahold::InputError. loadInput() swallows InputError and lets anything else escape, so a
// fuzzer sees any other exception, crash or sanitizer report as a finding.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace seahold::fuzz {

enum class Target {
  ScenarioFile,  ///< the bytes are a scenario file: io::loadScenario({.file = ...})
  ScenarioSet,   ///< each line of the bytes is a --set expression over the preset ch6-run1
  VehicleFile,   ///< io::loadVehicleFile
  RigFile,         ///< io::loadRigFile
  CameraFile,      ///< io::loadCameraFile (also `seahold track --camera`)
  RenderScenario,  ///< scene::parseRenderScenario (`seahold render`), in memory
  FileName,        ///< io::validateFileNameComponent on the bytes (a scenario `name`, a run name)
};

/// Folder names of the targets under tests/fuzz/corpus and tests/fuzz/regressions.
std::string targetName(Target t);
std::optional<Target> targetFromName(const std::string& name);
std::vector<Target> allTargets();

/// What happened to one input.
enum class Verdict { Loaded, Refused };

/// Runs one input through the target's loader. The bytes are written to a scratch file in
/// scratch_dir (created if missing) named like the real files (a .yaml suffix). Returns Loaded
/// or Refused (InputError); any other exception propagates to the caller.
Verdict loadInput(Target t, std::string_view bytes, const std::filesystem::path& scratch_dir);

}  // namespace seahold::fuzz
