#pragma once
// A depth-varying current: rows of (depth, north, east, down) read from a CSV file, linearly
// interpolated at the vehicle's depth and held at the end rows' values beyond them.
//
// CSV: a header line `depth_m,north_mps,east_mps,down_mps`, then one row per depth, depths
// strictly increasing, every field a finite number; at most 10000 rows.
#include <filesystem>
#include <vector>

#include "seahold/core/types.hpp"

namespace seahold::environment {

struct ProfileRow {
  double depth_m = 0.0;
  Vec3 current_ned = Vec3::Zero();  ///< m/s
};

class CurrentProfile {
 public:
  /// Rows sorted by strictly increasing depth (checked: throws seahold::InputError naming
  /// `source` and the row).
  CurrentProfile(std::vector<ProfileRow> rows, const std::string& source);
  /// Reads the CSV above; errors name the file, the line and what was wrong.
  static CurrentProfile load(const std::filesystem::path& file);

  /// Linear interpolation between the rows around depth_m (the end rows beyond them).
  Vec3 at(double depth_m) const;
  /// The row i at or above depth_m and the weight w of row i+1: at(d) = (1-w) row i + w row i+1
  /// (w = 0: row i alone, as beyond the end rows). For the per-row variations.
  std::pair<std::size_t, double> bracket(double depth_m) const;
  const std::vector<ProfileRow>& rows() const { return rows_; }

 private:
  std::vector<ProfileRow> rows_;
};

}  // namespace seahold::environment
