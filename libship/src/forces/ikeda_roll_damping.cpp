#include "ship/forces/ikeda_roll_damping.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ship/waves/regular_wave.hpp"

namespace ship {

namespace {

// The dimensionless arguments of the regressions (header; Roll_Damping.for names in comments).
struct Arguments {
  double bd = 0.0;         // B/d (BD, X1)
  double cb = 0.0;         // C_b (CB, X2)
  double cm = 0.0;         // C_M (CMID, X3)
  double ogd = 0.0;        // OG/d (OGD; X4 = 1 - OG/d)
  double omega_hat = 0.0;  // omega sqrt(B / 2g) (OMEGAHAT, X5)
  double bbkb = 0.0;       // b_BK / B (BBKB)
  double lbkl = 0.0;       // l_BK / L (LBKL)
};

struct Range {
  double lo, hi;
};
constexpr Range kBlock{0.5, 0.85}, kBreadthDraught{2.5, 4.5}, kRollAxis{-1.5, 0.2},
    kMidship{0.9, 0.99}, kKeelBreadth{0.01, 0.06}, kKeelLength{0.05, 0.4};
constexpr double kOmegaHatMax = 1.0;

Arguments arguments(const IkedaHull& h, double omega, double g) {
  Arguments x;
  x.bd = h.breadth / h.draught;
  x.cb = h.block_coefficient;
  x.cm = h.midship_coefficient;
  x.ogd = h.roll_axis_depth / h.draught;
  x.omega_hat = omega * std::sqrt(h.breadth / (2.0 * g));
  if (h.bilge_keel_length > 0.0) {
    x.bbkb = h.bilge_keel_breadth / h.breadth;
    x.lbkl = h.bilge_keel_length / h.length;
  }
  return x;
}

// Horner evaluation of c[0] x^n + c[1] x^(n-1) + ... + c[n] (coefficients as printed, highest
// power first).
template <std::size_t N>
double poly(const double (&c)[N], double x) {
  double s = 0.0;
  for (double ci : c) s = s * x + ci;
  return s;
}

// Wave component at zero speed (Roll_Damping.for, "Wave Component").
double wave_component(const Arguments& a) {
  const double x1 = a.bd, x2 = a.cb, x3 = a.cm, x4 = 1.0 - a.ogd, x5 = a.omega_hat;
  const double a111 = poly({-0.002222, 0.040871, -0.286866, 0.599424}, x1);
  const double a112 = poly({0.010185, -0.161176, 0.904989, -1.641389}, x1);
  const double a113 = poly({-0.015422, 0.220371, -1.084987, 1.834167}, x1);
  const double a121 = poly({-0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327}, x1);
  const double a122 = poly({0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778}, x1);
  const double a123 = poly({-0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508}, x1);
  const double a124 = poly({0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992}, x1);
  const double a131 = poly({0.192207, -2.787462, 12.507855, -14.764856}, x1);
  const double a132 = poly({-0.350563, 5.222348, -23.974852, 29.007851}, x1);
  const double a133 = poly({0.237096, -3.535062, 16.368376, -20.539908}, x1);
  const double a134 = poly({-0.067119, 0.966362, -4.407535, 5.894703}, x1);
  const double a11 = poly({a111, a112, a113}, x2);
  const double a12 = poly({a121, a122, a123, a124}, x2);
  const double a13 = poly({a131, a132, a133, a134}, x2);

  const double aa111 = poly({17.945, -166.294, 489.799, -493.142}, x1);
  const double aa112 = poly({-25.507, 236.275, -698.683, 701.494}, x1);
  const double aa113 = poly({9.077, -84.332, 249.983, -250.787}, x1);
  const double aa121 = poly({-16.872, 156.399, -460.689, 463.848}, x1);
  const double aa122 = poly({24.015, -222.507, 658.027, -660.665}, x1);
  const double aa123 = poly({-8.56, 79.549, -235.827, 236.579}, x1);
  const double aa11 = poly({aa111, aa112, aa113}, x2);
  const double aa12 = poly({aa121, aa122, aa123}, x2);
  const double aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0;

  const double a1 = poly({a11, a12, a13}, x4) * aa1;
  const double a2 = poly({-1.402, 7.189, -10.993, 9.45}, x4);

  const double a31 =
      poly({-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827}, x2);
  const double a32 = poly(
      {61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938, 4714.7918},
      x2);
  const double a33 = poly(
      {-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948, -10682.8619},
      x2);
  const double a34 = poly(
      {-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328, -4774.6414},
      x2);
  const double a35 = poly({709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259,
                           -457313.6939, 46600.823},
                          x2);
  const double a36 = poly({-822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508,
                           538548.1194, -55751.1528},
                          x2);
  const double a37 = poly({299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393,
                           -196679.7143, 20467.0904},
                          x2);
  const double aa311 = poly({-17.102, 41.495, -33.234, 8.8007}, x2) * x4 +
                       poly({36.566, -89.203, 71.8, -18.108}, x2);
  const double aa31 = poly({-0.3767, 3.39, -10.356, 11.588}, x1) * aa311;
  const double aa32 = poly({-0.0727, 0.7, -1.2818}, x1);
  const double xx4 = x4 - aa32;
  const double aa3 = aa31 * (poly({-1.05584, 12.688, -63.70534, 172.84571, -274.05701, 257.68705,
                                   -141.40915, 44.13177, -7.1654, 0.0},
                                  xx4) +
                             poly({-0.0495, 0.4518, -0.61655}, x1));
  const double a3 = poly({a31, a32, a33, a34, a35, a36, a37}, x4) + aa3;

  const double l = std::log(x5) - a3;
  return a1 / x5 * std::exp(-a2 * l * l / 1.44);
}

// Eddy component (Roll_Damping.for, "Eddy Component"); phi_a in radians.
double eddy_component(const Arguments& a, double amplitude) {
  const double cb = a.cb, bd = a.bd, ogd = a.ogd;
  const double fe1 = (-0.0182 * cb + 0.0155) * std::pow(bd - 1.8, 3);
  const double fe2 = poly({-79.414, 215.695, -215.883, 93.894, -14.848}, cb);
  const double ae = fe1 + fe2;
  const double be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd *
                     ((0.9717 * cb * cb - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
  const double be2 = (0.25 * ogd + 0.95) * ogd + poly({-219.2, 443.7, -283.3, 59.6}, cb);
  const double be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6;
  const double cr = ae * std::exp(be1 + be2 * std::pow(a.cm, be3));
  return 4.0 * a.omega_hat * amplitude / (3.0 * kPi * cb * bd * bd * bd) * cr;
}

// Bilge-keel component (Roll_Damping.for, "Bilge Keel Component"); the regression takes phi_a
// in degrees.
double bilge_keel_component(const Arguments& a, double amplitude) {
  if (a.lbkl == 0.0) return 0.0;
  const double cb = a.cb, bd = a.bd, ogd = a.ogd, bbkb = a.bbkb, lbkl = a.lbkl;
  const double phi = amplitude * 180.0 / kPi;
  const double fbk1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) * (bd - 2.83) - 2.21 * cb + 2.632;
  const double fbk2 = 0.00255 * phi * phi + 0.122 * phi + 0.4794;
  const double fbk3 = (-0.8913 * bbkb * bbkb - 0.0733 * bbkb) * lbkl * lbkl +
                      (5.2857 * bbkb * bbkb - 0.01185 * bbkb + 0.00189) * lbkl;
  const double abk = fbk1 * fbk2 * fbk3;
  const double bbk1 =
      (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phi * phi - 0.0425 * phi - 1.86) * ogd;
  const double bbk2 =
      -15.0 * bbkb + 1.2 * cb - 0.1 * bd - 0.0657 * ogd * ogd + 0.0586 * ogd + 1.6164;
  const double bbk3 = 2.5 * ogd + 15.75;
  return abk * std::exp(bbk1 + bbk2 * std::pow(a.cm, bbk3)) * a.omega_hat;
}

// Kato's laminar skin friction in Ikeda's form (header), dimensionless.
double friction_component(const IkedaHull& h, double omega, double amplitude, double nu, double g) {
  const double d = h.draught, B = h.breadth, L = h.length, cb = h.block_coefficient;
  const double period = 2.0 * kPi / omega;
  const double rf =
      d * ((0.887 + 0.145 * cb) * (1.7 + cb * B / d) - 2.0 * h.roll_axis_depth / d) / kPi;
  const double sf = L * (1.75 * d + cb * B);
  const double cf = 1.328 / std::sqrt(3.22 * rf * rf * amplitude * amplitude / (period * nu));
  // B_F / rho = 4/(3 pi) S_f r_f^3 phi_a omega C_f; B_F_hat = B_F / (rho L B^3 d C_b) sqrt(B/2g).
  const double bf = 4.0 / (3.0 * kPi) * sf * rf * rf * rf * amplitude * omega * cf;
  return bf / (L * B * B * B * d * cb) * std::sqrt(B / (2.0 * g));
}

IkedaDamping regressions(const Arguments& a, double amplitude) {
  IkedaDamping r;
  r.wave = wave_component(a);
  r.eddy = eddy_component(a, amplitude);
  r.bilge_keel = bilge_keel_component(a, amplitude);
  return r;
}

std::string four_digits(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

double clamp(double v, Range r) {
  return std::clamp(v, r.lo, r.hi);
}

}  // namespace

IkedaDamping simplified_ikeda(const IkedaHull& hull, double omega, double amplitude, double nu,
                              double gravity) {
  IkedaDamping r = regressions(arguments(hull, omega, gravity), amplitude);
  r.friction = friction_component(hull, omega, amplitude, nu, gravity);
  return r;
}

std::vector<std::string> simplified_ikeda_range_violations(const IkedaHull& hull, double omega,
                                                           double gravity) {
  const Arguments a = arguments(hull, omega, gravity);
  std::vector<std::string> out;
  const auto check = [&](const char* name, double v, Range r) {
    if (v < r.lo)
      out.push_back(std::string(name) + " = " + four_digits(v) + " < " + four_digits(r.lo));
    if (v > r.hi)
      out.push_back(std::string(name) + " = " + four_digits(v) + " > " + four_digits(r.hi));
  };
  check("C_b", a.cb, kBlock);
  check("B/d", a.bd, kBreadthDraught);
  check("OG/d", a.ogd, kRollAxis);
  check("C_M", a.cm, kMidship);
  check("omega_hat", a.omega_hat, {0.0, kOmegaHatMax});
  if (hull.bilge_keel_length > 0.0) {
    check("b_BK/B", a.bbkb, kKeelBreadth);
    check("l_BK/L", a.lbkl, kKeelLength);
  }
  return out;
}

IkedaDamping simplified_ikeda_within_range(const IkedaHull& hull, double omega, double amplitude,
                                           double nu, double gravity) {
  Arguments a = arguments(hull, omega, gravity);
  a.cb = clamp(a.cb, kBlock);
  a.bd = clamp(a.bd, kBreadthDraught);
  a.ogd = clamp(a.ogd, kRollAxis);
  a.cm = clamp(a.cm, kMidship);
  a.omega_hat = std::min(a.omega_hat, kOmegaHatMax);
  if (hull.bilge_keel_length > 0.0) {
    a.bbkb = clamp(a.bbkb, kKeelBreadth);
    a.lbkl = clamp(a.lbkl, kKeelLength);
  }
  IkedaDamping r = regressions(a, amplitude);
  r.friction = friction_component(hull, omega, amplitude, nu, gravity);
  return r;
}

IkedaRollDampingEstimate estimate_roll_damping_ikeda(const IkedaHull& hull, double gm, double omega,
                                                     double nu, double gravity) {
  IkedaRollDampingEstimate e;
  e.warnings = simplified_ikeda_range_violations(hull, omega, gravity);
  constexpr double deg = kPi / 180.0;
  e.at_ten_degrees = simplified_ikeda_within_range(hull, omega, 10.0 * deg, nu, gravity);
  // A regression that turns negative (it may at the edges of its range) is no damping: taken as
  // zero, and said so.
  IkedaDamping ten = e.at_ten_degrees;
  const auto no_negative = [&](double& v, const char* name) {
    if (v >= 0.0) return;
    e.warnings.push_back(std::string("the ") + name + " regression is negative (" + four_digits(v) +
                         " at 10 deg), taken as 0");
    v = 0.0;
  };
  no_negative(ten.wave, "wave");
  no_negative(ten.eddy, "eddy");

  // Least squares p + q phi of the bilge-keel component over phi = 1..20 deg.
  constexpr int n = 20;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  double phi[n], bk[n];
  for (int k = 0; k < n; ++k) {
    phi[k] = (k + 1) * deg;
    bk[k] =
        std::max(0.0, simplified_ikeda_within_range(hull, omega, phi[k], nu, gravity).bilge_keel);
    sx += phi[k];
    sy += bk[k];
    sxx += phi[k] * phi[k];
    sxy += phi[k] * bk[k];
  }
  double p = (sxx * sy - sx * sxy) / (n * sxx - sx * sx);
  double q = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  if (p < 0.0) {  // through the origin instead: no negative linear part
    p = 0.0;
    q = sxy / sxx;
  }

  const double linear = ten.friction + ten.wave + p;  // B1_hat
  const double slope = ten.eddy / (10.0 * deg) + q;   // c [1/rad]
  for (int k = 0; k < n; ++k) {
    const double exact = ten.friction + ten.wave + ten.eddy * phi[k] / (10.0 * deg) + bk[k];
    e.fit_max_relative_error =
        std::max(e.fit_max_relative_error, std::abs(linear + slope * phi[k] - exact) / exact);
  }
  const double omega_hat = omega * std::sqrt(hull.breadth / (2.0 * gravity));
  const double scale = kPi * omega_hat * hull.breadth / gm;
  e.damping = RollDamping::from_extinction(scale * linear, scale * slope, omega);
  return e;
}

}  // namespace ship
