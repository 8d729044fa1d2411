#include "seahold/io/file_names.hpp"

#include <string>

#include "seahold/core/error.hpp"

namespace seahold::io {

namespace {

/// Why a name is not a component, or nullptr.
const char* problem(std::string_view name) {
  if (name.empty()) return "a non-empty name";
  if (name == "." || name == "..") return "a name other than '.' or '..'";
  if (name.size() > kMaxFileNameBytes) return "a name of at most 255 bytes";
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '/' || c == '\\') return "a file name without '/' or '\\' (one path element)";
    if (u < 0x20 || u == 0x7f) return "a file name without control characters";
  }
  return nullptr;
}

/// The value as printed in a message: control bytes escaped, long names cut.
std::string printable(std::string_view name) {
  std::string out;
  for (const char c : name.substr(0, 80)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  if (name.size() > 80) out += "...";
  return out;
}

}  // namespace

bool isFileNameComponent(std::string_view name) { return problem(name) == nullptr; }

void validateFileNameComponent(std::string_view name, std::string_view what, std::string_view source) {
  if (const char* why = problem(name))
    throw InputError(std::string(source), std::string(what), printable(name), why);
}

}  // namespace seahold::io
