#include "ship/forces/holtrop_mennen.hpp"

#include <algorithm>
#include <cmath>

#include "ship/forces/ittc1957.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

using std::exp;
using std::pow;
using std::sqrt;

HoltropMennen::HoltropMennen(const HoltropMennenHull& hull, double water_density,
                             double kinematic_viscosity)
    : hull_(hull), rho_(water_density), nu_(kinematic_viscosity) {
  const double L = hull.length, B = hull.breadth, V = hull.volume;
  const double T = 0.5 * (hull.draught_fore + hull.draught_aft);
  const double cm = hull.midship_coefficient, cwp = hull.waterplane_coefficient;
  const double lcb = hull.lcb_percent, abt = hull.bulb_area;
  c_.draught = T;
  c_.block = V / (L * B * T);
  const double cb = c_.block;
  const double cp = cb / cm;
  c_.prismatic = cp;
  // Length of the run (1982, eq. for L_R).
  c_.length_of_run = L * (1.0 - cp + 0.06 * cp * lcb / (4.0 * cp - 1.0));
  const double lr = c_.length_of_run;
  // Wetted surface of the hull (1982).
  c_.wetted_surface = hull.wetted_surface.value_or(
      L * (2.0 * T + B) * sqrt(cm) *
          (0.4530 + 0.4425 * cb - 0.2862 * cm - 0.003467 * B / T + 0.3696 * cwp) +
      2.38 * abt / cb);
  // Half angle of entrance of the waterline [deg] (1984).
  c_.entrance_half_angle_deg = hull.entrance_half_angle_deg.value_or(
      1.0 + 89.0 * exp(-pow(L / B, 0.80856) * pow(1.0 - cwp, 0.30484) *
                       pow(1.0 - cp - 0.0225 * lcb, 0.6367) * pow(lr / B, 0.34574) *
                       pow(100.0 * V / (L * L * L), 0.16302)));
  // Form factor of the hull (1984), c14 = 1 + 0.011 C_stern.
  const double c14 = 1.0 + 0.011 * hull.stern_shape;
  c_.form_factor = 0.93 + 0.487118 * c14 * pow(B / L, 1.06806) * pow(T / L, 0.46106) *
                              pow(L / lr, 0.121563) * pow(L * L * L / V, 0.36486) *
                              pow(1.0 - cp, -0.604247);
  // Wave resistance coefficients (1984).
  const double bl = B / L;
  c_.c7 = bl < 0.11 ? 0.229577 * pow(bl, 0.33333) : (bl <= 0.25 ? bl : 0.5 - 0.0625 * L / B);
  c_.c1 = 2223105.0 * pow(c_.c7, 3.78613) * pow(T / B, 1.07961) *
          pow(90.0 - c_.entrance_half_angle_deg, -1.37565);
  c_.c3 = abt > 0.0 ? 0.56 * pow(abt, 1.5) /
                          (B * T * (0.31 * sqrt(abt) + hull.draught_fore - hull.bulb_centre_height))
                    : 0.0;
  c_.c2 = exp(-1.89 * sqrt(c_.c3));
  c_.c5 = 1.0 - 0.8 * hull.transom_area / (B * T * cm);
  c_.c16 =
      cp < 0.8 ? 8.07981 * cp - 13.8673 * cp * cp + 6.984388 * cp * cp * cp : 1.73014 - 0.7067 * cp;
  c_.m1 = 0.0140407 * L / T - 1.75254 * std::cbrt(V) / L - 4.79323 * B / L - c_.c16;
  const double l3v = L * L * L / V;
  c_.c15 =
      l3v < 512.0 ? -1.69385 : (l3v < 1726.91 ? -1.69385 + (L / std::cbrt(V) - 8.0) / 2.36 : 0.0);
  c_.lambda = L / B < 12.0 ? 1.446 * cp - 0.03 * L / B : 1.446 * cp - 0.36;
  c_.c17 = 6919.3 * pow(cm, -1.3346) * pow(V / (L * L * L), 2.00977) * pow(L / B - 2.0, 1.40692);
  c_.m3 = -7.2035 * pow(B / L, 0.326869) * pow(T / B, 0.605375);
  // Model-ship correlation allowance (1982).
  const double c4 = std::min(hull.draught_fore / L, 0.04);
  c_.correlation_allowance = 0.006 * pow(L + 100.0, -0.16) - 0.00205 +
                             0.003 * sqrt(L / 7.5) * pow(cb, 4.0) * c_.c2 * (0.04 - c4);
}

