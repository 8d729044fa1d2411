#include "seahold/core/error.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace seahold {
namespace {

TEST(InputError, MessageNamesFileKeyValueAndExpectation) {
  const InputError e("run.yaml", "control.Ts", "-0.2", "a number > 0");
  EXPECT_STREQ(e.what(), "run.yaml: key 'control.Ts': got '-0.2': expected a number > 0");
  EXPECT_EQ(e.file(), "run.yaml");
  EXPECT_EQ(e.key(), "control.Ts");
  EXPECT_EQ(e.value(), "-0.2");
  EXPECT_EQ(e.expected(), "a number > 0");
}

TEST(InputError, MissingPartsAreLeftOutOfTheMessage) {
  EXPECT_STREQ(InputError("", "k", "v", "x").what(), "input: key 'k': got 'v': expected x");
  EXPECT_STREQ(InputError("f.yaml", "", "", "a mapping").what(), "f.yaml: expected a mapping");
  EXPECT_STREQ(InputError("f.yaml", "duration", "", "a number").what(), "f.yaml: key 'duration': expected a number");
}

TEST(InputError, IsARuntimeErrorNotALogicError) {
  // The CLI maps runtime InputError to exit 2 and logic_error (a bug) elsewhere: the two
  // channels must not be confusable by a catch clause.
  try {
    throw InputError("f", "k", "v", "x");
  } catch (const std::logic_error&) {
    FAIL() << "InputError caught as logic_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(dynamic_cast<const InputError*>(&e), nullptr);
  }
}

int calls = 0;
bool countedTrue() { ++calls; return true; }
bool countedFalse() { ++calls; return false; }
std::string countedMessage() { ++calls; return "the message"; }

TEST(SeaholdCheck, PassingCheckEvaluatesTheConditionOnceAndNotTheMessage) {
  calls = 0;
  SEAHOLD_CHECK(countedTrue(), countedMessage());
  EXPECT_EQ(calls, 1);
}

TEST(SeaholdCheck, FailingCheckThrowsLogicErrorWithWhereWhatAndWhy) {
  calls = 0;
  const int line = __LINE__ + 2;
  try {
    SEAHOLD_CHECK(countedFalse(), countedMessage());
    FAIL() << "no throw";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(calls, 2);  // condition and message, once each
    const std::string expected = std::string(__FILE__) + ":" + std::to_string(line) +
                                 ": check 'countedFalse()' failed: the message";
    EXPECT_EQ(e.what(), expected);
  }
}

TEST(SeaholdCheck, IsOneStatement) {
  // do { } while (0): an unbraced if/else around it parses as intended.
  int branch = 0;
  const bool ok = true;
  if (ok)
    SEAHOLD_CHECK(ok, "unused");
  else
    branch = 1;
  EXPECT_EQ(branch, 0);
  EXPECT_THROW(
      {
        if (!ok) branch = 2;
        else SEAHOLD_CHECK(!ok, "fails");
      },
      std::logic_error);
  EXPECT_EQ(branch, 0);
}

}  // namespace
}  // namespace seahold
