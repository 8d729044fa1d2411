// seahold: station keeping of an underwater vehicle by visual servoing.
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
extern "C" void onSignal(int) { g_stop.store(true); }
}  // namespace

const std::atomic<bool>& stopRequested() { return g_stop; }

}  // namespace seahold::app

int main(int argc, char** argv) {
  using namespace seahold;
  std::signal(SIGINT, app::onSignal);
  std::signal(SIGTERM, app::onSignal);
  spdlog::set_pattern("%v");

  CLI::App cli{"seahold: keeps an underwater vehicle on station with one down-looking camera"};
  cli.require_subcommand(1);
  app::registerRunCommand(cli);
  app::registerPresetsCommand(cli);
  app::registerSweepCommand(cli);
  app::registerReproduceCommand(cli);
  app::registerRenderCommand(cli);
  app::registerTrackCommand(cli);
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
