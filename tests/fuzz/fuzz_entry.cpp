#include "fuzz_entry.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "seahold/core/error.hpp"
#include "seahold/io/file_names.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/scene/render_scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/io/rig_file.hpp"

namespace seahold::fuzz {

namespace fs = std::filesystem;

std::string targetName(Target t) {
  switch (t) {
    case Target::ScenarioFile: return "scenario_file";
    case Target::ScenarioSet: return "scenario_set";
    case Target::VehicleFile: return "vehicle_file";
    case Target::RigFile: return "rig_file";
    case Target::CameraFile: return "camera_file";
    case Target::RenderScenario: return "render_scenario";
    case Target::FileName: return "file_name";
  }
  return "unknown";
}

std::vector<Target> allTargets() {
  return {Target::ScenarioFile, Target::ScenarioSet,    Target::VehicleFile, Target::RigFile,
          Target::CameraFile,   Target::RenderScenario, Target::FileName};
}

std::optional<Target> targetFromName(const std::string& name) {
  for (Target t : allTargets())
    if (targetName(t) == name) return t;
  return std::nullopt;
}

namespace {

fs::path writeScratch(std::string_view bytes, const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir / ("input-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

std::vector<std::string> lines(std::string_view bytes) {
  std::vector<std::string> out;
  std::stringstream ss{std::string(bytes)};
  for (std::string line; std::getline(ss, line);) out.push_back(line);
  return out;
}

}  // namespace

Verdict loadInput(Target t, std::string_view bytes, const fs::path& scratch_dir) {
  try {
    switch (t) {
      case Target::ScenarioFile: {
        io::ScenarioRequest req;
        req.file = writeScratch(bytes, scratch_dir);
        (void)io::loadScenario(req);
        break;
      }
      case Target::ScenarioSet: {
        io::ScenarioRequest req;
        req.preset = "ch6-run1";
        req.sets = lines(bytes);
        (void)io::loadScenario(req);
        break;
      }
      case Target::VehicleFile: (void)io::loadVehicleFile(writeScratch(bytes, scratch_dir)); break;
      case Target::RigFile: (void)io::loadRigFile(writeScratch(bytes, scratch_dir)); break;
      case Target::CameraFile: (void)io::loadCameraFile(writeScratch(bytes, scratch_dir)); break;
      case Target::RenderScenario: (void)scene::parseRenderScenario(bytes, "fuzz-render.yaml"); break;
      case Target::FileName: {
        // The predicate and the throwing check must agree; a name that passes is one element.
        const bool ok = io::isFileNameComponent(bytes);
        io::validateFileNameComponent(bytes, "name");
        if (!ok || (fs::path(std::string(bytes)).filename() != fs::path(std::string(bytes))))
          throw std::logic_error("file name check disagrees with itself or with std::filesystem");
        break;
      }
    }
  } catch (const InputError&) {
    return Verdict::Refused;
  }
  return Verdict::Loaded;
}

}  // namespace seahold::fuzz
