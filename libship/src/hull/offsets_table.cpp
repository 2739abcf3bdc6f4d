#include "ship/hull/offsets_table.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "../detail/csv_cells.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/input_file.hpp"

namespace ship {

namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(std::size_t row, std::size_t column, const std::string& reason) const {
    throw cont::InputError(source_,
                           "row " + std::to_string(row) +
                               (column ? ", column " + std::to_string(column) : std::string()),
                           reason);
  }
  double number(const std::string& cell, std::size_t row, std::size_t column,
                const std::string& what) const {
    if (cell.empty()) fail(row, column, "missing " + what);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != cell.size() || !std::isfinite(v))
      fail(row, column, "expected a finite number (" + what + "), got \"" + cell + "\"");
    return v;
  }

 private:
  std::string source_;
};

}  // namespace

OffsetsTable parse_offsets_csv(std::string_view text, std::string_view source_view) {
  OffsetsTable t;
  t.source = std::string(source_view);
  const Reader r(t.source);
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
  if (rows.empty())
    throw cont::InputError(
        t.source, "header",
        "empty offsets table; expected a header \"x, deck, <waterline heights>\"");
  const auto& [hrow, header] = rows.front();
  if (header.size() < 4)
    r.fail(hrow, 0,
           "header needs \"x\", \"deck\" and at least two waterline heights, got " +
               std::to_string(header.size()) + " columns");
  if (header[0] != "x")
    r.fail(hrow, 1, "expected \"x\" (station position), got \"" + header[0] + "\"");
  if (header[1] != "deck")
    r.fail(hrow, 2,
           "missing deck: expected \"deck\" (deck-at-side height), got \"" + header[1] + "\"");
  for (std::size_t c = 2; c < header.size(); ++c) {
    const double z = r.number(header[c], hrow, c + 1, "waterline height [m above keel]");
    if (z < 0.0)
      r.fail(hrow, c + 1,
             "waterline height " + cont::format_number(z) + " m is below the keel (< 0)");
    if (!t.waterlines.empty() && !(z > t.waterlines.back()))
      r.fail(hrow, c + 1,
             "waterline heights must increase strictly; " + cont::format_number(z) + " m follows " +
                 cont::format_number(t.waterlines.back()) + " m");
    t.waterlines.push_back(z);
  }
  const std::size_t nw = t.waterlines.size(), columns = nw + 2;
  if (rows.size() < 3)
    r.fail(rows.back().first, 0,
           "needs at least two stations, got " + std::to_string(rows.size() - 1));
  // A finer table resolves the hull no better and only slows every integration over it.
  constexpr std::size_t kMaxStations = 2000, kMaxWaterlines = 500;
  if (rows.size() - 1 > kMaxStations)
    r.fail(rows[kMaxStations + 1].first, 0,
           "at most " + std::to_string(kMaxStations) + " stations, got " +
               std::to_string(rows.size() - 1));
  if (nw > kMaxWaterlines)
    r.fail(hrow, kMaxWaterlines + 3,
           "at most " + std::to_string(kMaxWaterlines) + " waterlines, got " + std::to_string(nw));
  t.half_breadth.resize(static_cast<Eigen::Index>(rows.size() - 1), static_cast<Eigen::Index>(nw));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& [row, cells] = rows[i];
    if (cells.size() != columns)
      r.fail(row, 0,
             "ragged table: " + std::to_string(cells.size()) + " cells but the header has " +
                 std::to_string(columns) + " (trailing empty cells need their commas)");
    const double x = r.number(cells[0], row, 1, "station x [m from midship]");
    if (!t.stations.empty() && !(x > t.stations.back()))
      r.fail(row, 1,
             "stations must increase strictly from aft to forward; x = " + cont::format_number(x) +
                 " m follows " + cont::format_number(t.stations.back()) + " m");
    t.stations.push_back(x);
    if (cells[1].empty())
      r.fail(row, 2, "missing deck height of station x = " + cont::format_number(x) + " m");
    const double deck = r.number(cells[1], row, 2, "deck height [m above keel]");
    if (!(deck > t.waterlines.front()) || deck > t.waterlines.back())
      r.fail(row, 2,
             "deck height " + cont::format_number(deck) +
                 " m must lie above the first waterline (" +
                 cont::format_number(t.waterlines.front()) + " m) and not above the last (" +
                 cont::format_number(t.waterlines.back()) + " m)");
    t.deck.push_back(deck);
    const Eigen::Index si = static_cast<Eigen::Index>(i - 1);
    for (std::size_t j = 0; j < nw; ++j) {
      const std::size_t column = j + 3;
      const std::string& cell = cells[j + 2];
      // Needed: every waterline up to the first one at or above the deck.
      const bool needed = j == 0 || t.waterlines[j - 1] < deck;
      if (cell.empty()) {
        if (needed)
          r.fail(row, column,
                 "missing half-breadth at waterline " + cont::format_number(t.waterlines[j]) +
                     " m (needed up to the first waterline at or above the deck, " +
                     cont::format_number(deck) + " m)");
        t.half_breadth(si, static_cast<Eigen::Index>(j)) = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      const double y = r.number(cell, row, column, "half-breadth [m]");
      if (y < 0.0) r.fail(row, column, "negative half-breadth " + cont::format_number(y) + " m");
      t.half_breadth(si, static_cast<Eigen::Index>(j)) = y;
    }
  }
  return t;
}

OffsetsTable read_offsets_csv(const std::string& path) {
  return parse_offsets_csv(cont::read_input_file(path, path, "offsets"), path);
}

}  // namespace ship
