#pragma once
// Sea-state scatter tables: occurrences of (significant height H_s, zero-crossing period T_z)
// classes, as in IACS Recommendation No. 34 (the North Atlantic table the SGISC use), read from
// CSV:
//
//   hs/tz, 3.5, 4.5, 5.5, ...     <- header: any label, then the T_z class centres [s]
//   0.5,   1.3, 133.7, 865.6, ... <- H_s class centre [m], occurrences (any non-negative numbers)
//
// Lines starting with '#' and blank lines are ignored. Errors throw
// cont::InputError(file, "row R, column C", reason) naming the file line R and the 1-based column.
// (The IACS table itself is not shipped: its numbers could not be verified here.)

#include <Eigen/Dense>
#include <string>
#include <string_view>
#include <vector>

namespace ship {

struct ScatterTable {
  std::string source;
  std::vector<double> significant_heights;    // H_s class centres [m], increasing
  std::vector<double> zero_crossing_periods;  // T_z class centres [s], increasing
  Eigen::MatrixXd occurrences;                // (H_s, T_z) >= 0

  double total() const { return occurrences.sum(); }
  /// occurrences / total: the probability of each sea state.
  Eigen::MatrixXd probabilities() const { return occurrences / total(); }
};

ScatterTable parse_scatter_table_csv(std::string_view text, std::string_view source);
ScatterTable read_scatter_table_csv(const std::string& path);

}  // namespace ship
