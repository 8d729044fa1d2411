#pragma once
// The one way seahold reads a user's file: the scenario, preset, camera, vehicle, rig and render
// loaders (and `seahold track --camera`) all come through here.
//
// readInputFile: a regular file (a symbolic link to one is fine) of at most max_bytes, read with
// a bounded read. Refused with InputError naming the file: a missing file, a directory, a FIFO,
// a socket or a device (never opened, so a FIFO cannot block), a symbolic link loop, a file
// over the limit.
// parseYaml: YAML text to a tree, refusing (InputError naming the file and the dotted key)
// syntax errors, keys that are lists or maps, a key given twice in one map (yaml-cpp would keep
// one silently) and documents of more than kMaxYamlNodes values once aliases are expanded.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

namespace seahold::io {

inline constexpr std::uintmax_t kMaxYamlBytes = 4u << 20;  ///< 4 MiB
inline constexpr std::size_t kMaxYamlNodes = 200000;

/// The whole file, or InputError(file, key, ...). `key` names where the path came from (e.g.
/// "--camera"), may be empty.
std::string readInputFile(const std::filesystem::path& file, std::uintmax_t max_bytes, const std::string& key = "");

/// Parses and checks text that came from `file` (named in errors).
YAML::Node parseYaml(std::string_view text, const std::string& file);

/// The checks of parseYaml on a tree already parsed; `prefix` starts the dotted keys it names.
void checkYamlTree(const YAML::Node& n, const std::string& file, const std::string& prefix = "");

/// readInputFile + parseYaml; the top level must be a map (an empty file is an empty map).
YAML::Node loadYamlFile(const std::filesystem::path& file);

/// A brief description of a node for messages: its scalar text, "a list of N", "a map" or "null".
std::string describeNode(const YAML::Node& n);

/// The finite number a scalar node holds, or InputError(file, key, the node, "a (finite) number").
double finiteNumber(const YAML::Node& n, const std::string& file, const std::string& key);

}  // namespace seahold::io
