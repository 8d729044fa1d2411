// seahold run [SCENARIO.yaml] [--preset NAME] [--set key=value ...] [--out DIR] [--force] [--figures] [--mcap]
// The run holds an exclusive lock on its folder; a folder that holds an earlier run is refused
// unless --force, which removes that run's files first (run_folder.hpp).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "commands.hpp"
#include "run_folder.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/sim/run.hpp"

namespace seahold::app {

namespace {

constexpr const char* kDefaultPreset = "angus-2.5d-images";

struct RunArgs {
  std::string scenario_file;
  std::string preset;
  std::vector<std::string> sets;
  std::string out;
  bool figures = false;
  bool force = false;
  bool mcap = false;
};

void runCommand(const RunArgs& a) {
  const io::ScenarioRequest req = scenarioRequest(a.scenario_file, a.preset, a.sets, kDefaultPreset);
  const io::Scenario sc = io::loadScenario(req);

  const std::string source = a.scenario_file.empty() ? "preset " + *req.preset : a.scenario_file;
  const std::filesystem::path out =
      a.out.empty() ? createDefaultRunFolder(sc.name, source) : std::filesystem::path(a.out);
  const FolderLock lock = claimFolder(out, a.force, "run");
  std::printf("seahold run: %s — %s\n  writing %s\n", sc.name.c_str(), sc.description.c_str(), out.c_str());

  sim::RunOptions opt;
  opt.out_dir = out;
  opt.stop = &stopRequested();
  opt.mcap = a.mcap;
  if (::isatty(::fileno(stderr))) {
    opt.progress = [](double t, double duration) {
      std::fprintf(stderr, "\r  t = %7.1f / %.0f s", t, duration);
      std::fflush(stderr);
    };
  }
  const sim::Outcome o = sim::runScenario(sc, opt);
  if (opt.progress) std::fprintf(stderr, "\r%40s\r", "");
  std::printf("  %s\n", o.briefReport().c_str());
  if (a.figures) drawRunFigures(out);
}

}  // namespace

void registerRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run one closed-loop station-keeping simulation");
  cmd->add_option("scenario", args->scenario_file, "Scenario YAML file (default: the default preset)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--preset", args->preset, "Built-in scenario to run (see `seahold presets`)");
  cmd->add_option("--set", args->sets, "Override a key with a YAML value, e.g. --set control.Ts=0.1")
      ->allow_extra_args(false);
  cmd->add_option("--out", args->out, "Run folder (default runs/<scenario>-<timestamp>)");
  cmd->add_flag("--force", args->force, "Remove the files of an earlier run in --out first (else it is refused)");
  cmd->add_flag("--mcap", args->mcap, "Also write run.mcap (Foxglove's MCAP log) beside the CSVs");
  cmd->add_flag("--figures", args->figures, "Draw figures/*.png (needs /usr/bin/python3 with matplotlib)");
  cmd->callback([args] { runCommand(*args); });
}

void registerPresetsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("presets", "List the built-in scenarios");
  cmd->callback([] {
    for (const auto& [name, description] : io::listPresets())
      std::printf("%-28s %s\n", name.c_str(), description.c_str());
  });
}

}  // namespace seahold::app
