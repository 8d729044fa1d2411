#include "seahold/io/file_names.hpp"

#include <gtest/gtest.h>

#include <string>

#include "seahold/core/error.hpp"

namespace seahold::io {
namespace {

TEST(FileNames, PlainNamesPass) {
  for (const char* ok : {"ch6-run2", "a.b", "run 1", "..x", "x..", ".hidden", "ünïcode"}) {
    EXPECT_TRUE(isFileNameComponent(ok)) << ok;
    EXPECT_NO_THROW(validateFileNameComponent(ok, "name"));
  }
  EXPECT_TRUE(isFileNameComponent(std::string(255, 'a')));
}

TEST(FileNames, AnythingThatIsNotOnePathElementIsRefused) {
  using namespace std::string_literals;
  for (const std::string bad : {""s, "."s, ".."s, "a/b"s, "/etc"s, "../x"s, "x/.."s, "a\\b"s, "a\nb"s,
                                "a\0b"s, "\x7f"s, std::string(256, 'a')}) {
    EXPECT_FALSE(isFileNameComponent(bad)) << bad;
    try {
      validateFileNameComponent(bad, "name", "s.yaml");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "name");
      EXPECT_EQ(e.file(), "s.yaml");
      // Control bytes are escaped in the message, never printed raw.
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace seahold::io
