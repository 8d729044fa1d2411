// Replays every file of the fuzzing seed corpus (data/ and tests/fuzz/corpus/<target>/) and
// every input that once failed (tests/fuzz/regressions/<target>/) through the fuzzers' entry
// functions: each must load or be refused with seahold::InputError, nothing else.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_entry.hpp"

namespace fs = std::filesystem;
using seahold::fuzz::Target;

namespace {

std::vector<fs::path> inputsOf(Target t, bool regressions_only) {
  const fs::path root = fs::path(SEAHOLD_FUZZ_DIR);
  const fs::path data = root.parent_path().parent_path() / "data";
  std::vector<fs::path> dirs{root / "regressions" / seahold::fuzz::targetName(t)};
  if (!regressions_only) {
    dirs.push_back(root / "corpus" / seahold::fuzz::targetName(t));
    switch (t) {
      case Target::ScenarioFile: dirs.push_back(data / "scenarios"); break;
      case Target::VehicleFile: dirs.push_back(data / "vehicles"); break;
      case Target::RigFile: dirs.push_back(data / "rigs"); break;
      case Target::CameraFile: dirs.push_back(data / "cameras"); break;
      case Target::RenderScenario:
      case Target::ScenarioSet:
      case Target::FileName: break;
    }
  }
  std::vector<fs::path> files;
  for (const auto& d : dirs)
    if (fs::is_directory(d))
      for (const auto& e : fs::directory_iterator(d))
        if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Replay : public ::testing::TestWithParam<Target> {};

TEST_P(Replay, EveryInputLoadsOrIsRefusedWithInputError) {
  const Target t = GetParam();
  const fs::path scratch = fs::temp_directory_path() / "seahold-fuzz-replay";
  int loaded = 0, refused = 0;
  for (const auto& file : inputsOf(t, false)) {
    try {
      const auto verdict = seahold::fuzz::loadInput(t, bytesOf(file), scratch);
      ++(verdict == seahold::fuzz::Verdict::Loaded ? loaded : refused);
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << typeid(e).name() << ": " << e.what();
    } catch (...) {
      ADD_FAILURE() << file << ": a non-standard exception";
    }
  }
  std::printf("[ replay   ] %s: %d loaded, %d refused\n", seahold::fuzz::targetName(t).c_str(), loaded, refused);
  EXPECT_GT(loaded + refused, 0);
}

TEST_P(Replay, ShippedDataFilesLoad) {
  // The data files themselves are valid: the contract is not satisfied by refusing everything.
  const Target t = GetParam();
  if (t == Target::ScenarioSet || t == Target::FileName || t == Target::RenderScenario)
    GTEST_SKIP() << "no data files for this target";
  const fs::path data = fs::path(SEAHOLD_FUZZ_DIR).parent_path().parent_path() / "data";
  const fs::path dir = data / (t == Target::ScenarioFile ? "scenarios" : t == Target::VehicleFile ? "vehicles"
                               : t == Target::RigFile    ? "rigs"
                                                         : "cameras");
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(seahold::fuzz::loadInput(t, bytesOf(e.path()), fs::temp_directory_path() / "seahold-fuzz-replay"),
              seahold::fuzz::Verdict::Loaded)
        << e.path();
}

INSTANTIATE_TEST_SUITE_P(Fuzz, Replay, ::testing::ValuesIn(seahold::fuzz::allTargets()),
                         [](const auto& info) { return seahold::fuzz::targetName(info.param); });

}  // namespace
