// seahold: station keeping of an underwater vehicle by visual servoing.
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "seahold/core/error.hpp"
#include "seahold/io/atomic_file.hpp"

namespace seahold::app {

namespace {
std::atomic<bool> g_stop{false};
// The first SIGINT/SIGTERM asks the verb to stop cleanly (the loops check the flag every control
// period and every sweep point); a second one ends the process at once.
extern "C" void onSignal(int) {
  if (g_stop.exchange(true)) ::_exit(130);
}

void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  // A closed stdout (`seahold run | head -1`) must not kill the run before it has written its
  // files: writes to it fail with EPIPE instead, and the terminal output is only a report.
  std::signal(SIGPIPE, SIG_IGN);
  // A file-size limit is reported as a write error (io::IoError), not a SIGXFSZ kill.
  std::signal(SIGXFSZ, SIG_IGN);
}
}  // namespace

const std::atomic<bool>& stopRequested() { return g_stop; }

}  // namespace seahold::app

int main(int argc, char** argv) {
  using namespace seahold;
  app::installSignalHandlers();
  spdlog::set_pattern("%v");

  CLI::App cli{"seahold: keeps an underwater vehicle on station with one down-looking camera"};
  cli.require_subcommand(1);
  app::registerRunCommand(cli);
  app::registerPresetsCommand(cli);
  app::registerSweepCommand(cli);
  app::registerStudyCommand(cli);
  app::registerReproduceCommand(cli);
  app::registerRenderCommand(cli);
  app::registerTrackCommand(cli);
  app::registerSitlCommand(cli);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "seahold: error: %s\n", e.what());
    return 2;
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "seahold: cannot write results: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seahold: internal error: %s\n", e.what());
    return 4;
  }
  return app::stopRequested() ? 130 : 0;
}