double HoltropMennen::wave_resistance_a(double fn) const {
  const double m4 = c_.c15 * 0.4 * exp(-0.034 * pow(fn, -3.29));
  return c_.c1 * c_.c2 * c_.c5 * hull_.volume * rho_ * kGravity *
         exp(c_.m1 * pow(fn, -0.9) + m4 * std::cos(c_.lambda / (fn * fn)));
}

double HoltropMennen::wave_resistance_b(double fn) const {
  const double m4 = c_.c15 * 0.4 * exp(-0.034 * pow(fn, -3.29));
  return c_.c17 * c_.c2 * c_.c5 * hull_.volume * rho_ * kGravity *
         exp(c_.m3 * pow(fn, -0.9) + m4 * std::cos(c_.lambda / (fn * fn)));
}

double HoltropMennen::wave_resistance(double fn) const {
  if (fn <= 0.0) return 0.0;
  if (fn <= 0.40) return wave_resistance_a(fn);
  if (fn >= 0.55) return wave_resistance_b(fn);
  const double a = wave_resistance_a(0.40), b = wave_resistance_b(0.55);
  return a + (10.0 * fn - 4.0) * (b - a) / 1.5;
}

double HoltropMennen::viscous_resistance_coefficient(double speed) const {
  return c_.form_factor * ittc1957_friction_coefficient(speed * hull_.length / nu_) +
         c_.correlation_allowance;
}

HoltropMennenResistance HoltropMennen::resistance(double speed) const {
  HoltropMennenResistance r;
  if (speed <= 0.0) return r;
  const double q = 0.5 * rho_ * speed * speed;  // dynamic pressure
  r.froude_number = speed / sqrt(kGravity * hull_.length);
  r.friction_coefficient = ittc1957_friction_coefficient(speed * hull_.length / nu_);
  r.friction = q * c_.wetted_surface * r.friction_coefficient;
  r.appendage = q * hull_.appendage_area * hull_.appendage_form_factor * r.friction_coefficient;
  r.wave = wave_resistance(r.froude_number);
  const double abt = hull_.bulb_area;
  if (abt > 0.0) {
    const double tf = hull_.draught_fore, hb = hull_.bulb_centre_height;
    const double pb = 0.56 * sqrt(abt) / (tf - 1.5 * hb);
    const double fni = speed / sqrt(kGravity * (tf - hb - 0.25 * sqrt(abt)) + 0.15 * speed * speed);
    r.bulb = 0.11 * exp(-3.0 / (pb * pb)) * fni * fni * fni * pow(abt, 1.5) * rho_ * kGravity /
             (1.0 + fni * fni);
  }
  const double at = hull_.transom_area;
  if (at > 0.0) {
    const double b = hull_.breadth;
    const double fnt = speed / sqrt(2.0 * kGravity * at / (b + b * hull_.waterplane_coefficient));
    const double c6 = fnt < 5.0 ? 0.2 * (1.0 - 0.2 * fnt) : 0.0;
    r.transom = q * at * c6;
  }
  r.correlation = q * c_.wetted_surface * c_.correlation_allowance;
  r.total = r.friction * c_.form_factor + r.appendage + r.wave + r.bulb + r.transom + r.correlation;
  return r;
}

double holtrop_mennen_max_froude_number(double prismatic) {
  // (C_P, Fn_max) corners of table 1: container ships / destroyers to C_P 0.67, cargo liners to
  // 0.75, tankers and bulk carriers to 0.85.
  constexpr double kCp[] = {0.67, 0.75, 0.85}, kFn[] = {0.45, 0.30, 0.24};
  if (prismatic <= kCp[0]) return kFn[0];
  for (int i = 1; i < 3; ++i)
    if (prismatic <= kCp[i])
      return kFn[i - 1] + (prismatic - kCp[i - 1]) / (kCp[i] - kCp[i - 1]) * (kFn[i] - kFn[i - 1]);
  return kFn[2];
}

double holtrop_mennen_fit_froude_number(double prismatic) {
  constexpr double kWaveFormulaChange = 0.40;  // end of R_W-A (wave_resistance)
  return std::min(kWaveFormulaChange, holtrop_mennen_max_froude_number(prismatic));
}

}  // namespace ship
