#pragma once
// Where seahold finds its data folder (vehicles/, cameras/, scenarios/, textures/):
// $SEAHOLD_DATA_DIR if set, else the source tree's data/ compiled in at build time.
#include <filesystem>
#include <string>
#include <vector>

namespace seahold::io {

std::filesystem::path dataDir();

/// A name ("angus003") or a path ("my/vehicle.yaml") of a data file in data/<folder>/.
/// Paths that exist are returned as given; names resolve to data/<folder>/<name>.yaml.
/// Throws InputError(key) naming the candidates when neither exists.
std::filesystem::path resolveDataFile(const std::string& folder, const std::string& name_or_path,
                                      const std::string& key, const std::string& context_file);

/// Names (file stems) of the .yaml files in data/<folder>/, sorted.
std::vector<std::string> listDataFiles(const std::string& folder);

}  // namespace seahold::io
