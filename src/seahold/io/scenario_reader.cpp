#include "seahold/io/scenario_reader.hpp"

#include <cmath>
#include <cstdio>

#include "seahold/core/error.hpp"
#include "seahold/io/yaml_file.hpp"

namespace seahold::io {

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void ScenarioReader::fail(const std::string& key, const std::string& value, const std::string& expected) const {
  throw InputError(tree_.originOf(key), key, value, expected);
}

YAML::Node ScenarioReader::node(const std::string& key) const {
  YAML::Node n = lookup(tree_.root, key);
  if (!n.IsDefined()) fail(key, "(missing)", "a value");
  return n;
}

double ScenarioReader::numberOf(const YAML::Node& n, const std::string& key) const {
  return finiteNumber(n, tree_.originOf(key), key);
}

double ScenarioReader::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, node(key).Scalar(), "a positive number");
  return v;
}

double ScenarioReader::nonNegative(const std::string& key) const {
  const double v = number(key);
  if (v < 0) fail(key, node(key).Scalar(), "a number >= 0");
  return v;
}

double ScenarioReader::inRange(const std::string& key, double lo, double hi, bool lo_open) const {
  const double v = number(key);
  if (lo_open ? !(v > lo && v <= hi) : !(v >= lo && v <= hi))
    fail(key, node(key).Scalar(), std::string("a number in ") + (lo_open ? "(" : "[") + numberText(lo) + ", " +
                                      numberText(hi) + "]");
  return v;
}

long ScenarioReader::integer(const std::string& key, long lo, long hi) const {
  const YAML::Node n = node(key);
  const double v = number(key);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
    fail(key, n.Scalar(), "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<long>(v);
}

bool ScenarioReader::boolean(const std::string& key) const {
  const YAML::Node n = node(key);
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(key, scalarText(n), "true or false");
}

std::string ScenarioReader::text(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsScalar()) fail(key, "(not a scalar)", "a text value");
  return n.Scalar();
}

std::vector<double> ScenarioReader::numbers(const std::string& key, std::size_t size) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence() || (size && n.size() != size))
    fail(key, scalarText(n), "a list of " + std::to_string(size) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(numberOf(n[i], key + "." + std::to_string(i)));
  return out;
}

Vec3 ScenarioReader::vec3(const std::string& key) const {
  const auto v = numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Vec6 ScenarioReader::vec6(const std::string& key) const {
  const auto v = numbers(key, 6);
  return Eigen::Map<const Vec6>(v.data());
}

namespace {
std::string keysText(const std::set<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return "one of the keys [" + s + "]";
}
}  // namespace

void ScenarioReader::checkKeys(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed) const {
  if (!n.IsMap()) fail(key, scalarText(n), "a map of " + keysText(allowed));
  for (const auto& kv : n) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "(not a name)";
    if (!allowed.count(k)) fail(key + "." + k, "(unknown key)", keysText(allowed));
  }
}

}  // namespace seahold::io
