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
  // A path that names something (even a directory, a FIFO or a link loop) is returned as given:
  // the loader that reads it (io::readInputFile) refuses what is not a regular file, by name.
  auto present = [](const fs::path& p) {
    std::error_code ec;
    return fs::exists(fs::symlink_status(p, ec));
  };
  const fs::path given(name_or_path);
  if (given.has_extension() && present(given)) return given;
  if (!context_file.empty() && given.is_relative()) {
    const fs::path beside = fs::path(context_file).parent_path() / given;
    if (given.has_extension() && present(beside)) return beside;
  }
  const fs::path named = dataDir() / folder / (name_or_path + ".yaml");
  std::error_code ec;
  if (fs::is_regular_file(named, ec)) return named;
  std::string known;
  for (const auto& n : listDataFiles(folder)) known += (known.empty() ? "" : ", ") + n;
  throw InputError(context_file, key, name_or_path,
                   "an existing file or one of the built-in names [" + known + "]");
}

std::vector<std::string> listDataFiles(const std::string& folder) {
  std::vector<std::string> names;
  const fs::path dir = dataDir() / folder;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return names;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace seahold::io
