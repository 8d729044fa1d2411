// seahold study SCENARIO|--preset NAME --runs N [-j N] --out DIR [--resume|--force]
// N seeded variants of one scenario and the distribution of their figures of merit
// (experiments/study.hpp): results.csv, study.md and figures/study_*.png in DIR.
#include <cstdio>

#include "commands.hpp"
#include "run_folder.hpp"
#include "seahold/core/error.hpp"
#include "seahold/experiments/study.hpp"

namespace seahold::app {

namespace {

struct StudyArgs {
  std::string scenario_file;
  std::string preset;
  std::vector<std::string> sets;
  int runs = 100;
  int jobs = 2;
  std::string out;
  bool resume = false;
  bool force = false;
};

void studyCommand(const StudyArgs& a) {
  experiments::StudySpec spec;
  spec.base = scenarioRequest(a.scenario_file, a.preset, a.sets);
  spec.runs = a.runs;
  spec.jobs = a.jobs;
  spec.stop = &stopRequested();
  spec.resume = a.resume;
  if (a.resume && a.force) throw InputError("command line", "--force", "", "either --resume or --force, not both");
  const std::vector<std::string> files{"sweep.json", "results.csv", "results.partial.csv", "summary.json", "study.md"};
  const FolderLock lock = a.resume ? (prepareRunFolder(a.out), FolderLock(a.out)) : claimFolder(a.out, a.force, "study", files);
  const auto result = experiments::runStudy(spec, a.out);
  std::printf("%s\n", result.brief.c_str());
  if (!result.sweep.interrupted) runPythonScript("plot_study.py", {a.out}, /*missing_python_ok=*/true);
}

}  // namespace

void registerStudyCommand(CLI::App& app) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = app.add_subcommand("study", "Monte-Carlo study: N seeded runs of a scenario and their distribution");
  cmd->add_option("scenario", args->scenario_file, "Scenario YAML file")->check(CLI::ExistingFile);
  cmd->add_option("--preset", args->preset, "Built-in scenario");
  cmd->add_option("--set", args->sets, "Override a key of every run");
  cmd->add_option("--runs", args->runs, "Number of runs (seeds 1..N)")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs")->check(CLI::Range(1, 256));
  cmd->add_option("--out", args->out, "Output folder for results.csv and study.md")->required();
  cmd->add_flag("--resume", args->resume, "Continue the study in DIR: skip the runs already done");
  cmd->add_flag("--force", args->force, "Remove an earlier study's files in DIR first (else it is refused)");
  cmd->callback([args] { studyCommand(*args); });
}

}  // namespace seahold::app
