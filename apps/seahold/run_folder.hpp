#pragma once
// Run folders: naming, creation and figures.
#include <filesystem>
#include <string>

namespace seahold::app {

/// runs/<name>-<YYYYmmdd-HHMMSS> under the current directory.
std::filesystem::path defaultRunFolder(const std::string& name);

/// Creates the folder (and parents); throws io::IoError with the reason when it cannot, or
/// when the folder is not writable.
void prepareRunFolder(const std::filesystem::path& dir);

/// Runs scripts/plot_run.py on a run folder; prints why when python3/matplotlib is missing.
/// Returns false on failure (figures are optional: the run's data files are already complete).
bool drawRunFigures(const std::filesystem::path& dir);

/// Runs a repository script under /usr/bin/python3 with arguments; false on failure.
bool runPythonScript(const std::string& script, const std::string& args);

}  // namespace seahold::app
