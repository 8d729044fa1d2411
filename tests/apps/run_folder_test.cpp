// The run folder cannot be turned against the user: a symbolic link planted in it is never
// written through, a scenario name cannot put the folder elsewhere, one process at a time owns a
// folder, an earlier run is refused or (--force) removed, figure scripts run without a shell and
// their failure fails the verb, a video cut by a file-size limit fails the run, and a closed
// stdout does not stop the run from writing its files.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using seahold::testing::CliOptions;
using seahold::testing::describe;
using seahold::testing::freshTempDir;
using seahold::testing::readWhole;
using seahold::testing::runSeahold;

namespace {

// Ideal points, 10 s: a few hundredths of a second.
std::vector<std::string> shortRun(const fs::path& out, std::vector<std::string> more = {}) {
  std::vector<std::string> a{"run", "--preset", "ch6-run1", "--set", "duration=10", "--out", out.string()};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

bool isSymlink(const fs::path& p) { return fs::is_symlink(fs::symlink_status(p)); }

TEST(RunFolder, PlantedSymlinksAreNotFollowed) {
  const fs::path dir = freshTempDir("symlink");
  const fs::path out = dir / "run";
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::create_directories(out);
  // A link under a final name, and one under the name the file is first written to.
  fs::create_symlink(victim, out / "summary.json");
  fs::create_symlink(victim, out / "timeseries.csv.partial");

  const auto refused = runSeahold(shortRun(out));
  ASSERT_TRUE(refused.exited) << describe(refused);
  EXPECT_EQ(refused.exit_code, 2) << describe(refused);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << describe(refused);
  EXPECT_EQ(readWhole(victim), "precious\n");

  const auto forced = runSeahold(shortRun(out, {"--force"}));
  ASSERT_EQ(forced.exit_code, 0) << describe(forced);
  EXPECT_EQ(readWhole(victim), "precious\n") << "a link's target was written";
  for (const char* f : {"summary.json", "timeseries.csv", "features.csv", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / f))) << f;
  }
  EXPECT_FALSE(fs::exists(fs::symlink_status(out / "timeseries.csv.partial")));
  fs::remove_all(dir);
}

TEST(RunFolder, ForceRemovesAPlantedVideoLinkNotItsTarget) {
  const fs::path dir = freshTempDir("symlink-late");
  const fs::path out = dir / "run";
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::create_directories(out);
  fs::create_symlink(victim, out / "camera.mp4");
  const auto r = runSeahold({"run", "--set", "duration=2", "--set", "video=true", "--out", out.string(), "--force"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(readWhole(victim), "precious\n");
  EXPECT_FALSE(isSymlink(out / "camera.mp4"));
  EXPECT_GT(fs::file_size(out / "camera.mp4"), 0u);
  fs::remove_all(dir);
}

TEST(RunFolder, ScenarioNameThatIsNotAFileNameIsRefused) {
  const fs::path dir = freshTempDir("name");
  const fs::path work = dir / "work";
  fs::create_directories(work);
  for (const std::string& name : std::vector<std::string>{"../escape", "a/b", "..", "tab\there"}) {
    const auto r = runSeahold({"run", "--preset", "ch6-run1", "--set", "duration=10", "--set", "name=" + name},
                              CliOptions{.cwd = work});
    ASSERT_TRUE(r.exited) << describe(r);
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << describe(r);
    EXPECT_NE(r.err.find("name"), std::string::npos) << describe(r);
  }
  // Nothing was created outside runs/, and runs/ holds no run.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "work") << e.path();
  for (const auto& e : fs::directory_iterator(work)) EXPECT_EQ(e.path().filename(), "runs") << e.path();
  if (fs::exists(work / "runs")) EXPECT_TRUE(fs::is_empty(work / "runs"));

  // A plain name gives runs/<name>-<timestamp>, twice in the same second two folders.
  for (int i = 0; i < 2; ++i) {
    const auto ok = runSeahold({"run", "--preset", "ch6-run1", "--set", "duration=10", "--set", "name=plain"},
                               CliOptions{.cwd = work});
    ASSERT_EQ(ok.exit_code, 0) << describe(ok);
  }
  int runs = 0;
  for (const auto& e : fs::directory_iterator(work / "runs")) {
    EXPECT_EQ(e.path().filename().string().rfind("plain-", 0), 0u) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "summary.json")) << e.path();
    ++runs;
  }
  EXPECT_EQ(runs, 2);
  fs::remove_all(dir);
}

TEST(RunFolder, SecondProcessOnTheSameFolderIsRefused) {
  const fs::path dir = freshTempDir("lock");
  const fs::path out = dir / "run";
  fs::create_directories(out);
  const int fd = ::open((out / ".seahold.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const auto r = runSeahold(shortRun(out));
  ASSERT_TRUE(r.exited) << describe(r);
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("another"), std::string::npos) << describe(r);
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "scenario.yaml"));
  ::close(fd);  // released: the folder can be used again
  const auto after = runSeahold(shortRun(out));
  EXPECT_EQ(after.exit_code, 0) << describe(after);
  fs::remove_all(dir);
}

