#include "seahold/io/data_paths.hpp"

#include <algorithm>
#include <cstdlib>

#include "seahold/core/error.hpp"

namespace seahold::io {

namespace fs = std::filesystem;

fs::path dataDir() {
  if (const char* env = std::getenv("SEAHOLD_DATA_DIR"); env && *env) return env;
  return SEAHOLD_DATA_DIR;
}

fs::path resolveDataFile(const std::string& folder, const std::string& name_or_path,
                         const std::string& key, const std::string& context_file) {
  const fs::path given(name_or_path);
  if (given.has_extension() && fs::is_regular_file(given)) return given;
  if (!context_file.empty() && given.is_relative()) {
    const fs::path beside = fs::path(context_file).parent_path() / given;
    if (given.has_extension() && fs::is_regular_file(beside)) return beside;
  }
  const fs::path named = dataDir() / folder / (name_or_path + ".yaml");
  if (fs::is_regular_file(named)) return named;
  std::string known;
  for (const auto& n : listDataFiles(folder)) known += (known.empty() ? "" : ", ") + n;
  throw InputError(context_file, key, name_or_path,
                   "an existing file or one of the built-in names [" + known + "]");
}

std::vector<std::string> listDataFiles(const std::string& folder) {
  std::vector<std::string> names;
  const fs::path dir = dataDir() / folder;
  if (!fs::is_directory(dir)) return names;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace seahold::io
