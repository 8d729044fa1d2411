#include "run_folder.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "seahold/core/error.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/data_paths.hpp"

extern char** environ;

namespace seahold::app {

io::ScenarioRequest scenarioRequest(const std::string& file, const std::string& preset,
                                    const std::vector<std::string>& sets, const std::string& default_preset) {
  io::ScenarioRequest req;
  if (!file.empty()) req.file = file;
  else if (!preset.empty()) req.preset = preset;
  else if (!default_preset.empty()) req.preset = default_preset;
  else throw InputError("command line", "scenario", "", "a scenario file or --preset NAME");
  req.sets = sets;
  return req;
}

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kMaxNameBytes = 128;
const char* const kRunFiles[] = {"scenario.yaml", "timeseries.csv", "features.csv", "summary.json", "camera.mp4", "run.mcap",
                                 "figures"};
}  // namespace

void checkNameComponent(const std::string& name, const std::string& source, const std::string& key) {
  const bool control = std::any_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
  if (name.empty() || name.size() > kMaxNameBytes || control || name.find('/') != std::string::npos ||
      name.find('\\') != std::string::npos || name.find("..") != std::string::npos)
    throw InputError(source, key, name,
                     "a name that can be one file-name component of the run folder (1 to 128 characters, "
                     "no '/', '\\', '..' or control characters), or give the folder with --out");
}

fs::path createDefaultRunFolder(const std::string& name, const std::string& source) {
  checkNameComponent(name, source, "name");
  std::error_code ec;
  fs::create_directories("runs", ec);
  if (ec) throw io::IoError("cannot create the folder runs: " + ec.message());
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  ::localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const std::string base = "runs/" + name + "-" + stamp;
  for (int k = 1; k <= 100; ++k) {
    const std::string dir = k == 1 ? base : base + "-" + std::to_string(k);
    if (::mkdir(dir.c_str(), 0755) == 0) return dir;
    if (errno != EEXIST) throw io::IoError("cannot create the output folder " + dir + ": " + std::strerror(errno));
  }
  throw io::IoError("cannot create the output folder " + base + ": 100 folders of that name exist already");
}

void prepareRunFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw io::IoError("cannot create the output folder " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir)) throw io::IoError("the output folder " + dir.string() + " is not a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw io::IoError("the output folder " + dir.string() + " is not writable");
}

FolderLock::FolderLock(const fs::path& dir) {
  const fs::path file = dir / ".seahold.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) throw io::IoError("cannot create the lock file " + file.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError("command line", "--out", dir.string(),
                       "a folder no other seahold process is using (another one holds " + file.string() + ")");
    throw io::IoError("cannot lock " + file.string() + ": " + std::strerror(err));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (unlinking it would race)
}

std::vector<fs::path> earlierRunFiles(const fs::path& dir, const std::vector<std::string>& extra) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool known = std::find(std::begin(kRunFiles), std::end(kRunFiles), name) != std::end(kRunFiles) ||
                       std::find(extra.begin(), extra.end(), name) != extra.end();
    const bool partial = name.ends_with(".partial") || name.find(".partial.") != std::string::npos;
    if (known || partial) found.push_back(entry.path());
  }
  if (ec) throw io::IoError("cannot list the output folder " + dir.string() + ": " + ec.message());
  std::sort(found.begin(), found.end());
  return found;
}

FolderLock claimFolder(const fs::path& dir, bool force, const std::string& what, const std::vector<std::string>& extra) {
  prepareRunFolder(dir);
  FolderLock lock(dir);
  const auto earlier = earlierRunFiles(dir, extra);
  if (earlier.empty()) return lock;
  if (!force) {
    std::string names;
    for (std::size_t i = 0; i < earlier.size() && i < 4; ++i)
      names += (i ? ", " : "") + earlier[i].filename().string();
    if (earlier.size() > 4) names += ", ...";
    throw InputError("command line", "--out", dir.string(),
                     "a folder without an earlier " + what + " (it holds " + names +
                         "): choose another --out, or add --force to remove the earlier " + what + "'s files first");
  }
  for (const auto& p : earlier) {
    std::error_code ec;
    fs::remove_all(p, ec);  // a symbolic link is removed itself, its target is not touched
    if (ec) throw io::IoError("cannot remove " + p.string() + " (--force): " + ec.message());
  }
  return lock;
}

bool runPythonScript(const std::string& script, const std::vector<std::string>& args, bool missing_python_ok) {
  const fs::path path = io::dataDir().parent_path() / "scripts" / script;
  const char* python = "/usr/bin/python3";
  if (::access(python, X_OK) != 0) {
    const std::string why = std::string(python) + " not found: install python3-matplotlib (scripts/setup.sh) for figures";
    if (!missing_python_ok) throw io::IoError(why);
    std::fprintf(stderr, "seahold: %s\n", why.c_str());
    return false;
  }
  std::vector<std::string> argv_s{python, path.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);

  int pipe_fd[2];
  if (::pipe2(pipe_fd, O_CLOEXEC) != 0) throw io::IoError(std::string("cannot start ") + script + ": " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDERR_FILENO);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, python, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fd[1]);
  if (rc != 0) {
    ::close(pipe_fd[0]);
    throw io::IoError(std::string("cannot start ") + python + " " + path.string() + ": " + std::strerror(rc));
  }
  // Forward the script's stderr as it comes, and keep it for the message.
  std::string err;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(pipe_fd[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    std::fwrite(buf, 1, static_cast<std::size_t>(n), stderr);
    err.append(buf, static_cast<std::size_t>(n));
  }
  ::close(pipe_fd[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                            : "was killed by signal " + std::to_string(WTERMSIG(status));
  while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
  if (err.size() > 2000) err = "..." + err.substr(err.size() - 2000);
  throw io::IoError("figures: " + path.string() + " " + how + (err.empty() ? "" : ": " + err));
}

void drawRunFigures(const fs::path& dir) { runPythonScript("plot_run.py", {dir.string()}); }

}  // namespace seahold::app
