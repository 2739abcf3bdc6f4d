// [loading], [added_mass], [rudder], [autopilot], [roll_damping] and [manoeuvring] of a ship
// file: given values are checked, absent ones derived or estimated by the methods named in
// libship/SHIP_FORMAT.md (and in each coefficient's method string).

#include <cmath>
#include <string>
#include <vector>

#include "ship/forces/ikeda_roll_damping.hpp"
#include "ship/forces/surge_added_mass.hpp"
#include "ship/manoeuvring/clarke_derivatives.hpp"
#include "ship/manoeuvring/rudder_normal_force.hpp"
#include "ship/math/constants.hpp"
#include "ship/waves/regular_wave.hpp"
#include "ship_file_parts.hpp"

namespace ship::detail {

namespace {

// Prime-system derivatives a file may give (dynamics.hpp).
std::vector<std::string> manoeuvring_keys() {
  std::vector<std::string> keys = {"X_vv",   "X_vr",   "X_rr",   "X_phiphi",
                                   "Y_vdot", "Y_rdot", "N_vdot", "N_rdot"};
  for (const char* f : {"Y", "K", "N"})
    for (const char* term :
         {"v", "r", "p", "phi", "vvv", "rrr", "vvr", "vrr", "vvphi", "vphiphi", "rrphi", "rphiphi"})
      keys.push_back(std::string(f) + "_" + term);
  return keys;
}

// A value of table t (or absent table) with bounds; given -> recorded as given.
std::optional<double> bounded(const std::optional<TomlTable>& t, const std::string& key, double lo,
                              double hi, const std::string& what, const std::string& unit,
                              Record& rec) {
  if (!t) return std::nullopt;
  auto v = optional_in(*t, key, lo, hi, true, false, what);
  if (v) rec.given(t->dotted(key), *v, unit);
  return v;
}

}  // namespace

Dynamics read_dynamics(const TomlTable& root, const Particulars& p, double rho, double gm,
                       double kg, double midship_coefficient, double nu, Record& rec) {
  Dynamics d;
  const double L = p.length_bp, B = p.breadth, T = p.draught(), m = p.displacement;
  const double half_rho = 0.5 * rho;
  const bool gm_known = std::isfinite(gm) && gm > 0.0;

  // [loading]: radii of gyration about G ---------------------------------------------------
  const auto lo = root.table(
      "loading", {"roll_radius_of_gyration", "pitch_radius_of_gyration", "yaw_radius_of_gyration"});
  Inertia& in = d.inertia;
  const std::string rule =
      "rule of thumb of seakeeping practice (recalled, not checked against a published source)";
  // k_xx: given here, or settled with J_xx below (it depends on the roll period).
  const auto roll_radius_given =
      bounded(lo, "roll_radius_of_gyration", 0.0, B, "k_xx, at most B [m]", "m", rec);
  if (auto v = bounded(lo, "pitch_radius_of_gyration", 0.0, 0.5 * L, "k_yy, at most L_bp/2 [m]",
                       "m", rec)) {
    in.pitch_radius = *v;
  } else {
    in.pitch_radius = 0.25 * L;
    rec.estimated("loading.pitch_radius_of_gyration", in.pitch_radius, "m",
                  "k_yy = 0.25 L_bp, " + rule);
  }
  if (auto v = bounded(lo, "yaw_radius_of_gyration", 0.0, 0.5 * L, "k_zz, at most L_bp/2 [m]", "m",
                       rec)) {
    in.yaw_radius = *v;
  } else {
    in.yaw_radius = 0.25 * L;
    rec.estimated("loading.yaw_radius_of_gyration", in.yaw_radius, "m",
                  "k_zz = 0.25 L_bp, " + rule);
  }

  // [manoeuvring] (the given derivatives; the linear ones absent are estimated below) ---------
  const auto keys = manoeuvring_keys();
  if (const auto mt = root.table("manoeuvring", keys))
    for (const auto& k : keys)
      // Prime-system derivatives of ships are of order 0.001 to 1.
      if (auto v = mt->number_in(k, cont::Interval::closed(-10.0, 10.0),
                                 "dimensionless derivative in the prime system")) {
        d.manoeuvring[k] = *v;
        rec.given("manoeuvring." + k, *v, "-");
      }

  // [added_mass] ----------------------------------------------------------------------------
  const auto am = root.table("added_mass", {"surge", "sway", "roll", "yaw"});
  // At most 10 times the ship's mass (moment of inertia about the axis, with L_bp or B as the
  // radius): the added mass of a slender hull is a fraction of its mass.
  const auto nonneg = [&](const char* key, const char* unit) -> std::optional<double> {
    if (!am) return std::nullopt;
    const std::string k = key;
    const double radius = k == "yaw" ? L : k == "roll" ? B : 1.0;
    auto v = am->number_in(key, cont::Interval::closed(0.0, 10.0 * m * radius * radius),
                           std::string("[") + unit + "], at most 10 m" +
                               (k == "yaw"    ? " L_bp^2"
                                : k == "roll" ? " B^2"
                                              : ""));
    if (v) rec.given(std::string("added_mass.") + key, *v, unit);
    return v;
  };
  const LinearManoeuvringDerivatives clarke =
      clarke_linear_derivatives(L, B, T, p.block_coefficient);
  const std::string clarke_how =
      "Clarke, Gedling & Hine (1983) regression at L/B = " + fmt(L / B, 4) +
      ", B/T = " + fmt(B / T, 4) + ", C_b = " + fmt(p.block_coefficient, 4);
  if (auto v = nonneg("surge", "kg")) {
    in.surge_added_mass = *v;
  } else {
    const double k1 = lamb_longitudinal_added_mass_coefficient(L / B);
    in.surge_added_mass = k1 * m;
    rec.estimated("added_mass.surge", in.surge_added_mass, "kg",
                  "Lamb (1932, art. 373) prolate spheroid k1 = " + fmt(k1, 4) +
                      " at L/B = " + fmt(L / B, 4) + ", m_x = k1 m");
  }
  // Sway and yaw: m_y = -Y_vdot' (rho/2) L^3 and J_zz = -N_rdot' (rho/2) L^5, whichever of the
  // pair is given determines the other; neither: Clarke et al. (1983).
  const auto pair = [&](const char* mass_key, const char* unit, const char* derivative,
                        double scale, double clarke_value, double& target) {
    const std::string dkey = std::string("manoeuvring.") + derivative;
    if (auto v = nonneg(mass_key, unit)) {
      target = *v;
      if (!d.manoeuvring.count(derivative)) {
        d.manoeuvring[derivative] = -*v / scale;
        rec.derived(dkey, -*v / scale, "-",
                    std::string("-added_mass.") + mass_key + " / ((rho/2) L^n) (prime system)");
      }
    } else if (d.manoeuvring.count(derivative)) {
      target = -d.manoeuvring[derivative] * scale;
      if (target < 0.0)
        throw cont::InputError(root.source(), dkey,
                               "must not be positive (it is minus an added mass), got " +
                                   fmt(d.manoeuvring[derivative]));
      rec.derived(std::string("added_mass.") + mass_key, target, unit,
                  std::string("-") + derivative + "' (rho/2) L^n (prime system)");
    } else {
      target = -clarke_value * scale;
      d.manoeuvring[derivative] = clarke_value;
      rec.estimated(std::string("added_mass.") + mass_key, target, unit,
                    std::string("-") + derivative + "' (rho/2) L^n, " + clarke_how);
      rec.estimated(dkey, clarke_value, "-", clarke_how);
    }
  };
  pair("sway", "kg", "Y_vdot", half_rho * L * L * L, clarke.y_vdot, in.sway_added_mass);
  pair("yaw", "kg m^2", "N_rdot", half_rho * std::pow(L, 5), clarke.n_rdot, in.yaw_added_inertia);
  // Roll: I_xx + J_xx = m g GM (T_phi/2 pi)^2 (free roll at the natural period, T_phi given or
  // estimated) fixes whichever of k_xx, J_xx is not given; neither given: J_xx = 0.2 I_xx.
  const auto roll_added_given = nonneg("roll", "kg m^2");
  // Natural roll period: given; or from the given inertia, T = 2 pi sqrt((I_xx + J_xx)/(m g GM));
  // or the IMO weather-criterion estimate.
  if (p.roll_period) {
    d.roll_period = *p.roll_period;
  } else if (gm_known && roll_radius_given && roll_added_given) {
    const double inertia = m * *roll_radius_given * *roll_radius_given + *roll_added_given;
    d.roll_period = 2.0 * kPi * std::sqrt(inertia / (m * kGravity * gm));
    rec.derived("particulars.roll_period", d.roll_period, "s",
                "T_phi = 2 pi sqrt((m k_xx^2 + J_xx) / (m g GM)), free roll of the given inertia");
  } else if (gm_known && 0.373 + 0.023 * B / T - 0.043 * L / 100.0 > 0.0) {
    // IMO 2008 IS Code, Part A, 2.3.4 (weather criterion): T = 2 C B / sqrt(GM),
    // C = 0.373 + 0.023 B/d - 0.043 L_wl/100 (L_wl taken as L_bp; recalled, not checked).
    const double c = 0.373 + 0.023 * B / T - 0.043 * L / 100.0;
    d.roll_period = 2.0 * c * B / std::sqrt(gm);
    rec.estimated("particulars.roll_period", d.roll_period, "s",
                  "IMO 2008 IS Code 2.3.4: T = 2 C B / sqrt(GM), C = 0.373 + 0.023 B/d - 0.043 "
                  "L/100 = " +
                      fmt(c, 4));
  } else {
    d.roll_period = std::numeric_limits<double>::quiet_NaN();
  }

  const bool virtual_known = gm_known && std::isfinite(d.roll_period);
  const double virtual_inertia =
      virtual_known ? m * kGravity * gm * std::pow(d.roll_period / (2.0 * kPi), 2) : 0.0;
  const std::string free_roll =
      "free roll at the natural period, I_xx + J_xx = m g GM (T_phi/2 pi)^2";
  const std::string share =
      "default (key absent): added roll inertia J_xx = 0.2 I_xx, the middle of the usual 10-30 %";
  if (roll_radius_given) {
    in.roll_radius = *roll_radius_given;
    const double dry = m * in.roll_radius * in.roll_radius;
    if (roll_added_given) {
      in.roll_added_inertia = *roll_added_given;
    } else if (virtual_known) {
      if (!(virtual_inertia > dry))
        throw cont::InputError(root.source(), "loading.roll_radius_of_gyration",
                               "k_xx = " + fmt(in.roll_radius) +
                                   " m exceeds the virtual radius T_phi sqrt(g GM)/(2 pi) = " +
                                   fmt(std::sqrt(virtual_inertia / m)) + " m of the roll period " +
                                   fmt(d.roll_period) + " s and GM " + fmt(gm) +
                                   " m (the added roll inertia would be negative)");
      in.roll_added_inertia = virtual_inertia - dry;
      rec.derived("added_mass.roll", in.roll_added_inertia, "kg m^2",
                  "J_xx = m g GM (T_phi/2 pi)^2 - m k_xx^2, " + free_roll);
    } else {
      in.roll_added_inertia = 0.2 * dry;
      rec.estimated("added_mass.roll", in.roll_added_inertia, "kg m^2", share);
    }
  } else if (virtual_known) {
    if (roll_added_given) {
      if (!(virtual_inertia > *roll_added_given))
        throw cont::InputError(root.source(), "added_mass.roll",
                               "J_xx = " + fmt(*roll_added_given) +
                                   " kg m^2 exceeds the virtual roll inertia " +
                                   fmt(virtual_inertia) + " kg m^2 of the roll period and GM");
      in.roll_added_inertia = *roll_added_given;
      in.roll_radius = std::sqrt((virtual_inertia - in.roll_added_inertia) / m);
      rec.derived("loading.roll_radius_of_gyration", in.roll_radius, "m",
                  "k_xx = sqrt((m g GM (T_phi/2 pi)^2 - J_xx) / m), " + free_roll);
    } else {
      in.roll_radius = std::sqrt(virtual_inertia / (1.2 * m));
      in.roll_added_inertia = 0.2 * m * in.roll_radius * in.roll_radius;
      rec.estimated(
          "loading.roll_radius_of_gyration", in.roll_radius, "m",
          "k_xx = sqrt(m g GM (T_phi/2 pi)^2 / (1.2 m)): " + free_roll + " with J_xx = 0.2 I_xx");
      rec.estimated("added_mass.roll", in.roll_added_inertia, "kg m^2", share);
    }
  } else {
    in.roll_radius = 0.40 * B;
    rec.estimated("loading.roll_radius_of_gyration", in.roll_radius, "m",
                  "k_xx = 0.40 B (GM unknown), " + rule);
    in.roll_added_inertia = roll_added_given.value_or(0.2 * m * in.roll_radius * in.roll_radius);
    if (!roll_added_given) rec.estimated("added_mass.roll", in.roll_added_inertia, "kg m^2", share);
  }

  // [rudder] --------------------------------------------------------------------------------
  const auto ru = root.table(
      "rudder", {"area", "aspect_ratio", "x", "height", "max_angle_deg", "max_rate_deg"});
  Rudder& r = d.rudder;
  if (auto v = bounded(ru, "area", 0.0, 0.1 * L * T, "A_R [m^2], at most 0.1 L_bp d", "m^2", rec)) {
    r.area = *v;
  } else {
    r.area = L * T / 100.0 * (1.0 + 25.0 * (B / L) * (B / L));
    rec.estimated("rudder.area", r.area, "m^2",
                  "A_R = L d/100 (1 + 25 (B/L)^2), the DNV rules' minimum rudder area (recalled, "
                  "not checked)");
  }
  if (auto v = bounded(ru, "aspect_ratio", 0.0, 6.0, "Lambda = span^2/A_R", "-", rec)) {
    r.aspect_ratio = *v;
  } else {
    r.aspect_ratio = 1.8;
    rec.estimated("rudder.aspect_ratio", r.aspect_ratio, "-",
                  "default (key absent): Lambda = 1.8, typical of merchant-ship rudders (Son & "
                  "Nomoto 1982: 1.82; KVLCC2: 2.2); no published estimate");
  }
  if (ru && ru->has("x")) {
    r.x = *ru->number_in("x", cont::Interval::closed(-0.6 * L, 0.6 * L),
                         "centre of the rudder force from midship [m], within 0.6 L_bp");
    rec.given("rudder.x", r.x, "m");
  } else {
    r.x = -0.5 * L;
    rec.estimated("rudder.x", r.x, "m", "default (key absent): at the aft perpendicular, -L_bp/2");
  }
  if (auto v = bounded(ru, "height", 0.0, p.depth, "centre of the rudder force above the keel [m]",
                       "m", rec)) {
    r.height = *v;
  } else {
    r.height = 0.5 * p.draught_aft;
    rec.estimated("rudder.height", r.height, "m",
                  "default (key absent): half the aft draught (the rudder spans the draught)");
  }
  if (auto v = bounded(ru, "max_angle_deg", 0.0, 90.0, "largest rudder angle [deg]", "deg", rec)) {
    r.max_angle = *v * kDeg;
  } else {
    r.max_angle = 35.0 * kDeg;
    rec.estimated("rudder.max_angle_deg", 35.0, "deg",
                  "default (key absent): hard over 35 deg, SOLAS II-1 Reg. 29.3.2");
  }
  if (auto v =
          bounded(ru, "max_rate_deg", 0.0, 90.0, "largest rudder rate [deg/s]", "deg/s", rec)) {
    r.max_rate = *v * kDeg;
  } else {
    r.max_rate = 65.0 / 28.0 * kDeg;
    rec.estimated("rudder.max_rate_deg", 65.0 / 28.0, "deg/s",
                  "default (key absent): SOLAS II-1 Reg. 29.3.2, 35 deg one side to 30 deg the "
                  "other in 28 s");
  }
  r.normal_force_slope = fujii_normal_force_slope(r.aspect_ratio);
  rec.derived("rudder.normal_force_slope", r.normal_force_slope, "1/rad",
              "Fujii & Tsuda (1961): f_alpha = 6.13 Lambda / (Lambda + 2.25)");

  // [autopilot] -----------------------------------------------------------------------------
  const auto ap =
      root.table("autopilot", {"proportional_gain", "derivative_gain", "time_constant"});
  Autopilot& a = d.autopilot;
  if (auto v = bounded(ap, "proportional_gain", 0.0, 100.0, "K_P [-]", "-", rec)) {
    a.proportional_gain = *v;
  } else {
    a.proportional_gain = 1.0;
    rec.estimated("autopilot.proportional_gain", 1.0, "-", "default (key absent): K_P = 1");
  }
  if (ap && ap->has("derivative_gain")) {
    a.derivative_gain =
        *ap->number_in("derivative_gain", cont::Interval::closed(0.0, 1000.0), "K_D [s]");
    rec.given("autopilot.derivative_gain", a.derivative_gain, "s");
  } else {
    a.derivative_gain = 0.0;
    rec.estimated("autopilot.derivative_gain", 0.0, "s",
                  "default (key absent): K_D = 0, proportional autopilot");
  }
  if (auto v = bounded(ap, "time_constant", 0.0, 100.0, "T_E [s]", "s", rec)) {
    a.time_constant = *v;
  } else {
    a.time_constant = 2.5;
    rec.estimated("autopilot.time_constant", 2.5, "s",
                  "default (key absent): T_E = 2.5 s; no published estimate");
  }

  // [roll_damping]: extinction coefficients given, or the simple Ikeda formula of Kawahara,
  // Maekawa & Ikeda (forces/ikeda_roll_damping.hpp) with the bilge keels given here ----------
  const auto rd =
      root.table("roll_damping", {"a", "b", "b_deg", "bilge_keel_length", "bilge_keel_breadth"});
  const bool a_given = rd && rd->has("a");
  if (rd && !a_given && (rd->has("b") || rd->has("b_deg")))
    rd->fail("a", "missing; expected the extinction coefficient a [-] with b");
  if (a_given && (rd->has("bilge_keel_length") || rd->has("bilge_keel_breadth")))
    rd->fail("bilge_keel_length",
             "give the extinction coefficients a, b or the bilge keels (for the estimate of the "
             "roll damping), not both");
  if (a_given) {
    if (rd->has("b") && rd->has("b_deg"))
      rd->fail("b", "give b [1/rad] or b_deg [1/deg], not both");
    const double ea = *optional_in(*rd, "a", 0.0, 1.0, false, false, "extinction coefficient a");
    rec.given("roll_damping.a", ea, "-");
    double eb = 0.0;
    if (auto v =
            optional_in(*rd, "b", 0.0, 10.0, false, false, "extinction coefficient b [1/rad]")) {
      eb = *v;
      rec.given("roll_damping.b", eb, "1/rad");
    } else if (auto w = optional_in(*rd, "b_deg", 0.0, 10.0 * kDeg, false, false,
                                    "extinction coefficient b [1/deg]")) {
      eb = *w / kDeg;
      rec.given("roll_damping.b_deg", *w, "1/deg");
    }
    if (!std::isfinite(d.roll_period))
      rd->fail("a", "the natural roll frequency is unknown: give particulars.roll_period or GM");
    const double omega = 2.0 * kPi / d.roll_period;
    d.roll_damping = RollDamping::from_extinction(ea, eb, omega);
  } else {
    IkedaHull h;
    h.length = L;
    h.breadth = B;
    h.draught = T;
    h.block_coefficient = p.block_coefficient;
    h.midship_coefficient = midship_coefficient;
    h.roll_axis_depth = T - kg;
    if (rd && (rd->has("bilge_keel_length") || rd->has("bilge_keel_breadth"))) {
      if (!rd->has("bilge_keel_length") || !rd->has("bilge_keel_breadth"))
        rd->fail(rd->has("bilge_keel_length") ? "bilge_keel_breadth" : "bilge_keel_length",
                 "missing; give both the length and the breadth of the bilge keels");
      h.bilge_keel_length = *optional_in(*rd, "bilge_keel_length", 0.0, L, true, false,
                                         "length of one bilge keel [m], at most L_bp");
      h.bilge_keel_breadth = *optional_in(*rd, "bilge_keel_breadth", 0.0, 0.5 * B, true, false,
                                          "breadth of a bilge keel [m], at most B/2");
      rec.given("roll_damping.bilge_keel_length", h.bilge_keel_length, "m");
      rec.given("roll_damping.bilge_keel_breadth", h.bilge_keel_breadth, "m");
    }
    // Without G or the roll period there is nothing to estimate at: the models that need roll
    // damping reject such a ship (they also lack its restoring).
    if (std::isfinite(kg) && gm_known && std::isfinite(d.roll_period)) {
      const double omega = 2.0 * kPi / d.roll_period;
      const IkedaRollDampingEstimate e = estimate_roll_damping_ikeda(h, gm, omega, nu, kGravity);
      d.roll_damping = e.damping;
      std::string range;
      if (e.warnings.empty()) {
        range = "within the formula's range";
      } else {
        range = "WARNING: ";
        for (std::size_t i = 0; i < e.warnings.size(); ++i)
          range += (i ? ", " : "") + e.warnings[i];
        range +=
            " (outside its range the formula's regressions are evaluated at the nearest "
            "point of the range)";
      }
      const IkedaDamping& c = e.at_ten_degrees;
      const std::string how =
          "Ikeda's method, simple formula of Kawahara, Maekawa & Ikeda (STAB 2009) at zero speed "
          "and omega_phi = 2 pi/T_phi, " +
          range + (h.bilge_keel_length > 0.0 ? "" : "; no bilge keels") +
          "; B44_hat at 10 deg: friction " + fmt(c.friction, 3) + ", wave " + fmt(c.wave, 3) +
          ", eddy " + fmt(c.eddy, 3) + ", bilge keel " + fmt(c.bilge_keel, 3);
      rec.estimated("roll_damping.a", e.damping.extinction_a(), "-",
                    how +
                        " (a = pi omega_hat (B/GM) B1_hat, friction + wave + linear part of "
                        "the bilge keels)");
      rec.estimated("roll_damping.b", e.damping.extinction_b(), "1/rad",
                    "b = pi omega_hat (B/GM) dB44_hat/dphi_a, eddy + bilge keels (fitted over "
                    "1-20 deg, largest error of B44_hat " +
                        percent(e.fit_max_relative_error) + "); " + how);
    }
  }
  if (d.roll_damping) {
    rec.derived("roll_damping.alpha", d.roll_damping->alpha, "1/s",
                "alpha = a omega_phi / pi (energy balance over a swing; forces/roll_damping.hpp)");
    rec.derived("roll_damping.beta", d.roll_damping->beta, "1/rad", "beta = 3 b / 4");
  }

  // The linear manoeuvring derivatives not given: Clarke et al. (1983) ---------------------
  const std::pair<const char*, double> linear[] = {
      {"Y_v", clarke.y_v}, {"Y_r", clarke.y_r},       {"N_v", clarke.n_v},
      {"N_r", clarke.n_r}, {"Y_rdot", clarke.y_rdot}, {"N_vdot", clarke.n_vdot}};
  for (const auto& [k, v] : linear)
    if (!d.manoeuvring.count(k)) {
      d.manoeuvring[k] = v;
      rec.estimated(std::string("manoeuvring.") + k, v, "-", clarke_how);
    }
  return d;
}

}  // namespace ship::detail
