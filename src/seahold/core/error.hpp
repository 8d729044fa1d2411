#pragma once
// Two error channels (STYLE.md, habit 6):
//  - InputError: bad user input (a scenario, a vehicle file, a CLI value), refused at the
//    boundary. It names the file, the key, the value and what was expected; the CLI maps it
//    to exit code 2.
//  - SEAHOLD_CHECK: a contract violation inside the library (a bug), std::logic_error.
// Expected numerical outcomes (too few points, no valid decomposition) are not errors: they
// come back as a core::Result<T> (core/result.hpp) with a reason.
#include <stdexcept>
#include <string>

namespace seahold {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string value, std::string expected);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string file_, key_, value_, expected_;
};

[[noreturn]] void checkFailed(const char* expr, const char* file, int line, const std::string& msg);

}  // namespace seahold

#define SEAHOLD_CHECK(cond, msg)                                      \
  do {                                                                \
    if (!(cond)) ::seahold::checkFailed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
