// seahold sweep SCENARIO|--preset NAME --grid key=start:stop:step ... [-j N] [--shard k/N] [--mpi]
//              --out DIR [--resume|--force]
// seahold sweep merge PART... --out DIR [--force]
// The sweep holds an exclusive lock on DIR. A folder that holds an earlier sweep is refused unless
// --resume (continue the same sweep) or --force (remove its files and start again).
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mpi_sweep.hpp"
#include "run_folder.hpp"
#include "seahold/core/error.hpp"
#include "seahold/experiments/sweep.hpp"
#include "seahold/experiments/sweep_merge.hpp"
#include "seahold/io/atomic_file.hpp"

namespace seahold::app {

namespace {

// The sweep's own files; with --resume they are the sweep to continue, not an earlier one.
const std::vector<std::string> kSweepFiles{"sweep.json", "results.csv", "results.partial.csv", "summary.json"};

struct SweepArgs {
  std::string scenario_file;
  std::string preset;
  std::vector<std::string> grid;
  std::vector<std::string> sets;
  int jobs = 2;
  std::string shard;
  bool mpi = false;
  std::string out;
  bool resume = false;
  bool force = false;
};

struct MergeArgs {
  std::vector<std::string> parts;
  std::string out;
  bool force = false;
};

/// "k/N" with 0 <= k < N.
void parseShard(const std::string& text, experiments::SweepSpec& spec) {
  const auto slash = text.find('/');
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument(text);
    spec.shard_index = std::stoi(text.substr(0, slash), &a);
    spec.shard_count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw InputError("command line", "--shard", text, "k/N, e.g. 0/4 (the points i = k mod N)");
  }
  if (spec.shard_count < 1 || spec.shard_index < 0 || spec.shard_index >= spec.shard_count)
    throw InputError("command line", "--shard", text, "k/N with 0 <= k < N");
}

void sweepCommand(const SweepArgs& a) {
  experiments::SweepSpec spec;
  spec.base = scenarioRequest(a.scenario_file, a.preset, a.sets);
  if (a.grid.empty()) throw InputError("command line", "--grid", "", "at least one --grid key=start:stop:step");
  if (a.out.empty()) throw InputError("command line", "--out", "", "an output folder (--out DIR)");
  for (const auto& g : a.grid) spec.axes.push_back(experiments::parseGridAxis(g));
  spec.jobs = a.jobs;
  spec.stop = &stopRequested();
  spec.resume = a.resume;
  if (!a.shard.empty()) parseShard(a.shard, spec);
  if (a.resume && a.force) throw InputError("command line", "--force", "", "either --resume or --force, not both");
  auto claim = [&] {
    return a.resume ? (prepareRunFolder(a.out), FolderLock(a.out)) : claimFolder(a.out, a.force, "sweep", kSweepFiles);
  };
  if (a.mpi) {
    const auto result = runMpiSweep(spec, a.out, claim);
    if (result) std::printf("%s\n", result->brief.c_str());
    return;
  }
  const FolderLock lock = claim();
  const auto result = experiments::runSweep(spec, a.out);
  std::printf("%s\n", result.brief.c_str());
}

void mergeCommand(const MergeArgs& a) {
  std::vector<std::filesystem::path> parts(a.parts.begin(), a.parts.end());
  std::error_code ec;
  for (const auto& p : parts)
    if (std::filesystem::equivalent(p, a.out, ec))
      throw InputError("command line", "--out", a.out, "a folder that is not one of the parts");
  const FolderLock lock = claimFolder(a.out, a.force, "sweep", kSweepFiles);
  const auto result = experiments::mergeSweepParts(parts, a.out);
  std::printf("%s\n", result.brief.c_str());
}

}  // namespace

void registerSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a grid of scenario variants in parallel");
  cmd->add_option("scenario", args->scenario_file, "Base scenario YAML file")->check(CLI::ExistingFile);
  cmd->add_option("--preset", args->preset, "Base built-in scenario");
  cmd->add_option("--grid", args->grid, "key=start:stop:step (stop included), e.g. current.0=0:-1.0:-0.1");
  cmd->add_option("--set", args->sets, "Override a key of every run");
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs (per MPI rank with --mpi)")->check(CLI::Range(1, 256));
  cmd->add_option("--shard", args->shard,
                  "k/N: run only the grid points i = k (mod N), for `seahold sweep merge` (e.g. a Slurm array)");
  cmd->add_flag("--mpi", args->mpi,
                "Spread the runs over the ranks of an MPI job: mpirun -np N --bind-to none seahold sweep ... --mpi");
  cmd->add_option("--out", args->out, "Output folder for results.csv and summary.json");
  cmd->add_flag("--resume", args->resume,
                "Continue the sweep in DIR (same scenario, --set values and grid): skip the runs already done");
  cmd->add_flag("--force", args->force, "Remove an earlier sweep's files in DIR first (else it is refused)");

  auto margs = std::make_shared<MergeArgs>();
  CLI::App* merge = cmd->add_subcommand("merge", "Merge the parts of a sweep run with --shard k/N into one sweep");
  merge->add_option("parts", margs->parts, "The part folders (--out of each shard)")->required();
  merge->add_option("--out", margs->out, "Output folder for the merged results.csv and summary.json")->required();
  merge->add_flag("--force", margs->force, "Remove an earlier sweep's files in DIR first (else it is refused)");
  merge->callback([margs] { mergeCommand(*margs); });
  cmd->callback([args, cmd] {
    if (cmd->got_subcommand("merge")) return;
    sweepCommand(*args);
  });
}

}  // namespace seahold::app
