#include "seahold/environment/current_profile.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "seahold/core/error.hpp"

namespace seahold::environment {

namespace {

constexpr std::size_t kMaxRows = 10000;
constexpr std::size_t kMaxLine = 1024;
const char* kHeader = "depth_m,north_mps,east_mps,down_mps";

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && (s[b] == ' ' || s[b] == '\t')) ++b;
  return s.substr(b);
}

}  // namespace

CurrentProfile::CurrentProfile(std::vector<ProfileRow> rows, const std::string& source) : rows_(std::move(rows)) {
  if (rows_.empty()) throw InputError(source, "rows", "none", "at least one row depth_m,north_mps,east_mps,down_mps");
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const auto& r = rows_[i];
    if (!std::isfinite(r.depth_m) || !r.current_ned.allFinite())
      throw InputError(source, fmt::format("row {}", i + 1), "a non-finite number", "finite depth and current");
    if (i > 0 && !(r.depth_m > rows_[i - 1].depth_m))
      throw InputError(source, fmt::format("row {}", i + 1), fmt::format("depth {} after {}", r.depth_m, rows_[i - 1].depth_m),
                       "depths in strictly increasing order");
  }
}

CurrentProfile CurrentProfile::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(name, "current.file", name, "an existing regular CSV file");
  std::ifstream in(file);
  if (!in) throw InputError(name, "current.file", name, "a readable CSV file");
  std::string line;
  if (!std::getline(in, line) || trim(line) != kHeader)
    throw InputError(name, "line 1", trim(line.substr(0, 80)), std::string("the header ") + kHeader);
  std::vector<ProfileRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.size() > kMaxLine) throw InputError(name, fmt::format("line {}", number), "a line too long", "4 numbers");
    line = trim(line);
    if (line.empty()) continue;
    if (rows.size() == kMaxRows)
      throw InputError(name, fmt::format("line {}", number), "more rows", fmt::format("at most {} rows", kMaxRows));
    double v[4];
    std::size_t field = 0, begin = 0;
    for (; field < 4; ++field) {
      // The last field runs to the end of the line: a fifth field makes it "a finite number" error.
      const std::size_t end = field < 3 ? line.find(',', begin) : line.size();
      if (end == std::string::npos) break;
      const std::string text = trim(line.substr(begin, end - begin));
      const auto [ptr, err] = std::from_chars(text.data(), text.data() + text.size(), v[field]);
      if (text.empty() || err != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v[field]))
        throw InputError(name, fmt::format("line {}, column {}", number, field + 1), text.empty() ? "(empty)" : text,
                         "a finite number");
      begin = end + 1;
    }
    if (field < 4)
      throw InputError(name, fmt::format("line {}", number), line.substr(0, 80), "4 comma-separated numbers (a column is missing)");
    rows.push_back({v[0], Vec3(v[1], v[2], v[3])});
  }
  return CurrentProfile(std::move(rows), name);
}

std::pair<std::size_t, double> CurrentProfile::bracket(double depth_m) const {
  if (rows_.size() == 1 || depth_m <= rows_.front().depth_m) return {0, 0.0};
  if (depth_m >= rows_.back().depth_m) return {rows_.size() - 1, 0.0};
  const auto it = std::upper_bound(rows_.begin(), rows_.end(), depth_m,
                                   [](double d, const ProfileRow& r) { return d < r.depth_m; });
  const std::size_t i = static_cast<std::size_t>(it - rows_.begin()) - 1;
  return {i, (depth_m - rows_[i].depth_m) / (rows_[i + 1].depth_m - rows_[i].depth_m)};
}

Vec3 CurrentProfile::at(double depth_m) const {
  const auto [i, w] = bracket(depth_m);
  if (w == 0.0) return rows_[i].current_ned;
  return (1.0 - w) * rows_[i].current_ned + w * rows_[i + 1].current_ned;
}

}  // namespace seahold::environment
