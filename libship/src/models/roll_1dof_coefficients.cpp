#include "ship/models/roll_1dof_coefficients.hpp"

#include <cmath>
#include <sstream>

#include "cont/core/errors.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

double linear_roll_damping(double extinction_a, double natural_frequency) {
  return extinction_a * natural_frequency / kPi;
}

double quadratic_roll_damping(double extinction_b) {
  return 0.75 * extinction_b;
}

double extinction_b_per_radian(double extinction_b_per_degree) {
  return extinction_b_per_degree * 180.0 / kPi;
}

double equivalent_linear_roll_damping(double extinction_a, double extinction_b,
                                      double natural_frequency, double amplitude) {
  return natural_frequency / kPi * (extinction_a + extinction_b * amplitude);
}

double RollCoefficients::roll_period() const {
  return 2.0 * kPi / natural_frequency;
}

namespace {

void check_finite(const char* key, double v) {
  if (!std::isfinite(v)) throw cont::InputError("roll", key, "must be a finite number");
}

}  // namespace

RollCoefficients roll_coefficients(const Ship& ship, const RollInputs& in) {
  RollCoefficients c;
  auto& prov = c.provenance;

  // Natural roll frequency.
  double period = 0.0;
  if (in.roll_period) {
    period = *in.roll_period;
    if (!(period > 0.0) || !std::isfinite(period))
      throw cont::InputError(
          "roll", "roll_period",
          "the natural roll period must be > 0 s, got " + cont::format_number(period));
    prov.push_back({"roll.roll_period", period, "s", Provenance::Given, "given on input"});
  } else if (std::isfinite(ship.dynamics().roll_period)) {
    // The ship's period: given, or derived / estimated by the ship file (dynamics.hpp).
    period = ship.dynamics().roll_period;
    const Coefficient* k = ship.find_coefficient("particulars.roll_period");
    prov.push_back({"roll.roll_period", period, "s", k ? k->provenance : Provenance::Given,
                    k ? k->method : std::string()});
  } else {
    throw cont::InputError(ship.source(), "particulars.roll_period",
                           "the roll models need the natural roll period T_phi [s]; give it (or "
                           "GM or KG) in the ship file, or on input");
  }
  c.natural_frequency = 2.0 * kPi / period;
  prov.push_back({"roll.natural_frequency", c.natural_frequency, "rad/s", Provenance::Derived,
                  "omega = 2 pi / T_phi"});

  // Damping from the extinction coefficients (per swing, radians; header): given on input, else
  // the ship's (given in its file or estimated by Ikeda's method; ship.roll_damping()).
  const auto& ship_damping = ship.roll_damping();
  if (!ship_damping && !(in.extinction_a && in.extinction_b))
    throw cont::InputError(ship.source(), "roll_damping",
                           "the ship has no roll damping (its GM or KG is unknown); give the "
                           "extinction coefficients a and b on input");
  const auto from_ship = [&](const std::optional<double>& given, double ship_value, const char* key,
                             const char* ship_key, const char* unit) {
    if (given) {
      check_finite(key, *given);
      prov.push_back(
          {std::string("roll.") + key, *given, unit, Provenance::Given, "given on input"});
      return *given;
    }
    const Coefficient* k = ship.find_coefficient(ship_key);
    prov.push_back({std::string("roll.") + key, ship_value, unit,
                    k ? k->provenance : Provenance::Derived,
                    std::string(ship_key) + (k ? ": " + k->method : std::string())});
    return ship_value;
  };
  c.extinction_a = from_ship(in.extinction_a, ship_damping ? ship_damping->extinction_a() : 0.0,
                             "extinction_a", "roll_damping.a", "-");
  const bool b_deg_given = ship.find_coefficient("roll_damping.b_deg") != nullptr;
  c.extinction_b =
      from_ship(in.extinction_b, ship_damping ? ship_damping->extinction_b() : 0.0, "extinction_b",
                b_deg_given ? "roll_damping.b_deg" : "roll_damping.b", "1/rad");
  if (c.extinction_a < 0.0)
    throw cont::InputError("roll", "extinction_a",
                           "the linear extinction coefficient must be >= 0, got " +
                               cont::format_number(c.extinction_a));
  if (c.extinction_b < 0.0)
    throw cont::InputError("roll", "extinction_b",
                           "the quadratic extinction coefficient must be >= 0, got " +
                               cont::format_number(c.extinction_b));
  c.damping = linear_roll_damping(c.extinction_a, c.natural_frequency);
  c.quadratic_damping = quadratic_roll_damping(c.extinction_b);
  prov.push_back({"roll.damping", c.damping, "1/s", Provenance::Derived,
                  "alpha = a omega / pi (decrement per swing of 2 alpha phi')"});
  prov.push_back({"roll.quadratic_damping", c.quadratic_damping, "1/rad", Provenance::Derived,
                  "c2 = 3 b / 4 (decrement per swing of c2 phi'|phi'|)"});

  const auto take = [&](const std::optional<double>& given, double assumed, const char* key,
                        const char* unit, const std::string& assumption) {
    if (given) {
      check_finite(key, *given);
      prov.push_back(
          {std::string("roll.") + key, *given, unit, Provenance::Given, "given on input"});
      return *given;
    }
    prov.push_back({std::string("roll.") + key, assumed, unit, Provenance::Estimated, assumption});
    return assumed;
  };
  c.gm_variation =
      take(in.gm_variation, kAssumedGmVariation, "gm_variation", "-",
           "estimated: assumed M = 0.3 (GM in waves is not computed for this ship yet)");
  if (c.gm_variation < 0.0)
    throw cont::InputError(
        "roll", "gm_variation",
        "the GM variation amplitude M must be >= 0, got " + cont::format_number(c.gm_variation));
  c.gz_cubic = take(in.gz_cubic, kAssumedGzCubic, "gz_cubic", "1/rad^2",
                    "estimated: assumed beta = 0 (linear restoring; the GZ curve of this ship "
                    "is not computed yet)");
  c.wave_slope_coefficient =
      take(in.wave_slope_coefficient, kAssumedWaveSlopeCoefficient, "wave_slope_coefficient", "-",
           "estimated: assumed gamma = 1 (full wave slope)");
  return c;
}

double fit_gz_cubic(const std::vector<double>& heel, const std::vector<double>& gz, double gm,
                    double max_angle) {
  if (heel.size() != gz.size())
    throw cont::InputError("gz", "table",
                           "heel and GZ columns differ in length (" + std::to_string(heel.size()) +
                               " and " + std::to_string(gz.size()) + ")");
  if (!(gm > 0.0)) throw cont::InputError("gz", "gm", "GM must be > 0 for a cubic fit");
  // Least squares of r = GZ/GM - phi against phi^3: beta = sum(r phi^3) / sum(phi^6).
  double num = 0.0, den = 0.0;
  int used = 0;
  for (std::size_t i = 0; i < heel.size(); ++i) {
    const double phi = heel[i];
    if (std::abs(phi) > max_angle || phi == 0.0) continue;
    const double p3 = phi * phi * phi;
    num += (gz[i] / gm - phi) * p3;
    den += p3 * p3;
    ++used;
  }
  if (used < 2)
    throw cont::InputError("gz", "table",
                           "fewer than two non-zero heel angles within " +
                               cont::format_number(max_angle) + " rad for the cubic fit");
  return num / den;
}

}  // namespace ship
