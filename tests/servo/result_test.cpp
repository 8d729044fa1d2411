#include "seahold/servo/result.hpp"

#include <gtest/gtest.h>

#include <string>

namespace seahold::servo {
namespace {

TEST(Result, FailureCarriesReasonAndNoValue) {
  const auto r = Result<double>::failure(Failure::too_few_points, "3 features, need 4");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason, Failure::too_few_points);
  EXPECT_EQ(std::string(toString(r.reason)), "too_few_points");
  const auto s = Result<double>::success(2.0);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.reason, Failure::none);
}

}  // namespace
}  // namespace seahold::servo
