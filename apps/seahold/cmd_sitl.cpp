// seahold sitl [SCENARIO.yaml] [--preset NAME] [--set key=value ...] [--port 9002] [--bind ADDR]
//              [--mavlink HOST:PORT|off] [--max-frames N] [--timeout S] [--out DIR [--force] [--mcap]]
// ArduPilot's SITL JSON physics backend for the scenario's vehicle, with seahold's visual
// position estimate sent to the autopilot as MAVLink (sitl/server.hpp). Ends on SIGINT/SIGTERM,
// --max-frames or --timeout, and prints what it counted.
#include <cstdio>

#include <fmt/format.h>

#include "commands.hpp"
#include "run_folder.hpp"
#include "seahold/core/error.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/sitl/server.hpp"

namespace seahold::app {

namespace {

struct SitlArgs {
  std::string scenario_file;
  std::string preset;
  std::vector<std::string> sets;
  int port = sitl::kDefaultPhysicsPort;
  std::string bind = "0.0.0.0";
  std::string mavlink = "127.0.0.1:" + std::to_string(sitl::kDefaultMavlinkPort);
  std::uint64_t max_frames = 0;
  double timeout = 0.0;
  std::string out;
  bool force = false;
  bool mcap = false;
};

void sitlCommand(const SitlArgs& a) {
  const io::Scenario sc = io::loadScenario(scenarioRequest(a.scenario_file, a.preset, a.sets, "angus-2.5d-images"));

  sitl::SitlOptions opt;
  const auto listen = sitl::parseEndpoint(a.bind + ":" + std::to_string(a.port));
  if (!listen) throw InputError("command line", "--bind", a.bind, "a numeric IPv4 address, e.g. 0.0.0.0 or 127.0.0.1");
  opt.listen = *listen;
  if (a.mavlink == "off") {
    opt.mavlink.reset();
  } else {
    opt.mavlink = sitl::parseEndpoint(a.mavlink);
    if (!opt.mavlink) throw InputError("command line", "--mavlink", a.mavlink, "HOST:PORT with a numeric IPv4 host, or off");
  }
  if (!(a.timeout >= 0) || a.timeout > 1e6) throw InputError("command line", "--timeout", fmt::format("{}", a.timeout), "seconds in [0, 1e6]");
  opt.max_frames = a.max_frames;
  opt.timeout_s = a.timeout;
  opt.stop = &stopRequested();
  if (a.mcap && a.out.empty()) throw InputError("command line", "--mcap", "(no --out)", "an --out folder for run.mcap");
  if (sc.control.attitude_hold)
    throw InputError(sc.name, "control.attitude_hold", "(set)",
                     "null for sitl: the autopilot in the loop (ArduSub) runs its own attitude loop");
  std::optional<FolderLock> lock;
  if (!a.out.empty()) {
    lock.emplace(claimFolder(a.out, a.force, "sitl"));
    io::writeFileAtomically(std::filesystem::path(a.out) / "scenario.yaml", sc.resolved_yaml);
    opt.out_dir = a.out;
    opt.mcap = a.mcap;
  }
  opt.on_listening = [&](std::uint16_t port) {
    std::printf("seahold sitl: %s — listening for ArduPilot's JSON servo packets on %s:%u, MAVLink to %s\n",
                sc.name.c_str(), opt.listen.host.c_str(), port, opt.mavlink ? opt.mavlink->text().c_str() : "off");
    std::fflush(stdout);
  };
  const sitl::SitlStats s = sitl::runSitl(sc, opt);
  std::printf("  stopped: %s\n  %llu frames stepped (%.3f s of physics), %llu replies, %llu duplicates, %llu lost, "
              "%llu resets\n  ignored: %llu malformed (%llu short, %llu wrong magic, %llu oversized, %llu frame_rate 0), "
              "%llu out-of-range PWM\n  camera: %llu images, %llu estimates, %llu MAVLink packets sent\n",
              s.stop_reason.c_str(), (unsigned long long)s.frames, s.sim_time_s, (unsigned long long)s.replies,
              (unsigned long long)s.duplicates, (unsigned long long)s.lost, (unsigned long long)s.resets,
              (unsigned long long)s.malformed(), (unsigned long long)s.too_short, (unsigned long long)s.wrong_magic,
              (unsigned long long)s.oversized, (unsigned long long)s.zero_frame_rate, (unsigned long long)s.out_of_range,
              (unsigned long long)s.images, (unsigned long long)s.estimates, (unsigned long long)s.mavlink_packets);
}

}  // namespace

void registerSitlCommand(CLI::App& app) {
  auto args = std::make_shared<SitlArgs>();
  CLI::App* cmd = app.add_subcommand("sitl", "Be ArduPilot SITL's JSON physics backend, with seahold's visual position as MAVLink");
  cmd->add_option("scenario", args->scenario_file, "Scenario YAML file (default: the default preset)")->check(CLI::ExistingFile);
  cmd->add_option("--preset", args->preset, "Built-in scenario (see `seahold presets`)");
  cmd->add_option("--set", args->sets, "Override a key with a YAML value")->allow_extra_args(false);
  cmd->add_option("--port", args->port, "UDP port for ArduPilot's servo packets")->check(CLI::Range(1, 65535));
  cmd->add_option("--bind", args->bind, "Address to listen on (numeric IPv4)");
  cmd->add_option("--mavlink", args->mavlink, "Where VISION_POSITION_ESTIMATE/DELTA go: HOST:PORT, or off");
  cmd->add_option("--max-frames", args->max_frames, "Stop after this many frames (0: no limit)");
  cmd->add_option("--timeout", args->timeout, "Stop after this many seconds without a packet (0: never)");
  cmd->add_option("--out", args->out, "Folder for scenario.yaml and timeseries.csv (one row per camera period)");
  cmd->add_flag("--force", args->force, "Remove the files of an earlier run in --out first");
  cmd->add_flag("--mcap", args->mcap, "Also write run.mcap into --out");
  cmd->callback([args] { sitlCommand(*args); });
}

}  // namespace seahold::app
