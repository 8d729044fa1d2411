// seahold reproduce ch6 --out DIR
#include <cstdio>

#include "commands.hpp"
#include "run_folder.hpp"
#include "seahold/core/error.hpp"
#include "seahold/experiments/ch6.hpp"

namespace seahold::app {

namespace {
struct ReproduceArgs {
  std::string chapter;
  std::string out = "docs";
  int jobs = 2;
  bool quick = false;
};

void reproduceCommand(const ReproduceArgs& a) {
  prepareRunFolder(a.out);
  if (a.chapter == "ch6" || a.chapter == "all") {
    experiments::Ch6Options opt{.out_dir = a.out, .jobs = a.jobs, .quick = a.quick, .stop = &stopRequested()};
    const auto report = experiments::reproduceCh6(opt);
    std::printf("%s\n", report.brief.c_str());
    runPythonScript("plot_ch6.py", "'" + std::string(a.out) + "'");
  } else {
    throw InputError("command line", "chapter", a.chapter, "ch6 or all");
  }
}
}  // namespace

void registerReproduceCommand(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand("reproduce", "Re-run a chapter's experiments and write its report");
  cmd->add_option("chapter", args->chapter, "ch6 | all")->required();
  cmd->add_option("--out", args->out, "Output folder for report.md, figures/ and runs/");
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs")->check(CLI::Range(1, 256));
  cmd->add_flag("--quick", args->quick, "Shorter runs and coarser sweeps (a smoke test, not the report)");
  cmd->callback([args] { reproduceCommand(*args); });
}

}  // namespace seahold::app