TEST(RunFolder, EarlierRunIsRefusedOrRemovedWithForce) {
  const fs::path dir = freshTempDir("rerun");
  const fs::path out = dir / "run";
  // The first run is an image run with a video and figures' folder; the second has neither.
  const auto first = runSeahold({"run", "--set", "duration=2", "--set", "video=true", "--out", out.string()});
  ASSERT_EQ(first.exit_code, 0) << describe(first);
  ASSERT_TRUE(fs::exists(out / "camera.mp4"));
  fs::create_directories(out / "figures");
  std::ofstream(out / "figures" / "old.png") << "x";
  std::ofstream(out / "notes.txt") << "the user's own file\n";
  const std::string first_summary = readWhole(out / "summary.json");

  const auto refused = runSeahold(shortRun(out));
  ASSERT_TRUE(refused.exited) << describe(refused);
  EXPECT_EQ(refused.exit_code, 2) << describe(refused);
  EXPECT_NE(refused.err.find(out.string()), std::string::npos) << "names the folder\n" << describe(refused);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << describe(refused);
  EXPECT_EQ(readWhole(out / "summary.json"), first_summary) << "the earlier run is untouched";

  const auto forced = runSeahold(shortRun(out, {"--force"}));
  ASSERT_EQ(forced.exit_code, 0) << describe(forced);
  EXPECT_FALSE(fs::exists(out / "camera.mp4")) << "a file of the first run is left";
  EXPECT_FALSE(fs::exists(out / "figures"));
  EXPECT_TRUE(fs::exists(out / "notes.txt")) << "only the run's own files are removed";
  const auto summary = nlohmann::json::parse(readWhole(out / "summary.json"));
  EXPECT_NEAR(summary.at("sim_time_s").get<double>(), 10.0, 0.5);
  fs::remove_all(dir);
}

/// A scripts folder beside a data folder (SEAHOLD_DATA_DIR) holding plot_run.py = body.
fs::path fakeScripts(const fs::path& dir, const std::string& body) {
  fs::create_directories(dir / "scripts");
  fs::create_directory_symlink(SEAHOLD_DATA_DIR, dir / "data");
  std::ofstream(dir / "scripts" / "plot_run.py") << body;
  return dir / "data";
}

TEST(Figures, FailingFigureScriptFailsTheVerbWithItsStderr) {
  if (::access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path dir = freshTempDir("figfail");
  const fs::path data =
      fakeScripts(dir, "import sys\nsys.stderr.write('plot_run.py: cannot draw this folder\\n')\nsys.exit(3)\n");
  const auto r = runSeahold(shortRun(dir / "run", {"--figures"}), CliOptions{.env = {{"SEAHOLD_DATA_DIR", data.string()}}});
  ASSERT_TRUE(r.exited) << describe(r);
  EXPECT_NE(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("cannot draw this folder"), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find("status 3"), std::string::npos) << describe(r);
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json")) << "the run's data files are complete";
  fs::remove_all(dir);
}

TEST(Figures, ScriptGetsTheFolderAsOneArgumentWithoutAShell) {
  if (::access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/python3";
  const fs::path dir = freshTempDir("fignoshell");
  const fs::path data = fakeScripts(
      dir, "import os, sys\nopen(os.path.join(sys.argv[1], 'args.txt'), 'w').write('%d:%s' % (len(sys.argv) - 1, sys.argv[1]))\n");
  // Quotes, spaces and a command substitution: a shell would split it and run `touch`.
  const fs::path out = dir / "it's a \"run\" $(touch pwned)";
  const auto r = runSeahold(shortRun(out, {"--figures"}),
                            CliOptions{.cwd = dir, .env = {{"SEAHOLD_DATA_DIR", data.string()}}});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_FALSE(fs::exists(dir / "pwned")) << "the folder name went through a shell";
  ASSERT_TRUE(fs::exists(out / "args.txt")) << describe(r);
  EXPECT_EQ(readWhole(out / "args.txt"), "1:" + out.string()) << "one argument, unchanged";
  fs::remove_all(dir);
}

TEST(Video, FileSizeLimitFailsTheRunAndLeavesNoCameraMp4) {
  const fs::path dir = freshTempDir("video");
  // 10 s of images: timeseries.csv ~16 kB, features.csv ~38 kB, camera.mp4 ~0.9 MB.
  const std::vector<std::string> args{"run", "--set", "duration=10", "--set", "video=true", "--out"};
  auto with = [&](const fs::path& out) {
    auto a = args;
    a.push_back(out.string());
    return a;
  };
  const auto whole = runSeahold(with(dir / "whole"));
  ASSERT_EQ(whole.exit_code, 0) << describe(whole);
  ASSERT_GT(fs::file_size(dir / "whole" / "camera.mp4"), 200u * 1024) << "the limit below must cut the video";
  ASSERT_LT(fs::file_size(dir / "whole" / "features.csv"), 200u * 1024) << "... and only the video";

  const auto cut = runSeahold(with(dir / "cut"), CliOptions{.file_size_limit_bytes = 200 * 1024});
  ASSERT_TRUE(cut.exited) << describe(cut);
  EXPECT_NE(cut.exit_code, 0) << describe(cut);
  EXPECT_NE(cut.err.find("camera"), std::string::npos) << describe(cut);
  EXPECT_FALSE(fs::exists(dir / "cut" / "camera.mp4")) << "a truncated video that looks complete";
  EXPECT_FALSE(fs::exists(dir / "cut" / "summary.json")) << "the run failed";
  fs::remove_all(dir);
}

TEST(Stdout, ClosedStdoutStillWritesTheRunFiles) {
  const fs::path dir = freshTempDir("sigpipe");
  const auto r = runSeahold(shortRun(dir / "run"), CliOptions{.stdout_closed_pipe = true});
  ASSERT_TRUE(r.exited) << "ended by signal " << r.signal << "\n" << describe(r);
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "run" / "timeseries.csv"));
  fs::remove_all(dir);
}

}  // namespace
