// seahold sweep SCENARIO|--preset NAME --grid key=start:stop:step ... [-j N] --out DIR [--resume]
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
  prepareRunFolder(a.out);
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
                "Skip the runs already in DIR/results.csv (same grid), run the rest, write the union");
  cmd->callback([args] { sweepCommand(*args); });
}

}  // namespace seahold::app
