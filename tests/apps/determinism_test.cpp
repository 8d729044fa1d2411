// Determinism and resumption at the CLI: a sweep gives byte-identical results.csv with -j 1
// and -j 2; two runs of one scenario give byte-identical timeseries.csv; `sweep --resume`
// skips the runs already in the folder's results.partial.csv and completes the sweep, identical
// to a full sweep.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using seahold::testing::describe;
using seahold::testing::freshTempDir;
using seahold::testing::readWhole;
using seahold::testing::runSeahold;

namespace {

const std::vector<std::string> kSweep = {"sweep", "--preset", "ch6-run1", "--grid", "current.0=0:-0.4:-0.2",
                                         "--grid", "noise.sigma_pix=0,2", "--set", "duration=60"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

TEST(Determinism, SweepResultsIdenticalWithOneAndTwoJobs) {
  const fs::path dir = freshTempDir("det-sweep");
  const auto r1 = runSeahold(with(kSweep, {"-j", "1", "--out", (dir / "j1").string()}));
  const auto r2 = runSeahold(with(kSweep, {"-j", "2", "--out", (dir / "j2").string()}));
  ASSERT_EQ(r1.exit_code, 0) << describe(r1);
  ASSERT_EQ(r2.exit_code, 0) << describe(r2);
  const std::string a = readWhole(dir / "j1" / "results.csv"), b = readWhole(dir / "j2" / "results.csv");
  EXPECT_EQ(lines(a).size(), 7u) << "a header and 3 x 2 runs";
  EXPECT_EQ(a, b);
  fs::remove_all(dir);
}

TEST(Determinism, TwoRunsGiveIdenticalTimeseries) {
  const fs::path dir = freshTempDir("det-run");
  const std::vector<std::string> run = {"run", "--preset", "ch6-noise-5px", "--set", "duration=120", "--out"};
  const auto r1 = runSeahold(with(run, {(dir / "a").string()}));
  const auto r2 = runSeahold(with(run, {(dir / "b").string()}));
  ASSERT_EQ(r1.exit_code, 0) << describe(r1);
  ASSERT_EQ(r2.exit_code, 0) << describe(r2);
  const std::string a = readWhole(dir / "a" / "timeseries.csv");
  EXPECT_GT(lines(a).size(), 100u);
  EXPECT_EQ(a, readWhole(dir / "b" / "timeseries.csv"));
  EXPECT_EQ(readWhole(dir / "a" / "features.csv"), readWhole(dir / "b" / "features.csv"));
  fs::remove_all(dir);
}

TEST(Resume, SkipsFinishedRunsAndWritesTheUnion) {
  const fs::path dir = freshTempDir("resume");
  const auto full = runSeahold(with(kSweep, {"--out", (dir / "full").string()}));
  ASSERT_EQ(full.exit_code, 0) << describe(full);
  const auto full_lines = lines(readWhole(dir / "full" / "results.csv"));
  ASSERT_EQ(full_lines.size(), 7u);

  // The folder of a cut sweep: its sweep.json (not complete) and results.partial.csv with the
  // header and runs 5, 1 and 4 of 6, in the order they happened to finish.
  const fs::path part = dir / "part";
  fs::create_directories(part);
  {
    auto id = nlohmann::json::parse(readWhole(dir / "full" / "sweep.json"));
    id["complete"] = false;
    std::ofstream(part / "sweep.json") << id.dump(2);
    std::ofstream f(part / "results.partial.csv");
    for (std::size_t i : {0u, 5u, 1u, 4u}) f << full_lines[i] << "\n";
  }
  const auto resumed = runSeahold(with(kSweep, {"--out", part.string(), "--resume"}));
  ASSERT_EQ(resumed.exit_code, 0) << describe(resumed);
  EXPECT_NE(resumed.out.find("3 resumed"), std::string::npos) << describe(resumed);
  EXPECT_EQ(readWhole(part / "results.csv"), readWhole(dir / "full" / "results.csv"));

  // Another grid is refused, not mixed in.
  const auto other = runSeahold({"sweep", "--preset", "ch6-run1", "--grid", "control.Ts=0.1,0.2", "--set",
                                 "duration=60", "--out", part.string(), "--resume"});
  EXPECT_EQ(other.exit_code, 2) << describe(other);
  EXPECT_NE(other.err.find("grid"), std::string::npos) << describe(other);
  fs::remove_all(dir);
}

}  // namespace
