#include "seahold/core/error.hpp"

namespace seahold {

namespace {
std::string describe(const std::string& file, const std::string& key, const std::string& value,
                     const std::string& expected) {
  std::string s = file.empty() ? std::string("input") : file;
  if (!key.empty()) s += ": key '" + key + "'";
  if (!value.empty()) s += ": got '" + value + "'";
  s += ": expected " + expected;
  return s;
}
}  // namespace

InputError::InputError(std::string file, std::string key, std::string value, std::string expected)
    : std::runtime_error(describe(file, key, value, expected)),
      file_(std::move(file)),
      key_(std::move(key)),
      value_(std::move(value)),
      expected_(std::move(expected)) {}

void checkFailed(const char* expr, const char* file, int line, const std::string& msg) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": check '" + expr +
                         "' failed: " + msg);
}

}  // namespace seahold
