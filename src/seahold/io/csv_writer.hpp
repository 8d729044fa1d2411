#pragma once
// Streaming CSV with a header row of named columns (units in the names, e.g. "x_m").
// Rows go through an AtomicFile: flushed on demand, renamed to the real name on close().
// Numbers are printed with %.9g (round-trip stable for the simulator's magnitudes); a
// non-finite number is refused (IoError), so no NaN ever reaches a result file.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "seahold/io/atomic_file.hpp"

namespace seahold::io {

class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns);
  std::size_t columns() const { return columns_.size(); }
  void row(std::span<const double> values);
  /// A row whose cells are already text (the caller formats them).
  void rowText(std::span<const std::string> cells);
  void flush() { file_.flush(); }
  void close() { file_.commit(); }
  /// Abandons the file (AtomicFile::discard): no partial file is left.
  void discard() { file_.discard(); }

 private:
  std::vector<std::string> columns_;
  AtomicFile file_;
  std::string line_;
};

/// Shortest decimal text of a finite double that reads back exactly is not needed here:
/// %.9g is used everywhere results are written.
std::string formatNumber(double v);

}  // namespace seahold::io
