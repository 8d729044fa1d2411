#pragma once
// A file that only appears under its real name when it is complete.
//
// Bytes go to "<path>.partial"; commit() flushes, checks that every byte reached the disk and
// renames it to <path>. An AtomicFile destroyed without commit() leaves the ".partial" file
// (so an interrupted run keeps the rows it had flushed) but never a file that looks whole.
// Every write error (full disk, file-size limit, unwritable folder) throws IoError.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace seahold::io {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  /// Pushes buffered bytes to the kernel so a killed process keeps them.
  void flush();
  /// Completes the file: flush, fsync, close and rename to its real name.
  void commit();

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path partialPath() const;

 private:
  [[noreturn]] void fail(const std::string& what);
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

/// Writes a whole file atomically.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace seahold::io
