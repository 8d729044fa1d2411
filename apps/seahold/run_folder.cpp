#include "run_folder.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "seahold/io/atomic_file.hpp"
#include "seahold/io/data_paths.hpp"

namespace seahold::app {

namespace fs = std::filesystem;

fs::path defaultRunFolder(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return fs::path("runs") / (name + "-" + stamp);
}

void prepareRunFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw io::IoError("cannot create the output folder " + dir.string() + ": " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0)
    throw io::IoError("the output folder " + dir.string() + " is not writable");
}

bool runPythonScript(const std::string& script, const std::string& args) {
  const fs::path path = io::dataDir().parent_path() / "scripts" / script;
  const char* python = "/usr/bin/python3";
  if (::access(python, X_OK) != 0) {
    std::fprintf(stderr, "seahold: %s not found: install python3-matplotlib (scripts/setup.sh) for figures\n", python);
    return false;
  }
  const std::string cmd = std::string(python) + " '" + path.string() + "' " + args;
  const int rc = std::system(cmd.c_str());
  if (rc != 0) std::fprintf(stderr, "seahold: %s failed (exit %d)\n", script.c_str(), rc);
  return rc == 0;
}

bool drawRunFigures(const fs::path& dir) { return runPythonScript("plot_run.py", "'" + dir.string() + "'"); }

}  // namespace seahold::app
