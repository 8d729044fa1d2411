#include "seahold/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "seahold/io/csv_writer.hpp"

namespace seahold::io {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("seahold-atomic-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(AtomicFile, AppearsOnlyWhenCommitted) {
  const fs::path p = tempDir() / "a.txt";
  fs::remove(p);
  {
    AtomicFile f(p);
    f.write("hello\n");
    f.flush();
    EXPECT_FALSE(fs::exists(p));
    EXPECT_TRUE(fs::exists(f.partialPath()));
    f.commit();
  }
  EXPECT_TRUE(fs::exists(p));
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "hello");
}

TEST(AtomicFile, AbandonedFileKeepsOnlyThePartialName) {
  const fs::path p = tempDir() / "b.csv";
  fs::remove(p);
  {
    CsvWriter csv(p, {"t_s", "x_m"});
    const double row[] = {0.0, 1.5};
    csv.row(row);
    csv.flush();
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(fs::exists(p.string() + ".partial"));
}

TEST(AtomicFile, UnwritableFolderIsAClearError) {
  EXPECT_THROW(AtomicFile(fs::path("/nonexistent-dir/x.txt")), IoError);
}

TEST(CsvWriter, RefusesNonFiniteValuesAndWrongRowLength) {
  CsvWriter csv(tempDir() / "c.csv", {"a", "b"});
  const double nan_row[] = {1.0, std::nan("")};
  EXPECT_THROW(csv.row(nan_row), IoError);
  const double short_row[] = {1.0};
  EXPECT_THROW(csv.row(short_row), IoError);
}

TEST(AtomicFile, FileSizeLimitIsReportedNotFatal) {
  // A child process under `ulimit -f` (RLIMIT_FSIZE) writes past the limit: the write must fail
  // with IoError (exit 3 here), not kill the process with SIGXFSZ, and leave no complete file.
  const fs::path p = tempDir() / "big.csv";
  fs::remove(p);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    rlimit lim{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try {
      AtomicFile f(p);
      const std::string chunk(1024, 'x');
      for (int i = 0; i < 64; ++i) f.write(chunk);
      f.commit();
    } catch (const IoError&) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_FALSE(fs::exists(p));
}

TEST(AtomicFile, NeverWritesThroughAPlantedLink) {
  const fs::path d = tempDir();
  const fs::path victim = d / "victim.txt";
  fs::remove(victim);
  std::ofstream(victim) << "precious\n";
  // A link under the name the bytes are first written to: unlinked, the target untouched.
  const fs::path p = d / "planted.csv";
  fs::remove(p);
  fs::remove(fs::path(p.string() + ".partial"));
  fs::create_symlink(victim, p.string() + ".partial");
  writeFileAtomically(p, "new\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(p)));
  std::ifstream in(victim);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "precious");
  // A link under the final name is refused, not replaced.
  const fs::path q = d / "final.json";
  fs::remove(q);
  fs::create_symlink(victim, q);
  EXPECT_THROW(writeFileAtomically(q, "{}"), IoError);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(q)));
  EXPECT_EQ(fs::file_size(victim), 9u);
  fs::remove(q);
}

TEST(AtomicFile, DiscardLeavesNothing) {
  const fs::path p = tempDir() / "d.csv";
  fs::remove(p);
  AtomicFile f(p);
  f.write("x\n");
  f.discard();
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(f.partialPath()));
}

TEST(AppendFile, EachLineReachesTheFileAtOnceAndLinksAreRefused) {
  const fs::path d = tempDir();
  const fs::path p = d / "log.csv";
  writeFileAtomically(p, "a,b\n");
  {
    AppendFile log(p);
    log.append("1,2\n");
    // No flush, no close: the line is already in the file, as after a kill -9.
    std::ifstream in(p);
    std::string all((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(all, "a,b\n1,2\n");
  }
  const fs::path link = d / "log-link.csv";
  fs::remove(link);
  fs::create_symlink(p, link);
  EXPECT_THROW(AppendFile{link}, IoError);
  EXPECT_THROW(AppendFile{d / "missing.csv"}, IoError);
}

}  // namespace
}  // namespace seahold::io
