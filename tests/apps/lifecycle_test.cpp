// Nothing lost: SIGINT during a long `seahold run` stops it promptly with the rows so far and
// summary.json saying "interrupted"; a file-size limit (a full disk) gives a clear message, a
// non-zero exit and no result file that looks complete (only ".partial" files).
#include <signal.h>

#include <filesystem>
#include <sstream>
#include <string>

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

std::size_t lineCount(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Interrupt, SigintStopsALongRunCleanly) {
  const fs::path dir = freshTempDir("sigint");
  const fs::path out = dir / "run";
  // 20000 s simulated (100000 periods): far longer than the 0.3 s between the start of the
  // loop (its timeseries file appears) and the signal.
  const auto r = runSeahold({"run", "--preset", "ch6-noise-5px", "--set", "duration=20000", "--out", out.string()},
                            CliOptions{.signal_after_s = 0.3,
                                       .signal_after_file = out / "timeseries.csv.partial",
                                       .signal = SIGINT,
                                       .deadline_s = 60});
  ASSERT_FALSE(r.timed_out) << describe(r);
  ASSERT_TRUE(r.exited) << describe(r);
  EXPECT_EQ(r.exit_code, 130) << describe(r);
  EXPECT_LT(r.wall_s, 10.0) << "SIGINT should stop the run promptly";

  ASSERT_TRUE(fs::exists(out / "summary.json")) << describe(r);
  const auto summary = nlohmann::json::parse(readWhole(out / "summary.json"));
  EXPECT_EQ(summary.at("status").get<std::string>(), "interrupted");
  EXPECT_LT(summary.at("sim_time_s").get<double>(), 20000.0);

  ASSERT_TRUE(fs::exists(out / "timeseries.csv"));
  const std::string ts = readWhole(out / "timeseries.csv");
  EXPECT_GT(lineCount(ts), 2u) << "the rows before the signal are kept";
  EXPECT_EQ(ts.back(), '\n') << "the last row is whole";
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().extension(), ".partial") << e.path() << " left behind";
  fs::remove_all(dir);
}

TEST(DiskFull, FileSizeLimitGivesAClearMessageAndNoCompleteLookingFiles) {
  const fs::path dir = freshTempDir("diskfull");
  const fs::path out = dir / "run";
  const auto r = runSeahold({"run", "--preset", "ch6-run1", "--out", out.string()},
                            CliOptions{.file_size_limit_bytes = 20 * 1024, .deadline_s = 60});
  ASSERT_FALSE(r.timed_out) << describe(r);
  ASSERT_TRUE(r.exited) << "ended by a signal\n" << describe(r);
  EXPECT_NE(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << describe(r);
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "features.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "timeseries.csv.partial")) << "the rows written before the limit stay, under .partial";
  fs::remove_all(dir);
}

TEST(DiskFull, UnwritableOutputFolderIsRefused) {
  const auto r = runSeahold({"run", "--preset", "ch6-run1", "--set", "duration=10", "--out", "/proc/seahold-cannot-be-here"});
  ASSERT_TRUE(r.exited) << describe(r);
  EXPECT_NE(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.err.find("/proc/seahold-cannot-be-here"), std::string::npos) << describe(r);
}

}  // namespace
