#include "ship/waves/scatter_table.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "../detail/csv_cells.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/input_file.hpp"

namespace ship {

ScatterTable parse_scatter_table_csv(std::string_view text, std::string_view source) {
  ScatterTable t;
  t.source = std::string(source);
  const auto fail = [&](std::size_t row, std::size_t col, const std::string& why) {
    throw cont::InputError(
        t.source,
        "row " + std::to_string(row) + (col ? ", column " + std::to_string(col) : std::string()),
        why);
  };
  const auto number = [&](const std::string& cell, std::size_t row, std::size_t col,
                          const char* what) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (cell.empty() || used != cell.size() || !std::isfinite(v))
      fail(row, col, std::string("expected a finite number (") + what + "), got \"" + cell + "\"");
    return v;
  };
  std::vector<std::pair<std::size_t, std::vector<std::string>>> rows;
  std::size_t line_no = 0, pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    ++line_no;
    const std::string line = detail::trim(text.substr(pos, end - pos));
    if (!line.empty() && line[0] != '#') rows.emplace_back(line_no, detail::split_cells(line));
    if (end == text.size()) break;
    pos = end + 1;
  }
  if (rows.size() < 2)
    throw cont::InputError(t.source, "header",
                           "expected a header row of T_z classes and at least one H_s row");
  const auto& [hrow, header] = rows.front();
  if (header.size() < 2) fail(hrow, 0, "the header needs a label and at least one T_z class");
  for (std::size_t c = 1; c < header.size(); ++c) {
    const double tz = number(header[c], hrow, c + 1, "T_z class centre [s]");
    if (!(tz > 0.0)) fail(hrow, c + 1, "T_z must be positive");
    if (!t.zero_crossing_periods.empty() && !(tz > t.zero_crossing_periods.back()))
      fail(hrow, c + 1, "T_z classes must increase strictly");
    t.zero_crossing_periods.push_back(tz);
  }
  const std::size_t nt = t.zero_crossing_periods.size();
  // Each cell is a sea state to analyse; IACS Rec. 34 has 16 x 17 of them.
  constexpr std::size_t kMaxClasses = 100;
  if (nt > kMaxClasses)
    fail(hrow, kMaxClasses + 2,
         "at most " + std::to_string(kMaxClasses) + " T_z classes, got " + std::to_string(nt));
  if (rows.size() - 1 > kMaxClasses)
    fail(rows[kMaxClasses + 1].first, 0,
         "at most " + std::to_string(kMaxClasses) + " H_s classes, got " +
             std::to_string(rows.size() - 1));
  t.occurrences.resize(static_cast<Eigen::Index>(rows.size() - 1), static_cast<Eigen::Index>(nt));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& [row, cells] = rows[i];
    if (cells.size() != nt + 1)
      fail(row, 0,
           "ragged table: " + std::to_string(cells.size()) + " cells but the header has " +
               std::to_string(nt + 1));
    const double hs = number(cells[0], row, 1, "H_s class centre [m]");
    if (!(hs > 0.0)) fail(row, 1, "H_s must be positive");
    if (!t.significant_heights.empty() && !(hs > t.significant_heights.back()))
      fail(row, 1, "H_s classes must increase strictly");
    t.significant_heights.push_back(hs);
    for (std::size_t j = 0; j < nt; ++j) {
      const double v = number(cells[j + 1], row, j + 2, "occurrences");
      if (v < 0.0) fail(row, j + 2, "occurrences must not be negative");
      t.occurrences(static_cast<Eigen::Index>(i - 1), static_cast<Eigen::Index>(j)) = v;
    }
  }
  if (!(t.total() > 0.0))
    throw cont::InputError(t.source, "occurrences", "all occurrences are zero");
  return t;
}

ScatterTable read_scatter_table_csv(const std::string& path) {
  return parse_scatter_table_csv(cont::read_input_file(path, path, "scatter table"), path);
}

}  // namespace ship
