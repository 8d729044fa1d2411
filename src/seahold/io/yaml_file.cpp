#include "seahold/io/yaml_file.hpp"

#include <cmath>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "seahold/core/error.hpp"

namespace seahold::io {

namespace fs = std::filesystem;

namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

std::string sizeText(std::uintmax_t bytes) {
  if (bytes >= (1u << 20)) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

class FdCloser {
 public:
  explicit FdCloser(int fd) : fd_(fd) {}
  ~FdCloser() {
    if (fd_ >= 0) ::close(fd_);
  }
  FdCloser(const FdCloser&) = delete;
  FdCloser& operator=(const FdCloser&) = delete;

 private:
  int fd_;
};

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/// Walks the tree: keys must be scalars, each once per map; counts the values (aliases counted
/// each time they are used, so an alias bomb is refused before anything expands it).
void checkTree(const YAML::Node& n, const std::string& file, const std::string& path, std::size_t& count) {
  if (++count > kMaxYamlNodes)
    throw InputError(file, path, "more than " + std::to_string(kMaxYamlNodes) + " values",
                     "a smaller document (aliases count each time they are used)");
  if (n.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : n) checkTree(item, file, join(path, std::to_string(i++)), count);
  } else if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw InputError(file, join(path, "(key)"), describeNode(kv.first), "a plain key name (not a list or a map)");
      const std::string& key = kv.first.Scalar();
      if (!seen.insert(key).second)
        throw InputError(file, join(path, key), "(given twice)", "each key once in a map");
      checkTree(kv.second, file, join(path, key), count);
    }
  }
}

}  // namespace

std::string describeNode(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return n.Scalar().size() > 80 ? n.Scalar().substr(0, 80) + "..." : n.Scalar();
    case YAML::NodeType::Sequence: return "a list of " + std::to_string(n.size());
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Null: return "null";
    default: return "nothing";
  }
}

double finiteNumber(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) throw InputError(file, key, describeNode(n), "a number");
  double x = 0.0;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, key, n.Scalar(), "a number");
  }
  if (!std::isfinite(x)) throw InputError(file, key, n.Scalar(), "a finite number");
  return x;
}

std::string readInputFile(const fs::path& file, std::uintmax_t max_bytes, const std::string& key) {
  const std::string name = file.string();
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ELOOP) throw InputError(name, key, "a symbolic link loop", "a readable file");
    if (err == ENOENT || err == ENOTDIR) throw InputError(name, key, "(no such file)", "an existing, readable file");
    throw InputError(name, key, std::strerror(err), "a readable file");
  }
  if (!S_ISREG(st.st_mode)) throw InputError(name, key, kindOf(st.st_mode), "a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw InputError(name, key, sizeText(static_cast<std::uintmax_t>(st.st_size)),
                     "a file of at most " + sizeText(max_bytes));
  // O_NONBLOCK: if the path was swapped for a FIFO since stat, open does not wait for a writer.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) throw InputError(name, key, std::strerror(errno), "a readable file");
  const FdCloser closer(fd);
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw InputError(name, key, "not a regular file when opened", "a regular file");
  std::string out;
  out.resize(static_cast<std::size_t>(std::min<std::uintmax_t>(static_cast<std::uintmax_t>(st.st_size), max_bytes)) + 1);
  std::size_t got = 0;
  while (true) {
    if (got == out.size()) {
      if (got > max_bytes)
        throw InputError(name, key, "more than " + sizeText(max_bytes), "a file of at most " + sizeText(max_bytes));
      out.resize(std::min<std::uintmax_t>(out.size() * 2, max_bytes + 1));
    }
    const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(name, key, std::strerror(errno), "a readable file");
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes)
    throw InputError(name, key, "more than " + sizeText(max_bytes), "a file of at most " + sizeText(max_bytes));
  out.resize(got);
  return out;
}

YAML::Node parseYaml(std::string_view text, const std::string& file) {
  YAML::Node n;
  try {
    n = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", "line " + std::to_string(e.mark.line + 1), "valid YAML (" + e.msg + ")");
  }
  checkYamlTree(n, file);
  return n;
}

void checkYamlTree(const YAML::Node& n, const std::string& file, const std::string& prefix) {
  std::size_t count = 0;
  checkTree(n, file, prefix, count);
}

YAML::Node loadYamlFile(const fs::path& file) {
  YAML::Node n = parseYaml(readInputFile(file, kMaxYamlBytes), file.string());
  if (n.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!n.IsMap()) throw InputError(file.string(), "", describeNode(n), "a YAML map of keys at the top level");
  return n;
}

}  // namespace seahold::io
