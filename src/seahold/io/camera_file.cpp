#include "seahold/io/camera_file.hpp"

#include "seahold/core/error.hpp"
#include "seahold/io/scenario_reader.hpp"
#include "seahold/io/yaml_tree.hpp"

namespace seahold::io {

camera::Intrinsics loadCameraFile(const std::filesystem::path& file) {
  const YAML::Node n = loadYamlFile(file);
  YAML::Node schemaTree(YAML::NodeType::Map);
  for (const char* k : {"alpha_x", "alpha_y", "skew", "x0", "y0", "width", "height"}) schemaTree[k] = 0;
  checkAgainstSchema(n, schemaTree, file.string());
  LayeredYaml tree;
  tree.fallback_origin = file.string();
  mergeLayer(tree, n, file.string());
  const ScenarioReader r(tree);
  camera::Intrinsics K;
  K.alpha_x = r.positive("alpha_x");
  K.alpha_y = r.positive("alpha_y");
  K.skew = r.number("skew");
  K.x0 = r.number("x0");
  K.y0 = r.number("y0");
  K.width = static_cast<int>(r.integer("width", kMinImageSide, kMaxImageSide));
  K.height = static_cast<int>(r.integer("height", kMinImageSide, kMaxImageSide));
  if (auto why = K.validate()) throw InputError(file.string(), "", "", *why);
  return K;
}

}  // namespace seahold::io
