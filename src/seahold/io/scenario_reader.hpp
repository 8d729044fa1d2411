#pragma once
// Typed access to a merged scenario tree (LayeredYaml): every accessor checks the value and
// throws InputError naming the file the key came from, the key, the value and what was expected.
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "seahold/core/types.hpp"
#include "seahold/io/yaml_tree.hpp"

namespace seahold::io {

class ScenarioReader {
 public:
  explicit ScenarioReader(const LayeredYaml& tree) : tree_(tree) {}

  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& expected) const;
  /// The node at a dotted key; a missing one is refused.
  YAML::Node node(const std::string& key) const;
  static std::string scalarText(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : "(not a scalar)"; }

  double number(const std::string& key) const { return numberOf(node(key), key); }
  double numberOf(const YAML::Node& n, const std::string& key) const;  ///< finite
  double positive(const std::string& key) const;
  double nonNegative(const std::string& key) const;
  /// A finite number in [lo, hi] (lo_open: (lo, hi]).
  double inRange(const std::string& key, double lo, double hi, bool lo_open = false) const;
  long integer(const std::string& key, long lo, long hi) const;
  bool boolean(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::vector<double> numbers(const std::string& key, std::size_t size) const;
  Vec3 vec3(const std::string& key) const;
  Vec6 vec6(const std::string& key) const;
  /// Refuses `n` (the value at `key`) unless it is a map whose keys are all in `allowed`.
  void checkKeys(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed) const;
  std::string originOf(const std::string& key) const { return tree_.originOf(key); }
  const LayeredYaml& tree() const { return tree_; }

 private:
  const LayeredYaml& tree_;
};

/// A number as a short text for messages ("0.2", "1e-06").
std::string numberText(double v);

}  // namespace seahold::io
