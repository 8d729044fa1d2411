#include "seahold/experiments/ch3.hpp"

#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

namespace seahold::experiments {
namespace {

TEST(Ch3, RobotFollowsTheModelToAboutOneCentimetre) {
  const auto out = std::filesystem::temp_directory_path() / "seahold_rig_ch3";
  std::filesystem::remove_all(out);
  const Ch3Report r = reproduceCh3(out);
  std::cout << r.markdown;
  ASSERT_EQ(r.tests.size(), 3u);
  for (const auto& t : r.tests) {
    EXPECT_TRUE(t.ok) << t.name << ": " << t.message;
    EXPECT_TRUE(std::filesystem::is_regular_file(t.csv)) << t.csv;
  }
  const auto& surge = r.tests[0];
  EXPECT_EQ(surge.name, "surge");
  EXPECT_GT(surge.x.model_excursion_m, 1.0);  // full thrust: metres of travel
  EXPECT_LT(surge.x.max_abs_position_error_m, 0.015);
  EXPECT_LT(surge.y.max_abs_position_error_m, 0.005);
  // The velocity overshoots at the thrust reversal (fig. 3.6).
  EXPECT_GT(surge.x.reversal_overshoot_mps, 0.0);
  const auto& sway = r.tests[1];
  EXPECT_LT(sway.y.max_abs_position_error_m, 0.01);
  EXPECT_GT(sway.y.reversal_overshoot_mps, 0.0);
  EXPECT_NE(r.markdown.find("| surge | X |"), std::string::npos);
}

}  // namespace
}  // namespace seahold::experiments
