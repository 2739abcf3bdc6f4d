// libFuzzer target: the offsets-table CSV reader (ship::parse_offsets_csv) from memory. A
// rejected table must be a cont::InputError; an accepted one must keep the promises of
// offsets_table.hpp (else abort, so that libFuzzer saves the input).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "cont/core/errors.hpp"
#include "ship/hull/offsets_table.hpp"

namespace {

void require(bool promise, const char* what) {
  if (promise) return;
  std::fprintf(stderr, "fuzz_offsets_csv: false accept: %s\n", what);
  std::abort();
}

bool strictly_increasing(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ship::OffsetsTable t = ship::parse_offsets_csv(text, "fuzz.csv");
    require(strictly_increasing(t.stations), "stations not strictly increasing");
    require(strictly_increasing(t.waterlines), "waterlines not strictly increasing");
    require(!t.waterlines.empty() && t.waterlines.front() >= 0, "first waterline below the keel");
    require(t.deck.size() == t.stations.size(), "one deck height per station");
    require(t.half_breadth.rows() == static_cast<Eigen::Index>(t.stations.size()) &&
                t.half_breadth.cols() == static_cast<Eigen::Index>(t.waterlines.size()),
            "half-breadth table of stations x waterlines");
    for (const double x : t.stations) require(std::isfinite(x), "station not finite");
    for (const double z : t.deck) require(std::isfinite(z), "deck height not finite");
    for (Eigen::Index i = 0; i < t.half_breadth.size(); ++i) {
      const double y = t.half_breadth.data()[i];
      require(std::isnan(y) || (std::isfinite(y) && y >= 0), "half-breadth negative or infinite");
    }
  } catch (const cont::InputError&) {
    // the one handled outcome of a bad table: exit 2 with one line
  }
  return 0;
}
