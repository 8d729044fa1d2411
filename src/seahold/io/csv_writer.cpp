#include "seahold/io/csv_writer.hpp"

#include <cmath>
#include <cstdio>

namespace seahold::io {

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : columns_(std::move(columns)), file_(path) {
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  file_.write(header + "\n");
}

void CsvWriter::row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw IoError(file_.path().string() + ": row has " + std::to_string(values.size()) +
                  " values for " + std::to_string(columns_.size()) + " columns");
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      throw IoError(file_.path().string() + ": non-finite value in column " + columns_[i]);
    if (i) line_ += ',';
    line_ += formatNumber(values[i]);
  }
  line_ += '\n';
  file_.write(line_);
}

void CsvWriter::rowText(std::span<const std::string> cells) {
  if (cells.size() != columns_.size())
    throw IoError(file_.path().string() + ": row has " + std::to_string(cells.size()) +
                  " cells for " + std::to_string(columns_.size()) + " columns");
  line_.clear();
  for (std::size_t i = 0; i < cells.size(); ++i) line_ += (i ? "," : "") + cells[i];
  line_ += '\n';
  file_.write(line_);
}

}  // namespace seahold::io
