#pragma once
// The verbs of the seahold command-line tool, one file each. Each register function adds its
// subcommand to the app; the callbacks throw seahold::InputError for bad input (exit code 2).
#include <atomic>

#include <CLI/CLI.hpp>

namespace seahold::app {

/// Set by SIGINT / SIGTERM; long-running verbs stop cleanly when it turns true.
const std::atomic<bool>& stopRequested();

void registerRunCommand(CLI::App& app);
void registerPresetsCommand(CLI::App& app);
void registerSweepCommand(CLI::App& app);
void registerStudyCommand(CLI::App& app);
void registerReproduceCommand(CLI::App& app);
void registerRenderCommand(CLI::App& app);
void registerTrackCommand(CLI::App& app);
void registerSitlCommand(CLI::App& app);

}  // namespace seahold::app
