#pragma once
// Pieces of the ship-file reader shared by its source files (private to libship): the record of
// coefficients with provenance, checked numbers, and the readers of the larger tables.

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cont/core/errors.hpp"
#include "cont/core/interval.hpp"
#include "ship/definition/dynamics.hpp"
#include "ship/definition/particulars.hpp"
#include "ship/definition/provenance.hpp"
#include "ship/hull/hull.hpp"
#include "ship/hull/hull_geometry.hpp"
#include "toml_table.hpp"

namespace ship::detail {

// Relative tolerance of the consistency checks between particulars and hull geometry.
constexpr double kConsistencyTolerance = 0.02;
constexpr double kDefaultDensity = 1025.0;        // sea water [kg/m^3]
constexpr double kDefaultViscosity = 1.18831e-6;  // sea water at 15 deg C [m^2/s] (ITTC)
// Holtrop-Mennen fit without `degree`: the lowest degree up to kFitMaxDegree within
// kFitTolerance, a warning above it.
constexpr double kFitTolerance = 0.05;
constexpr int kFitMinDegree = 3;
constexpr int kFitMaxDegree = 10;
constexpr double kDefaultWakeFroudeNumber = 0.35;  // speed at which w_P is estimated
constexpr int kDefaultParametricStations = 41;
constexpr int kDefaultWigleyStations = 101;
constexpr int kDefaultWigleyWaterlines = 21;
constexpr int kDefaultOffsetsSubdivisions = 4;

// Documented ranges (SHIP_FORMAT.md) shared by several keys.
constexpr double kMaxLength = 500.0;  // L_bp [m]; the longest ships are about 400 m
constexpr double kMaxMass = 1e9;      // displacement [kg]; the largest ships are about 6e8 kg
// Form coefficients C_b, C_M, C_WP: real hulls lie above 0.3; below 0.1 a hull is a plank.
inline const cont::Interval kCoefficientRange{0.1, 1.0, false, false};
// Resistance polynomial: at most this many coefficients (degree 11).
constexpr std::size_t kMaxPolynomialCoefficients = 12;
// Stations, waterlines and table rows of a hull: beyond this the hull is not better resolved,
// only slower to integrate.
constexpr int kMaxStations = 2000;

inline std::string fmt(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

inline std::string percent(double fraction) {
  return fmt(100.0 * fraction, 3) + "%";
}

// The list of coefficients with provenance, and the [sources] notes of the file.
class Record {
 public:
  explicit Record(std::map<std::string, std::string> notes) : notes_(std::move(notes)) {}

  void given(const std::string& key, double value, const std::string& unit) {
    Coefficient c{key, value, unit, Provenance::Given, ""};
    if (auto it = notes_.find(key); it != notes_.end()) {
      const std::string& note = it->second;
      const std::string tag = "estimated:";
      if (note.compare(0, tag.size(), tag) == 0) {
        c.provenance = Provenance::Estimated;
        c.method = note.substr(tag.size());
        c.method.erase(0, c.method.find_first_not_of(' '));
      } else {
        c.method = note;
      }
      used_.push_back(key);
    }
    list_.push_back(std::move(c));
  }
  void derived(const std::string& key, double value, const std::string& unit, std::string method) {
    list_.push_back({key, value, unit, Provenance::Derived, std::move(method)});
  }
  void estimated(const std::string& key, double value, const std::string& unit,
                 std::string method) {
    list_.push_back({key, value, unit, Provenance::Estimated, std::move(method)});
  }
  /// Every [sources] key must name a value given in the file.
  void check_notes_used(const std::string& source) const {
    for (const auto& [key, note] : notes_)
      if (std::find(used_.begin(), used_.end(), key) == used_.end())
        throw cont::InputError(source, "sources." + key,
                               "names no value given in this file; [sources] keys are dotted keys "
                               "of given values, e.g. \"particulars.length_bp\"");
  }
  const Coefficient* find(const std::string& key) const {
    for (const auto& c : list_)
      if (c.key == key) return &c;
    return nullptr;
  }
  std::vector<Coefficient> take() { return std::move(list_); }

 private:
  std::map<std::string, std::string> notes_;
  std::vector<std::string> used_;
  std::vector<Coefficient> list_;
};

// Checked numbers of a ship file, each with its documented range (SHIP_FORMAT.md).
inline double required_in(const TomlTable& t, const std::string& key, const cont::Interval& range,
                          const std::string& what) {
  if (auto v = t.number_in(key, range, what)) return *v;
  t.fail(key, "missing; expected " + what);
}

inline std::optional<double> optional_in(const TomlTable& t, const std::string& key,
                                         const cont::Interval& range, const std::string& what) {
  return t.number_in(key, range, what);
}

inline std::optional<double> optional_in(const TomlTable& t, const std::string& key, double lo,
                                         double hi, bool lo_open, bool hi_open,
                                         const std::string& what) {
  return t.number_in(key, cont::Interval{lo, hi, lo_open, hi_open}, what);
}

inline std::string polynomial_unit(std::size_t i) {
  if (i == 0) return "N";
  if (i == 1) return "N s/m";
  return "N s^" + std::to_string(i) + "/m^" + std::to_string(i);
}

inline double relative_difference(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

struct HullResult {
  Hull hull;              // calm-water sections S(x), B(x), d(x) at the stations
  HullGeometry geometry;  // the hull up to the deck
  double midship_coefficient = 0.0, waterplane_coefficient = 0.0;
};

/// Reads [hull]: the hull form, its calm-water sections and its geometry up to the deck.
HullResult read_hull(const TomlTable& root, const Particulars& p, double rho,
                     const std::optional<double>& displacement,
                     const std::optional<double>& block_coefficient,
                     const std::optional<double>& midship_coefficient,
                     const std::optional<double>& waterplane_coefficient, Record& rec);

/// Calm-water hydrostatics of the hull at the design draughts (KB, BM, KM, waterplane), recorded
/// as derived; the centre of gravity for hydrostatics: lcg (given, else the LCB) and kg (KM - GM
/// when GM is given, else the given KG, else NaN). `km_estimated`: the hull up to the deck is an
/// estimate (Lewis sections of `sections` and `parametric`), whose KM may be tens of percent off,
/// so a given KG and GM are not checked against each other.
void derive_hydrostatics(const TomlTable& particulars, const Particulars& p,
                         const HullGeometry& geometry, double rho, bool km_estimated, Record& rec,
                         double& lcg, double& kg);

/// Reads [loading], [added_mass], [rudder], [autopilot], [roll_damping] and [manoeuvring]
/// (read_dynamics.cpp). `gm` is the metacentric height used for roll (NaN if unknown).
/// `kg` (height of G above the keel, NaN if unknown), `midship_coefficient` and the kinematic
/// viscosity `nu` feed the roll-damping estimate.
Dynamics read_dynamics(const TomlTable& root, const Particulars& p, double rho, double gm,
                       double kg, double midship_coefficient, double nu, Record& rec);

}  // namespace ship::detail
