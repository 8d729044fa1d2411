#include "seahold/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace seahold::io {

namespace fs = std::filesystem;

namespace {
// A file-size limit (ulimit -f) raises SIGXFSZ, which would kill the process before the write
// can report EFBIG. Ignoring it turns the limit into an ordinary write error.
void ignoreFileSizeSignal() {
  static const bool once = [] {
    std::signal(SIGXFSZ, SIG_IGN);
    return true;
  }();
  (void)once;
}
}  // namespace

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)) {
  ignoreFileSizeSignal();
  file_ = std::fopen(partialPath().c_str(), "wb");
  if (!file_) fail("cannot create");
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
}

fs::path AtomicFile::partialPath() const { return fs::path(path_.string() + ".partial"); }

void AtomicFile::fail(const std::string& what) {
  const std::string reason = errno ? std::strerror(errno) : "unknown error";
  throw IoError(what + " " + partialPath().string() + ": " + reason);
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) throw IoError("write to a closed file " + path_.string());
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("cannot write");
}

void AtomicFile::flush() {
  errno = 0;
  if (file_ && std::fflush(file_) != 0) fail("cannot write");
}

void AtomicFile::commit() {
  flush();
  errno = 0;
  if (::fsync(::fileno(file_)) != 0 && errno != EINVAL) fail("cannot sync");
  errno = 0;
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) fail("cannot close");
  std::error_code ec;
  fs::rename(partialPath(), path_, ec);
  if (ec) throw IoError("cannot rename " + partialPath().string() + " to " + path_.string() + ": " + ec.message());
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

}  // namespace seahold::io
