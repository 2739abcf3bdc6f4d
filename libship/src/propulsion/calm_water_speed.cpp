#include "ship/propulsion/calm_water_speed.hpp"

#include <cmath>
#include <sstream>

#include "cont/core/errors.hpp"

namespace ship {

namespace {

double rate_or_throw(const Ship& ship, double speed, const std::string& key, double shown,
                     const std::string& what) {
  if (!std::isfinite(speed) || speed <= 0.0)
    throw cont::InputError(
        ship.source(), key,
        what + " must be positive and finite, got " + cont::format_number(shown));
  const double n = propeller_rate_for_speed(
      ship.propeller().thrust_polynomial(ship.water_density()), ship.resistance(), speed);
  const auto& max_rate = ship.propeller().max_rate();
  if (std::isnan(n)) {
    throw cont::InputError(ship.source(), key,
                           "the propeller cannot reach " + what + " = " +
                               cont::format_number(shown) +
                               ": no positive rate gives T(u0; n) = R(u0)");
  }
  if (max_rate && n > *max_rate) {
    const double u_max = calm_water_speed(ship, *max_rate);
    const double fn_max = u_max / std::sqrt(kGravity * ship.length());
    throw cont::InputError(ship.source(), key,
                           "the propeller cannot reach " + what + " = " +
                               cont::format_number(shown) +
                               ": it needs n = " + cont::format_number(n) +
                               " 1/s > propeller.max_rate = " + cont::format_number(*max_rate) +
                               " 1/s; maximum reachable Fn = " + cont::format_number(fn_max) +
                               " (u0 = " + cont::format_number(u_max) + " m/s)");
  }
  return n;
}

}  // namespace

double thrust(const Ship& ship, double speed, double rate) {
  return ship.propeller().thrust(speed, rate, ship.water_density());
}

double propeller_rate_for_speed(const Ship& ship, double speed) {
  return rate_or_throw(ship, speed, "speed", speed, "calm-water speed u0 [m/s]");
}

double propeller_rate_for_froude_number(const Ship& ship, double fn) {
  return rate_or_throw(ship, fn * std::sqrt(kGravity * ship.length()), "fn", fn,
                       "nominal Froude number Fn");
}

double calm_water_speed(const Ship& ship, double rate) {
  if (!std::isfinite(rate) || rate <= 0.0)
    throw cont::InputError(ship.source(), "propeller rate",
                           "must be positive and finite [1/s], got " + cont::format_number(rate));
  const ThrustPolynomial tp = ship.propeller().thrust_polynomial(ship.water_density());
  const Resistance& r = ship.resistance();
  const auto g = [&](double u) { return tp(u, rate) - r(u); };
  if (g(0.0) <= 0.0) return 0.0;  // thrust at rest does not exceed the resistance at rest
  // Bracket the first sign change (the speed reached from rest): march in steps of
  // sqrt(g L)/100 up to Fn = 2, so that a narrow dip of g (a fitted resistance polynomial turning
  // over far beyond its range) is not stepped over, then in doubling steps.
  const double fine = 0.01 * std::sqrt(kGravity * ship.length());
  double lo = 0.0, hi = fine;
  while (g(hi) > 0.0) {
    lo = hi;
    hi = hi < 200.0 * fine ? hi + fine : 2.0 * hi;
    if (hi > 1000.0)
      throw cont::NumericalError("calm_water_speed",
                                 "no speed up to 1000 m/s balances thrust and resistance at n = " +
                                     cont::format_number(rate) + " 1/s (marching bracket search)");
  }
  // Safeguarded Newton: accept the Newton step only inside the bracket, else bisect.
  double u = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double gu = g(u);
    if (gu > 0.0)
      lo = u;
    else
      hi = u;
    const double dg = tp.tau1 * rate + 2.0 * tp.tau2 * u - r.derivative(u);
    double next = dg != 0.0 ? u - gu / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) <= 1e-14 * std::max(1.0, u) || hi - lo <= 1e-14 * std::max(1.0, u))
      return next;
    u = next;
  }
  throw cont::NumericalError(
      "calm_water_speed",
      "safeguarded Newton did not converge in 200 iterations at n = " + cont::format_number(rate) +
          " 1/s, bracket [" + cont::format_number(lo) + ", " + cont::format_number(hi) + "] m/s");
}

double nominal_froude_number(const Ship& ship, double rate) {
  return calm_water_speed(ship, rate) / std::sqrt(kGravity * ship.length());
}

}  // namespace ship
