#pragma once
// Hull offsets: half-breadths at stations (rows) and waterlines (columns), with the deck line,
// read from a CSV file referenced by the ship file (format in libship/SHIP_FORMAT.md):
//
//   x,     deck, 0.0,  0.5,  1.0,  2.0,  3.0       <- header: "x", "deck", waterline heights [m]
//   -17.25, 3.40, 0.00, 0.00, 0.10, 0.40, 0.70     <- station x [m from midship, + forward],
//   ...                                               deck-at-side height [m above keel],
//                                                     half-breadths [m] at the waterlines
//
// Lines starting with '#' and blank lines are ignored. Cells of waterlines above the first
// waterline at or above the deck may be left empty. Every problem throws
// cont::InputError(file, "row R, column C", reason) naming the file line R and the 1-based
// column C (or "row R" / "header" where a whole row is wrong).

#include <Eigen/Dense>
#include <string>
#include <string_view>
#include <vector>

namespace ship {

struct OffsetsTable {
  std::string source;              // file path or label, for errors
  std::vector<double> stations;    // x [m from midship, + forward], strictly increasing
  std::vector<double> waterlines;  // heights above the keel [m], strictly increasing, first >= 0
  std::vector<double> deck;        // deck-at-side height of each station [m above keel]
  Eigen::MatrixXd half_breadth;  // (station, waterline) [m] >= 0; NaN where left empty (above deck)
};

/// Parses offsets CSV text; `source` names it in errors.
OffsetsTable parse_offsets_csv(std::string_view text, std::string_view source);

/// Reads an offsets CSV file.
OffsetsTable read_offsets_csv(const std::string& path);

}  // namespace ship
