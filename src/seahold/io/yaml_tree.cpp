#include "seahold/io/yaml_tree.hpp"

#include <sstream>
#include <vector>

#include "seahold/core/error.hpp"

namespace seahold::io {

namespace {

std::vector<std::string> split(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

/// An index part's value; one too long for size_t is clamped (it is out of range anyway).
std::size_t indexValue(const std::string& s) {
  return s.size() > 18 ? static_cast<std::size_t>(-1) : static_cast<std::size_t>(std::stoull(s));
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

const char* shapeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "null";
    default: return "nothing";
  }
}

std::string text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

/// A map key as text; a key that is a list or a map (`[a]: 1`, `? {a: 1}`) is refused.
std::string keyText(const YAML::Node& key, const std::string& source, const std::string& prefix) {
  if (!key.IsScalar()) throw InputError(source, prefix, text(key), "a plain key name (not a list or a map)");
  return key.Scalar();
}

}  // namespace

bool isFreeFormKey(const std::string& path) { return path == "current" || path == "control.attitude_hold"; }

std::string LayeredYaml::originOf(const std::string& key) const {
  std::string k = key;
  while (true) {
    if (auto it = origin.find(k); it != origin.end()) return it->second;
    const auto dot = k.rfind('.');
    if (dot == std::string::npos) return fallback_origin;
    k = k.substr(0, dot);
  }
}

void checkAgainstSchema(const YAML::Node& overlay, const YAML::Node& schema, const std::string& source,
                        const std::string& prefix) {
  if (!overlay.IsMap()) throw InputError(source, prefix, text(overlay), "a map of keys");
  for (const auto& kv : overlay) {
    const std::string key = keyText(kv.first, source, prefix);
    const std::string path = join(prefix, key);
    const YAML::Node expected = schema[key];
    if (!expected.IsDefined()) {
      std::string known;
      for (const auto& s : schema) known += (known.empty() ? "" : ", ") + s.first.as<std::string>();
      throw InputError(source, path, "(unknown key)", "one of the keys [" + known + "]");
    }
    const YAML::Node& value = kv.second;
    if (isFreeFormKey(path)) {
      if (!value.IsSequence() && !value.IsMap() && !value.IsNull())
        throw InputError(source, path, text(value), "a list, a map or null");
      continue;
    }
    if (expected.IsMap() && expected.size() == 0) {  // an empty map in the schema: free keys, scalar values
      if (!value.IsMap()) throw InputError(source, path, text(value), "a map of keys to single values");
      for (const auto& e : value)
        if (!e.second.IsScalar())
          throw InputError(source, path + "." + keyText(e.first, source, path), text(e.second), "a single value");
    } else if (expected.IsMap()) {
      checkAgainstSchema(value, expected, source, path);
    } else if (expected.IsSequence()) {
      if (!value.IsSequence()) throw InputError(source, path, text(value), "a list like " + text(expected));
    } else if (expected.IsScalar()) {
      if (!value.IsScalar()) throw InputError(source, path, text(value), "a single value like " + text(expected));
    } else if (!(value.IsScalar() || value.IsNull())) {  // null schema: an optional scalar
      throw InputError(source, path, text(value), "a single value or null");
    }
  }
}

void mergeLayer(LayeredYaml& into, const YAML::Node& overlay, const std::string& source,
                const std::string& prefix) {
  YAML::Node target = prefix.empty() ? into.root : lookup(into.root, prefix);
  for (const auto& kv : overlay) {
    const std::string key = keyText(kv.first, source, prefix);
    const std::string path = join(prefix, key);
    if (kv.second.IsMap() && target[key].IsMap()) {
      mergeLayer(into, kv.second, source, path);
    } else {
      target[key] = YAML::Clone(kv.second);
      // A replaced subtree: forget origins below it.
      for (auto it = into.origin.lower_bound(path + "."); it != into.origin.end() && it->first.rfind(path + ".", 0) == 0;)
        it = into.origin.erase(it);
      into.origin[path] = source;
    }
  }
}

void applySet(LayeredYaml& into, const std::string& expression, const YAML::Node& schema) {
  const auto eq = expression.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", expression, expression, "key=value, e.g. control.Ts=0.1 or current.0=-0.3");
  const std::string key = expression.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(expression.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError("--set", key, expression.substr(eq + 1), "a YAML value (" + e.msg + ")");
  }
  checkYamlTree(value, "--set", key);
  const auto parts = split(key);
  // Walk the schema and the tree together; a numeric part indexes a list.
  YAML::Node schemaNode = schema;
  YAML::Node node = into.root;
  std::string path;
  bool free_form = false;  // inside a key whose reader checks its content
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (isIndex(part)) {
      if (!node.IsSequence())
        throw InputError("--set", key, part, "an index only into a list (" + path + " is " + shapeName(node) + ")");
      const std::size_t idx = indexValue(part);
      if (idx >= node.size())
        throw InputError("--set", key, part, "an index below " + std::to_string(node.size()) + " for " + path);
      path = join(path, part);
      if (last) {
        if (!value.IsScalar()) throw InputError("--set", key, text(value), "a single value for a list element");
        node[idx] = value;
        into.origin[path] = "--set";
        return;
      }
      node.reset(node[idx]);
      schemaNode.reset(YAML::Node());
      continue;
    }
    if (!node.IsMap())
      throw InputError("--set", key, part, "a key only inside a map (" + (path.empty() ? "the scenario" : path) + " is " + shapeName(node) + ")");
    const YAML::Node& schemaView = schemaNode;
    const YAML::Node expected = schemaView.IsMap() ? schemaView[part] : YAML::Node();
    if (free_form) {
      path = join(path, part);
      if (!node[part].IsDefined() && !last)
        throw InputError("--set", key, part, "a key that exists in " + path.substr(0, path.rfind('.')));
      if (last) {
        YAML::Node wrapper(YAML::NodeType::Map);
        wrapper[part] = value;
        mergeLayer(into, wrapper, "--set", path.substr(0, path.rfind('.')));
        return;
      }
      node.reset(node[part]);
      continue;
    }
    if (!expected.IsDefined()) {
      std::string known;
      if (schemaView.IsMap())
        for (const auto& s : schemaView) known += (known.empty() ? "" : ", ") + s.first.as<std::string>();
      throw InputError("--set", key, part, "a known key [" + known + "]");
    }
    path = join(path, part);
    if (last) {
      YAML::Node wrapper(YAML::NodeType::Map);
      wrapper[part] = value;
      YAML::Node parentSchema(YAML::NodeType::Map);
      parentSchema[part] = expected;
      checkAgainstSchema(wrapper, parentSchema, "--set", path.substr(0, path.size() - part.size() - (path.size() > part.size() ? 1 : 0)));
      const std::string parent = path.size() > part.size() ? path.substr(0, path.size() - part.size() - 1) : "";
      mergeLayer(into, wrapper, "--set", parent);
      return;
    }
    node.reset(node[part]);
    schemaNode.reset(expected);
    free_form = isFreeFormKey(path);
  }
}

YAML::Node lookup(const YAML::Node& root, const std::string& dotted) {
  YAML::Node node = root;
  for (const auto& part : split(dotted)) {
    if (isIndex(part) && node.IsSequence()) {
      const std::size_t idx = indexValue(part);
      if (idx >= node.size()) return YAML::Node(YAML::NodeType::Undefined);
      node.reset(node[idx]);
    } else if (node.IsMap()) {
      node.reset(node[part]);
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
  }
  return node;
}

}  // namespace seahold::io
