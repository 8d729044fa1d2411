#include "seahold/core/result.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace seahold::core {
namespace {

Result<double> safeInverse(double x) {
  if (x == 0.0) return fail(Failure::SingularMatrix, "x is zero");
  return 1.0 / x;
}

TEST(Result, HoldsAValueOrAFailureWithItsMessage) {
  const auto ok = safeInverse(4.0);
  ASSERT_TRUE(ok);
  EXPECT_TRUE(ok.has_value());
  EXPECT_EQ(*ok, 0.25);
  EXPECT_EQ(ok.value(), 0.25);
  EXPECT_TRUE(ok.message().empty());
  const auto bad = safeInverse(0.0);
  EXPECT_FALSE(bad);
  EXPECT_EQ(bad.failure(), Failure::SingularMatrix);
  EXPECT_EQ(bad.message(), "x is zero");
  EXPECT_EQ(bad.error().message, "x is zero");
}

TEST(Result, MisuseIsAContractViolation) {
  // value() on a failure and error() on a value are bugs in the caller (SEAHOLD_CHECK).
  EXPECT_THROW((void)safeInverse(0.0).value(), std::logic_error);
  EXPECT_THROW((void)safeInverse(2.0).error(), std::logic_error);
  EXPECT_THROW((void)*safeInverse(0.0), std::logic_error);
}

TEST(Result, ForwardsAFailureToAnotherType) {
  auto chained = [](double x) -> Result<std::vector<double>> {
    const auto inv = safeInverse(x);
    if (!inv) return inv.error();
    return std::vector<double>{*inv, *inv * *inv};
  };
  const auto r = chained(0.0);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.failure(), Failure::SingularMatrix);
  EXPECT_EQ(r.message(), "x is zero");
  const auto v = chained(2.0);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->size(), 2u);
  EXPECT_EQ((*v)[1], 0.25);
}

TEST(Result, VoidResult) {
  const Result<void> ok;
  EXPECT_TRUE(ok);
  const Result<void> bad = fail(Failure::NonFiniteState, "a NaN");
  EXPECT_FALSE(bad);
  EXPECT_EQ(bad.failure(), Failure::NonFiniteState);
  EXPECT_EQ(bad.message(), "a NaN");
}

TEST(Result, NamesEveryFailureDistinctly) {
  const std::vector<Failure> all{Failure::TooFewPoints,       Failure::NonFiniteInput,    Failure::DegenerateConfiguration,
                                 Failure::SingularMatrix,     Failure::NoValidSolution,   Failure::TooFewInliers,
                                 Failure::SingularInteraction, Failure::PointBehindCamera, Failure::DegenerateAttitude,
                                 Failure::NonFiniteState,     Failure::EulerSingularity,  Failure::LimitReached,
                                 Failure::ModelFailed};
  std::vector<std::string> names;
  for (Failure f : all) {
    const std::string name(toString(f));
    EXPECT_NE(name, "unknown");
    for (const auto& other : names) EXPECT_NE(name, other);
    names.push_back(name);
  }
  EXPECT_EQ(toString(Failure::DegenerateConfiguration), "degenerate_configuration");
}

}  // namespace
}  // namespace seahold::core
