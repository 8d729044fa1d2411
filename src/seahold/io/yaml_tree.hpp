#pragma once
// Layered YAML configuration: load, deep-merge, --set overrides and key checks against a schema
// (a YAML tree whose keys are the allowed ones and whose values give the expected shape).
// Every leaf remembers the file (or "--set") it came from, so an error names its source.
#include <filesystem>
#include <map>
#include <string>

#include <yaml-cpp/yaml.h>

#include "seahold/io/yaml_file.hpp"

namespace seahold::io {

struct LayeredYaml {
  YAML::Node root = YAML::Node(YAML::NodeType::Map);
  std::map<std::string, std::string> origin;  ///< dotted key path -> file that set it
  std::string fallback_origin = "scenario";   ///< named for a key no layer set

  /// The file a key (or its nearest parent) came from.
  std::string originOf(const std::string& key) const;
};

/// Checks overlay's keys and shapes against schema (maps must be maps, sequences sequences,
/// scalars scalars; a null schema value accepts a scalar; an empty map accepts a map of any keys to
/// scalars, e.g. sitl.channels). Throws InputError naming source. A key for which
/// isFreeFormKey() holds is checked only for being a list, a map or null: its own reader checks
/// the rest.
void checkAgainstSchema(const YAML::Node& overlay, const YAML::Node& schema, const std::string& source,
                        const std::string& prefix = "");

/// Deep merge: maps merge key by key, any other value replaces; records each leaf's origin.
void mergeLayer(LayeredYaml& into, const YAML::Node& overlay, const std::string& source,
                const std::string& prefix = "");

/// Applies "a.b.2=value" (value parsed as YAML; a number index addresses a sequence element)
/// to the tree. Throws InputError for a malformed expression or an index out of range.
void applySet(LayeredYaml& into, const std::string& expression, const YAML::Node& schema);

/// Keys whose content their reader checks: "current" (io/current_reader.hpp) and
/// "control.attitude_hold" (io/scenario.cpp).
bool isFreeFormKey(const std::string& path);

/// The node at a dotted path, or an undefined node.
YAML::Node lookup(const YAML::Node& root, const std::string& dotted);

}  // namespace seahold::io
