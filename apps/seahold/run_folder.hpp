#pragma once
// Run folders: naming, claiming (lock, refusal or clean-up of an earlier run) and figures; and the
// scenario a command names.
#include <filesystem>
#include <string>
#include <vector>

#include "seahold/io/scenario.hpp"

namespace seahold::app {

/// The scenario a command names: its scenario file, else --preset, else default_preset (empty:
/// refused with InputError, exit 2, "a scenario file or --preset NAME"); then its --set expressions.
io::ScenarioRequest scenarioRequest(const std::string& file, const std::string& preset,
                                    const std::vector<std::string>& sets, const std::string& default_preset = "");

/// Throws InputError (exit 2) unless name can be one file-name component: 1 to 128 bytes, no
/// '/', '\', "..", NUL or other control characters. `source` names where it came from.
void checkNameComponent(const std::string& name, const std::string& source, const std::string& key);

/// Creates runs/<name>-<YYYYmmdd-HHMMSS> under the current directory (a "-2", "-3"... suffix when
/// a folder of that name exists already) and returns it. The name is checked first
/// (checkNameComponent).
std::filesystem::path createDefaultRunFolder(const std::string& name, const std::string& source);

/// Creates the folder (and parents); throws io::IoError with the reason when it cannot, or
/// when the folder is not writable.
void prepareRunFolder(const std::filesystem::path& dir);

/// An exclusive lock on a folder for the life of the object: flock(2) on DIR/.seahold.lock.
/// A second process on the same folder is refused with InputError (exit 2).
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// The entries of dir that belong to an earlier run (the run folder's files: scenario.yaml,
/// timeseries.csv, features.csv, summary.json, camera.mp4, figures/ and any *.partial file),
/// plus those of `extra` that exist. Symbolic links count (by their own name).
std::vector<std::filesystem::path> earlierRunFiles(const std::filesystem::path& dir,
                                                   const std::vector<std::string>& extra = {});

/// Creates dir, locks it and makes sure it holds no earlier run: with force the earlier run's
/// files are removed (links themselves, never their targets), without it InputError (exit 2)
/// naming the folder and suggesting --force. `what` names the kind ("run", "sweep").
FolderLock claimFolder(const std::filesystem::path& dir, bool force, const std::string& what,
                       const std::vector<std::string>& extra = {});

/// Runs scripts/<script> under /usr/bin/python3 with the arguments (an argument vector, no
/// shell), waits, forwards its stderr. Throws io::IoError with the script's stderr when it
/// fails, or when python3 is missing and !missing_python_ok (then it prints why and returns
/// false). Returns true when the script ran and succeeded.
bool runPythonScript(const std::string& script, const std::vector<std::string>& args, bool missing_python_ok = false);

/// Runs scripts/plot_run.py on a run folder (figures/*.png); throws io::IoError when it fails.
void drawRunFigures(const std::filesystem::path& dir);

}  // namespace seahold::app
