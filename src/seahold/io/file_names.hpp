#pragma once
// File-name components taken from user input (a scenario `name`, a run or figure name): one path
// element, so a value can never climb out of the folder it is written into.
#include <cstddef>
#include <string_view>

namespace seahold::io {

/// Longest component accepted, bytes (NAME_MAX on Linux).
inline constexpr std::size_t kMaxFileNameBytes = 255;

/// Refuses a name that is not a single, plain path element: empty, "." or "..", containing '/',
/// '\\', a NUL or another control character, or longer than kMaxFileNameBytes. Throws InputError
/// naming `source` (a file, "--out", "command line"; may be empty), the key `what` and the value.
void validateFileNameComponent(std::string_view name, std::string_view what, std::string_view source = "");

/// The same check as a predicate.
bool isFileNameComponent(std::string_view name);

}  // namespace seahold::io
