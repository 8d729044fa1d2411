// libFuzzer harness for one loader, chosen at compile time by SEAHOLD_FUZZ_TARGET (a
// seahold::fuzz::Target enumerator). An exception other than InputError escapes and aborts:
// libFuzzer reports it as a crash and writes the input.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path scratch = std::filesystem::temp_directory_path() / "seahold-fuzz";
  seahold::fuzz::loadInput(seahold::fuzz::Target::SEAHOLD_FUZZ_TARGET,
                           std::string_view(reinterpret_cast<const char*>(data), size), scratch);
  return 0;
}
