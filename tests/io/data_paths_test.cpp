#include "seahold/io/data_paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "seahold/core/error.hpp"

namespace seahold::io {
namespace {

namespace fs = std::filesystem;

// A private data folder with vehicles/{beta,alpha}.yaml, a non-yaml file and a sub-folder,
// selected through SEAHOLD_DATA_DIR for the test's duration (the old value restored).
class DataPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* old = std::getenv("SEAHOLD_DATA_DIR")) saved_ = old;
    root_ = fs::temp_directory_path() / ("seahold-data-paths-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "vehicles" / "sub.yaml");  // a directory, not a data file
    for (const char* f : {"beta.yaml", "alpha.yaml", "notes.txt"}) std::ofstream(root_ / "vehicles" / f) << "x: 1\n";
    ::setenv("SEAHOLD_DATA_DIR", root_.c_str(), 1);
  }
  void TearDown() override {
    if (saved_) ::setenv("SEAHOLD_DATA_DIR", saved_->c_str(), 1);
    else ::unsetenv("SEAHOLD_DATA_DIR");
    fs::remove_all(root_);
  }
  fs::path root_;
  std::optional<std::string> saved_;
};

TEST_F(DataPaths, EnvironmentOverridesTheBuiltInFolder) {
  EXPECT_EQ(dataDir(), root_);
  ::setenv("SEAHOLD_DATA_DIR", "", 1);  // empty: the compiled-in source data/
  EXPECT_EQ(dataDir(), fs::path(SEAHOLD_DATA_DIR));
  EXPECT_TRUE(fs::is_regular_file(dataDir() / "vehicles" / "angus003.yaml"));
  ::unsetenv("SEAHOLD_DATA_DIR");
  EXPECT_EQ(dataDir(), fs::path(SEAHOLD_DATA_DIR));
}

TEST_F(DataPaths, ListsTheYamlFileStemsSorted) {
  // sub.yaml is a directory but has the extension: it is listed only if it is a file.
  const auto names = listDataFiles("vehicles");
  EXPECT_EQ(names, (std::vector<std::string>{"alpha", "beta", "sub"}));
  EXPECT_TRUE(listDataFiles("no-such-folder").empty());
}

TEST_F(DataPaths, NamesResolveInTheDataFolderAndPathsAsGiven) {
  EXPECT_EQ(resolveDataFile("vehicles", "alpha", "vehicle", "s.yaml"), root_ / "vehicles" / "alpha.yaml");
  const fs::path own = root_ / "mine.yaml";
  std::ofstream(own) << "x: 1\n";
  EXPECT_EQ(resolveDataFile("vehicles", own.string(), "vehicle", ""), own);
  // A relative path is also looked for beside the file that names it.
  fs::create_directories(root_ / "scen");
  std::ofstream(root_ / "scen" / "local.yaml") << "x: 1\n";
  EXPECT_EQ(resolveDataFile("vehicles", "local.yaml", "vehicle", (root_ / "scen" / "run.yaml").string()),
            root_ / "scen" / "local.yaml");
}

TEST_F(DataPaths, AMissingNameIsAnInputErrorListingTheKnownOnes) {
  try {
    resolveDataFile("vehicles", "gamma", "vehicle", "run.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "run.yaml");
    EXPECT_EQ(e.key(), "vehicle");
    EXPECT_EQ(e.value(), "gamma");
    EXPECT_EQ(e.expected(), "an existing file or one of the built-in names [alpha, beta, sub]");
  }
  // A directory named like a data file is not one.
  EXPECT_THROW(resolveDataFile("vehicles", "sub", "vehicle", ""), InputError);
  EXPECT_THROW(resolveDataFile("vehicles", (root_ / "vehicles").string(), "vehicle", ""), InputError);
  // An empty folder gives an empty list.
  try {
    resolveDataFile("cameras", "table5.1", "camera", "");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.expected(), "an existing file or one of the built-in names []");
  }
}

}  // namespace
}  // namespace seahold::io
