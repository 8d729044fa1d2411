// The depth profile: exact at its rows, linear between them, refused when malformed.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "seahold/core/error.hpp"
#include "seahold/environment/current_profile.hpp"

namespace seahold::environment {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("seahold_profile_" + std::to_string(::getpid()) + "_" + name + ".csv");
  std::ofstream(p) << text;
  return p;
}

const char* kHeader = "depth_m,north_mps,east_mps,down_mps\n";

TEST(CurrentProfile, InterpolatesItsRowsExactly) {
  const auto p = CurrentProfile::load(write("good", std::string(kHeader) + "0,-0.4,0.2,0\n10,-0.2,0.1,0.05\n30,0,0,0\n"));
  ASSERT_EQ(p.rows().size(), 3u);
  EXPECT_EQ(p.at(0.0), Vec3(-0.4, 0.2, 0.0));
  EXPECT_EQ(p.at(10.0), Vec3(-0.2, 0.1, 0.05));
  EXPECT_EQ(p.at(30.0), Vec3(0, 0, 0));
  EXPECT_NEAR((p.at(5.0) - Vec3(-0.3, 0.15, 0.025)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.at(25.0) - Vec3(-0.05, 0.025, 0.0125)).norm(), 0.0, 1e-15);
  EXPECT_EQ(p.at(-3.0), Vec3(-0.4, 0.2, 0.0));  // held beyond the end rows
  EXPECT_EQ(p.at(100.0), Vec3(0, 0, 0));
}

void expectRefused(const std::string& name, const std::string& text, const std::string& names) {
  try {
    CurrentProfile::load(write(name, text));
    FAIL() << name << " was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
  }
}

TEST(CurrentProfile, RefusesMalformedFiles) {
  expectRefused("empty", "", "header");
  expectRefused("header_only", kHeader, "at least one row");
  expectRefused("unsorted", std::string(kHeader) + "10,0,0,0\n5,0,0,0\n", "row 2");
  expectRefused("duplicate", std::string(kHeader) + "5,0,0,0\n5,0,0,0\n", "increasing");
  expectRefused("nan", std::string(kHeader) + "0,nan,0,0\n", "line 2, column 2");
  expectRefused("missing_column", std::string(kHeader) + "0,0,0\n", "line 2");
  expectRefused("extra_column", std::string(kHeader) + "0,0,0,0,1\n", "line 2, column 4");
  expectRefused("text", std::string(kHeader) + "0,0,abc,0\n", "column 3");
  EXPECT_THROW(CurrentProfile::load(fs::temp_directory_path() / "seahold_no_such_profile.csv"), InputError);
}

}  // namespace
}  // namespace seahold::environment
