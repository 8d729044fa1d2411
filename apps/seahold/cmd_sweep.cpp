// seahold sweep SCENARIO|--preset NAME --grid key=start:stop:step ... [-j N] --out DIR [--resume|--force]
// The sweep holds an exclusive lock on DIR. A folder that holds an earlier sweep is refused unless
// --resume (continue the same sweep) or --force (remove its files and start again).
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "run_folder.hpp"
#include "seahold/core/error.hpp"
#include "seahold/experiments/sweep.hpp"
#include "seahold/io/atomic_file.hpp"

namespace seahold::app {

namespace {

struct SweepArgs {
  std::string scenario_file;
  std::string preset;
  std::vector<std::string> grid;
  std::vector<std::string> sets;
  int jobs = 2;
  std::string out;
  bool resume = false;
  bool force = false;
};

void sweepCommand(const SweepArgs& a) {
  experiments::SweepSpec spec;
  if (!a.scenario_file.empty()) spec.base.file = a.scenario_file;
  else if (!a.preset.empty()) spec.base.preset = a.preset;
  else throw InputError("command line", "scenario", "", "a scenario file or --preset NAME");
  spec.base.sets = a.sets;
  for (const auto& g : a.grid) spec.axes.push_back(experiments::parseGridAxis(g));
  spec.jobs = a.jobs;
  spec.stop = &stopRequested();
  spec.resume = a.resume;
  if (a.resume && a.force) throw InputError("command line", "--force", "", "either --resume or --force, not both");
  // The sweep's own files; with --resume they are the sweep to continue, not an earlier one.
  const std::vector<std::string> sweep_files{"sweep.json", "results.csv", "results.partial.csv", "summary.json"};
  const FolderLock lock = a.resume ? (prepareRunFolder(a.out), FolderLock(a.out))
                                   : claimFolder(a.out, a.force, "sweep", sweep_files);
  const auto result = experiments::runSweep(spec, a.out);
  std::printf("%s\n", result.brief.c_str());
}

}  // namespace

void registerSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a grid of scenario variants in parallel");
  cmd->add_option("scenario", args->scenario_file, "Base scenario YAML file")->check(CLI::ExistingFile);
  cmd->add_option("--preset", args->preset, "Base built-in scenario");
  cmd->add_option("--grid", args->grid, "key=start:stop:step (stop included), e.g. current.0=0:-1.0:-0.1")
      ->required();
  cmd->add_option("--set", args->sets, "Override a key of every run");
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs")->check(CLI::Range(1, 256));
  cmd->add_option("--out", args->out, "Output folder for results.csv and summary.json")->required();
  cmd->add_flag("--resume", args->resume,
                "Continue the sweep in DIR (same scenario, --set values and grid): skip the runs already done");
  cmd->add_flag("--force", args->force, "Remove an earlier sweep's files in DIR first (else it is refused)");
  cmd->callback([args] { sweepCommand(*args); });
}

}  // namespace seahold::app
