// Ship files: TOML -> validated particulars, hull, resistance, propeller, added mass, with the
// provenance of every number. The format is documented key by key in libship/SHIP_FORMAT.md;
// keep the two in step.

#include "ship/definition/ship_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "cont/core/errors.hpp"
#include "cont/core/input_file.hpp"
#include "ship/detail/builtin_ships.hpp"
#include "ship/forces/holtrop_mennen.hpp"
#include "ship/hull/form_coefficients.hpp"
#include "ship/hull/sectional_area_curve.hpp"
#include "ship/propulsion/holtrop_propulsion_factors.hpp"
#include "ship/propulsion/wageningen_b.hpp"
#include "ship/waves/regular_wave.hpp"
#include "ship_file_parts.hpp"
#include "toml_table.hpp"

namespace ship {

namespace {

using namespace detail;

struct ResistanceOptions {
  HoltropMennenHull holtrop;  // also used for the wake and thrust-deduction estimates
  bool holtrop_method = false;
  std::optional<double> max_froude_number;  // else holtrop_mennen_fit_froude_number(C_P)
  std::optional<int> degree;                // else the lowest that fits (ship_file_parts.hpp)
};

// particulars.kg or .gm of the override replaces both of the file's, with its [sources] note.
void apply_loading_override(toml::table& root, const LoadingOverride& loading) {
  toml::table* particulars = root["particulars"].as_table();
  if (!particulars) return;  // the reader reports the missing table
  particulars->erase("kg");
  particulars->erase("gm");
  const char* key = loading.kg ? "kg" : "gm";
  particulars->insert_or_assign(key, loading.kg ? *loading.kg : *loading.gm);
  if (!root["sources"].as_table()) root.insert_or_assign("sources", toml::table{});
  toml::table& sources = *root["sources"].as_table();
  sources.erase("particulars.kg");
  sources.erase("particulars.gm");
  sources.insert_or_assign(std::string("particulars.") + key,
                           std::string("loading set from outside the ship file (--") + key + ")");
}

}  // namespace

namespace {
Ship parse_ship_file(std::string_view toml_text, std::string_view source_view,
                     const LoadingOverride& loading);
}  // namespace

Ship parse_ship(std::string_view toml_text, std::string_view source_view,
                const LoadingOverride& loading) {
  try {
    return parse_ship_file(toml_text, source_view, loading);
  } catch (const cont::InputError& e) {
    // --kg / --gm replace the file's value: an error about it names the flag, not the file.
    const bool kg = loading.kg && e.key() == "particulars.kg";
    const bool gm = loading.gm && e.key() == "particulars.gm";
    if (kg || gm)
      throw cont::InputError(kg ? "--kg" : "--gm",
                             cont::shortest_text(kg ? *loading.kg : *loading.gm),
                             e.reason() + " (" + std::string(source_view) + ")");
    throw;
  }
}

namespace {
Ship parse_ship_file(std::string_view toml_text, std::string_view source_view,
                     const LoadingOverride& loading) {
  const std::string source(source_view);
  toml::table root_table;
  try {
    root_table = toml::parse(toml_text, source_view);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw cont::InputError(
        source, "line " + std::to_string(where.line) + ", column " + std::to_string(where.column),
        "not valid TOML: " + std::string(e.description()));
  }
  if (!loading.empty()) apply_loading_override(root_table, loading);
  const TomlTable root(
      root_table, "", source,
      {"name", "description", "water", "particulars", "hull", "resistance", "propeller",
       "added_mass", "loading", "rudder", "autopilot", "roll_damping", "manoeuvring", "sources"});

  // [sources]: where given values come from (shown by `capsize ship check`).
  std::map<std::string, std::string> notes;
  if (auto s = root.table("sources", {"*"}))
    for (auto& [k, v] : s->string_entries()) notes[k] = v;
  Record rec(std::move(notes));

  Ship::Data data;
  data.source = source;
  const auto name = root.string("name");
  if (!name || name->empty())
    root.fail("name", "missing; expected the ship's name as a non-empty string");
  data.name = *name;
  data.description = root.string("description").value_or("");

  // [water] -------------------------------------------------------------------------------
  data.water_density = kDefaultDensity;
  data.kinematic_viscosity = kDefaultViscosity;
  std::optional<double> rho_given, nu_given;
  if (auto w = root.table("water", {"density", "kinematic_viscosity"})) {
    rho_given = optional_in(*w, "density", 900.0, 1100.0, false, false, "water density [kg/m^3]");
    nu_given = optional_in(*w, "kinematic_viscosity", 1e-7, 1e-4, false, false,
                           "kinematic viscosity [m^2/s]");
  }
  if (rho_given) {
    data.water_density = *rho_given;
    rec.given("water.density", *rho_given, "kg/m^3");
  } else {
    rec.estimated("water.density", kDefaultDensity, "kg/m^3",
                  "default (key absent): sea water 1025 kg/m^3");
  }
  if (nu_given) {
    data.kinematic_viscosity = *nu_given;
    rec.given("water.kinematic_viscosity", *nu_given, "m^2/s");
  } else {
    rec.estimated("water.kinematic_viscosity", kDefaultViscosity, "m^2/s",
                  "default (key absent): sea water at 15 deg C (ITTC)");
  }
  const double rho = data.water_density;

  // [particulars] -------------------------------------------------------------------------
  auto pt = root.table("particulars",
                       {"length_bp", "breadth", "depth", "draught", "draught_fore", "draught_aft",
                        "displacement", "block_coefficient", "lcg", "kg", "gm", "roll_period",
                        "midship_coefficient", "waterplane_coefficient"});
  if (!pt)
    root.fail("particulars",
              "missing; expected a table [particulars] (length_bp, breadth, depth, draught, ...)");
  Particulars& p = data.particulars;
  p.length_bp = required_in(*pt, "length_bp", cont::Interval::closed(1.0, kMaxLength),
                            "length between perpendiculars [m]");
  rec.given("particulars.length_bp", p.length_bp, "m");
  p.breadth =
      required_in(*pt, "breadth", cont::Interval::half_open(0.02 * p.length_bp, p.length_bp),
                  "moulded breadth [m], from 0.02 L_bp to below L_bp");
  rec.given("particulars.breadth", p.breadth, "m");
  p.depth = required_in(*pt, "depth", cont::Interval::closed(0.01 * p.length_bp, p.length_bp),
                        "moulded depth [m], from 0.01 L_bp to L_bp");
  // Below a hundredth of the depth the sections degenerate (and the TOML may say 5e-324).
  const cont::Interval draught_range{0.01 * p.depth, std::numeric_limits<double>::infinity()};
  rec.given("particulars.depth", p.depth, "m");
  const bool has_mean = pt->has("draught");
  const bool has_fore = pt->has("draught_fore"), has_aft = pt->has("draught_aft");
  if (has_mean && (has_fore || has_aft))
    pt->fail("draught",
             "give either draught (even keel) or draught_fore and draught_aft, not both");
  if (has_mean) {
    p.draught_fore = p.draught_aft =
        required_in(*pt, "draught", draught_range, "mean draught [m], at least 0.01 depth");
    rec.given("particulars.draught", p.draught_fore, "m");
  } else if (has_fore || has_aft) {
    p.draught_fore = required_in(*pt, "draught_fore", draught_range,
                                 "draught at the forward perpendicular [m], at least 0.01 depth");
    p.draught_aft = required_in(*pt, "draught_aft", draught_range,
                                "draught at the aft perpendicular [m], at least 0.01 depth");
    rec.given("particulars.draught_fore", p.draught_fore, "m");
    rec.given("particulars.draught_aft", p.draught_aft, "m");
  } else {
    pt->fail("draught",
             "missing; expected draught [m] (even keel) or draught_fore and draught_aft");
  }
  for (const auto& [key, value] : {std::pair{has_mean ? "draught" : "draught_fore", p.draught_fore},
                                   std::pair{has_mean ? "draught" : "draught_aft", p.draught_aft}})
    if (value > p.depth)
      pt->fail(key, "draught " + fmt(value) + " m exceeds the depth " + fmt(p.depth) + " m");
  if (!has_mean)
    rec.derived("particulars.draught", p.draught(), "m", "(draught_fore + draught_aft)/2");
  const auto displacement = optional_in(*pt, "displacement", cont::Interval::positive(kMaxMass),
                                        "mass displacement [kg]");
  const auto block =
      optional_in(*pt, "block_coefficient", kCoefficientRange, "block coefficient C_b");
  p.lcg = pt->number("lcg");
  if (p.lcg && std::abs(*p.lcg) >= 0.5 * p.length_bp)
    pt->fail("lcg", "must lie within the ship, |lcg| < L_bp/2 = " + fmt(0.5 * p.length_bp) +
                        " m (from midship, + forward), got " + fmt(*p.lcg));
  // G at most half a depth above the deck (a purse seiner's KG is 1.09 D), GM within the
  // breadth: beyond them no loading of a ship is meant.
  p.kg = optional_in(*pt, "kg", cont::Interval::positive(1.5 * p.depth),
                     "height of G above the keel [m], at most 1.5 depth");
  p.gm = optional_in(*pt, "gm", cont::Interval::closed(-0.5 * p.breadth, p.breadth),
                     "metacentric height [m], from -B/2 to B");
  p.roll_period = optional_in(*pt, "roll_period", cont::Interval::closed(0.3, 100.0),
                              "natural roll period [s]");
  const auto cm_given =
      optional_in(*pt, "midship_coefficient", kCoefficientRange, "midship coefficient C_M");
  const auto cwp_given =
      optional_in(*pt, "waterplane_coefficient", kCoefficientRange, "waterplane coefficient C_WP");
  if (displacement) rec.given("particulars.displacement", *displacement, "kg");
  if (block) rec.given("particulars.block_coefficient", *block, "-");
  if (p.lcg) rec.given("particulars.lcg", *p.lcg, "m");
  if (p.kg) rec.given("particulars.kg", *p.kg, "m");
  if (p.gm) rec.given("particulars.gm", *p.gm, "m");
  if (p.roll_period) rec.given("particulars.roll_period", *p.roll_period, "s");
  if (cm_given) rec.given("particulars.midship_coefficient", *cm_given, "-");
  if (cwp_given) rec.given("particulars.waterplane_coefficient", *cwp_given, "-");

  // [hull] and its consistency with the particulars --------------------------------------
  const double L = p.length_bp, B = p.breadth, T = p.draught();
  HullResult hr = read_hull(root, p, rho, displacement, block, cm_given, cwp_given, rec);
  data.hull = hr.hull;
  data.geometry = hr.geometry;
  const double volume = data.hull.volume();
  rec.derived("hull.volume", volume, "m^3", "integral of S(x) over the stations");
  if (displacement) {
    if (relative_difference(*displacement, rho * volume) > kConsistencyTolerance)
      pt->fail("displacement", "inconsistent with the hull: " + fmt(*displacement) +
                                   " kg vs rho x hull volume = " + fmt(rho * volume) + " kg (" +
                                   percent(relative_difference(*displacement, rho * volume)) +
                                   " apart, tolerance " + percent(kConsistencyTolerance) + ")");
    p.displacement = *displacement;
  } else {
    p.displacement = rho * volume;
    rec.derived("particulars.displacement", p.displacement, "kg", "rho x hull volume");
  }
  const double cb_hull = volume / (L * B * T);
  if (block) {
    if (relative_difference(*block, cb_hull) > kConsistencyTolerance)
      pt->fail("block_coefficient", "inconsistent with the hull: " + fmt(*block) +
                                        " vs hull volume / (L_bp B draught) = " + fmt(cb_hull) +
                                        " (tolerance " + percent(kConsistencyTolerance) + ")");
    p.block_coefficient = *block;
  } else {
    p.block_coefficient = cb_hull;
    rec.derived("particulars.block_coefficient", cb_hull, "-", "hull volume / (L_bp B draught)");
  }
  p.lcb = data.hull.lcb();
  rec.derived("particulars.lcb", p.lcb, "m", "centroid of the sectional areas S(x)");
  if (p.lcg && std::abs(*p.lcg - p.lcb) > kConsistencyTolerance * L)
    pt->fail("lcg", "inconsistent with the hull: lcg = " + fmt(*p.lcg) +
                        " m but the hull's LCB is " + fmt(p.lcb) +
                        " m (in calm-water equilibrium G lies above B; tolerance " +
                        percent(kConsistencyTolerance) + " of L_bp)");
  const HullForm form = data.hull.form();
  const bool analytic = form == HullForm::Box || form == HullForm::Wigley ||
                        form == HullForm::Sections || form == HullForm::Offsets;
  if (analytic) {
    if (cm_given && relative_difference(*cm_given, hr.midship_coefficient) > kConsistencyTolerance)
      pt->fail("midship_coefficient", "inconsistent with the hull: " + fmt(*cm_given) + " vs " +
                                          fmt(hr.midship_coefficient) + " from the sections");
    if (cwp_given &&
        relative_difference(*cwp_given, hr.waterplane_coefficient) > kConsistencyTolerance)
      pt->fail("waterplane_coefficient", "inconsistent with the hull: " + fmt(*cwp_given) + " vs " +
                                             fmt(hr.waterplane_coefficient) + " from the sections");
    if (!cm_given)
      rec.derived("particulars.midship_coefficient", hr.midship_coefficient, "-",
                  "largest sectional area / (breadth x draught) of that station");
    if (!cwp_given)
      rec.derived("particulars.waterplane_coefficient", hr.waterplane_coefficient, "-",
                  "waterplane area of the stations / (L_bp B)");
  }
  const double cm = cm_given.value_or(hr.midship_coefficient);
  const double cwp = cwp_given.value_or(hr.waterplane_coefficient);
  rec.derived("particulars.prismatic_coefficient", p.block_coefficient / cm, "-", "C_b / C_M");
  derive_hydrostatics(*pt, p, data.geometry, rho,
                      form == HullForm::Sections || form == HullForm::Parametric, rec, data.lcg,
                      data.kg);

  // [resistance] --------------------------------------------------------------------------
  auto rt = root.table(
      "resistance", {"polynomial", "method", "max_froude_number", "degree", "waterline_length",
                     "appendage_area", "appendage_form_factor", "transom_area", "bulb_area",
                     "bulb_centre_height", "stern_shape", "wetted_surface", "entrance_half_angle"});
  if (!rt)
    root.fail("resistance",
              "missing; expected a table [resistance] with polynomial = [r0, r1, ...] "
              "or method = \"holtrop-mennen\"");
  ResistanceOptions ro;
  HoltropMennenHull& hm = ro.holtrop;
  hm.length = L;
  hm.breadth = B;
  hm.draught_fore = p.draught_fore;
  hm.draught_aft = p.draught_aft;
  hm.volume = p.displacement / rho;
  hm.midship_coefficient = cm;
  hm.waterplane_coefficient = cwp;
  const auto method = rt->string("method");
  const bool has_poly = rt->has("polynomial");
  if (has_poly && method)
    rt->fail("method", "give either polynomial = [...] or method = \"holtrop-mennen\", not both");
  if (method) {
    if (*method != "holtrop-mennen")
      rt->fail("method", "expected \"holtrop-mennen\", got \"" + *method + "\"");
    ro.holtrop_method = true;
    if (auto v = optional_in(*rt, "max_froude_number", 0.1, 1.2, false, false,
                             "upper end of the fit range")) {
      ro.max_froude_number = *v;
      rec.given("resistance.max_froude_number", *v, "-");
    }
    if (auto d = rt->integer("degree")) {
      if (*d < kFitMinDegree || *d > kFitMaxDegree)
        rt->fail("degree", "must lie in [" + std::to_string(kFitMinDegree) + ", " +
                               std::to_string(kFitMaxDegree) + "], got " + std::to_string(*d));
      ro.degree = static_cast<int>(*d);
      rec.given("resistance.degree", *ro.degree, "-");
    }
    if (auto v = optional_in(*rt, "waterline_length", 0.9 * L, 1.2 * L, false, false,
                             "L_WL, between 0.9 and 1.2 L_bp [m]")) {
      hm.length = *v;
      rec.given("resistance.waterline_length", *v, "m");
    }
    const auto nonneg = [&](const char* key, double& target, const char* unit, double hi,
                            const char* what) {
      if (auto v = rt->number_in(key, cont::Interval::closed(0.0, hi), what)) {
        target = *v;
        rec.given(std::string("resistance.") + key, *v, unit);
      }
    };
    nonneg("appendage_area", hm.appendage_area, "m^2", L * B,
           "wetted area of the appendages [m^2], at most L_bp B");
    nonneg("transom_area", hm.transom_area, "m^2", B * T, "immersed transom area [m^2]");
    nonneg("bulb_area", hm.bulb_area, "m^2", B * T, "transverse bulb area [m^2]");
    nonneg("bulb_centre_height", hm.bulb_centre_height, "m", p.depth,
           "height of the bulb's centre above the keel [m]");
    if (hm.transom_area >= B * T * cm)
      rt->fail("transom_area",
               "must be smaller than the midship section area " + fmt(B * T * cm) + " m^2");
    if (hm.bulb_area > 0.0 && !rt->has("bulb_centre_height"))
      rt->fail("bulb_centre_height", "missing; needed with bulb_area > 0 [m above keel]");
    if (hm.bulb_area > 0.0 && hm.bulb_centre_height >= p.draught_fore / 1.5)
      rt->fail("bulb_centre_height", "must be below draught_fore / 1.5 (Holtrop's bulb emergence)");
    if (auto v = optional_in(*rt, "appendage_form_factor", 1.0, 5.0, false, false,
                             "(1 + k2), Holtrop's table 1.3 to 3.0")) {
      hm.appendage_form_factor = *v;
      rec.given("resistance.appendage_form_factor", *v, "-");
    } else if (hm.appendage_area > 0.0) {
      rt->fail("appendage_form_factor",
               "missing; needed with appendage_area > 0 (Holtrop: rudder behind skeg 1.5-2.0, "
               "bilge keels 1.4)");
    }
    if (auto v = rt->number("stern_shape")) {
      if (*v != -25.0 && *v != -10.0 && *v != 0.0 && *v != 10.0)
        rt->fail("stern_shape",
                 "Holtrop's C_stern is -25 (pram with gondola), -10 (V sections), 0 (normal) or 10 "
                 "(U sections), got " +
                     fmt(*v));
      hm.stern_shape = *v;
      rec.given("resistance.stern_shape", *v, "-");
    }
    if (auto v = optional_in(*rt, "wetted_surface",
                             cont::Interval::positive(2.0 * L * (B + 2.0 * p.depth)),
                             "wetted surface of the hull [m^2], at most 2 L_bp (B + 2 depth)")) {
      hm.wetted_surface = *v;
      rec.given("resistance.wetted_surface", *v, "m^2");
    }
    if (auto v = optional_in(*rt, "entrance_half_angle", 0.0, 89.0, true, false,
                             "half angle of entrance [deg]")) {
      hm.entrance_half_angle_deg = *v;
      rec.given("resistance.entrance_half_angle", *v, "deg");
    }
  } else {
    for (const char* key :
         {"max_froude_number", "degree", "waterline_length", "appendage_area",
          "appendage_form_factor", "transom_area", "bulb_area", "bulb_centre_height", "stern_shape",
          "wetted_surface", "entrance_half_angle"})
      if (rt->has(key)) rt->fail(key, "only with method = \"holtrop-mennen\"");
  }
  hm.lcb_percent = 100.0 * p.lcb / hm.length;
  const HoltropMennen holtrop(hm, rho, data.kinematic_viscosity);
  const double sqrt_gl = std::sqrt(kGravity * L);
  const bool holtrop_defined = std::isfinite(holtrop.coefficients().form_factor) &&
                               std::isfinite(holtrop.coefficients().c1) &&
                               std::isfinite(holtrop.resistance(0.5 * sqrt_gl).total);
  if (ro.holtrop_method && !holtrop_defined)
    rt->fail("method", "Holtrop-Mennen is undefined for this hull (C_P = " +
                           fmt(holtrop.coefficients().prismatic) +
                           ", lcb = " + fmt(hm.lcb_percent) + " % L); give polynomial = [...]");
  if (has_poly) {
    auto poly = rt->numbers("polynomial");
    if (poly->empty())
      rt->fail("polynomial",
               "expected at least one coefficient [r0, r1, ...] (R(u) = sum r_i u^i, N)");
    if (poly->size() > kMaxPolynomialCoefficients)
      rt->fail("polynomial", "at most " + std::to_string(kMaxPolynomialCoefficients) +
                                 " coefficients (degree " +
                                 std::to_string(kMaxPolynomialCoefficients - 1) + "), got " +
                                 std::to_string(poly->size()));
    data.resistance = Resistance(*poly);
    for (int i = 1; i <= 200; ++i) {
      const double u = sqrt_gl * i / 200.0;
      if (!(data.resistance(u) > 0.0) || !std::isfinite(data.resistance(u)))
        rt->fail("polynomial",
                 "R(u) must be positive and finite for 0 < u <= sqrt(g L_bp) (Fn <= 1); R(" +
                     fmt(u) + " m/s) = " + fmt(data.resistance(u)) + " N");
    }
    for (std::size_t i = 0; i < poly->size(); ++i)
      rec.given("resistance.polynomial[" + std::to_string(i) + "]", (*poly)[i], polynomial_unit(i));
  } else if (ro.holtrop_method) {
    const HoltropMennenCoefficients& c = holtrop.coefficients();
    const double fn_max =
        ro.max_froude_number.value_or(holtrop_mennen_fit_froude_number(c.prismatic));
    const double u_max = fn_max * sqrt_gl;
    const auto curve = [&](double u) { return holtrop.resistance(u).total; };
    std::optional<ResistanceFit> fit;
    if (ro.degree) {
      fit = fit_resistance_polynomial(curve, 0.1 * sqrt_gl, u_max, *ro.degree);
      if (!positive_and_increasing(fit->polynomial, u_max))
        rt->fail("degree", "the fitted resistance polynomial of degree " +
                               std::to_string(*ro.degree) +
                               " is not positive and increasing up to Fn = " + fmt(fn_max) +
                               "; choose another degree or max_froude_number");
    } else {
      fit = fit_resistance_lowest_degree(curve, 0.1 * sqrt_gl, u_max, kFitTolerance, kFitMinDegree,
                                         kFitMaxDegree);
      if (!fit)
        rt->fail("method", "no polynomial of degree " + std::to_string(kFitMinDegree) + " to " +
                               std::to_string(kFitMaxDegree) +
                               " fitted to Holtrop-Mennen is positive and increasing up to Fn = " +
                               fmt(fn_max) + "; give degree and max_froude_number, or polynomial");
      rec.derived("resistance.degree", fit->degree, "-",
                  "lowest degree in [" + std::to_string(kFitMinDegree) + ", " +
                      std::to_string(kFitMaxDegree) +
                      "] whose fit is positive and increasing with max relative error <= " +
                      percent(kFitTolerance) + " (else the smallest error)");
    }
    if (!ro.max_froude_number)
      rec.derived("resistance.max_froude_number", fn_max, "-",
                  "Holtrop & Mennen's (1982, table 1) range for C_P = " + fmt(c.prismatic, 3) +
                      " (" + fmt(holtrop_mennen_max_froude_number(c.prismatic), 3) +
                      "), at most 0.40 where R_W-A ends; above it the polynomial is extrapolated");
    data.resistance = fit->polynomial;
    std::string how =
        "Holtrop & Mennen (1982), Holtrop (1984) with the ITTC-1957 line, "
        "least-squares fit of sum_{i=2}^" +
        std::to_string(fit->degree) + " r_i u^i over 0 < Fn <= " + fmt(fn_max) +
        " (max relative error " + percent(fit->max_relative_error) + " for Fn >= 0.1)";
    if (fit->max_relative_error > kFitTolerance) {
      const std::string warning = "the Holtrop-Mennen fit of degree " +
                                  std::to_string(fit->degree) + " deviates by up to " +
                                  percent(fit->max_relative_error) + " (more than " +
                                  percent(kFitTolerance) + ") for 0.1 <= Fn <= " + fmt(fn_max);
      how += "; WARNING: " + warning;
      data.warnings.push_back("resistance.fit_max_relative_error: " + warning);
    }
    const auto& r = data.resistance.coefficients();
    for (std::size_t i = 0; i < r.size(); ++i)
      rec.estimated("resistance.polynomial[" + std::to_string(i) + "]", r[i], polynomial_unit(i),
                    how);
    if (!hm.wetted_surface)
      rec.estimated("resistance.wetted_surface", c.wetted_surface, "m^2",
                    "Holtrop & Mennen (1982) regression");
    if (!hm.entrance_half_angle_deg)
      rec.estimated("resistance.entrance_half_angle", c.entrance_half_angle_deg, "deg",
                    "Holtrop (1984) regression");
    rec.estimated("resistance.form_factor", c.form_factor, "-",
                  "1 + k1, Holtrop (1984) regression");
    rec.estimated("resistance.correlation_allowance", c.correlation_allowance, "-",
                  "C_A, Holtrop & Mennen (1982)");
    rec.derived("resistance.fit_max_relative_error", fit->max_relative_error, "-",
                "max |R_fit - R_Holtrop| / R_Holtrop for 0.1 <= Fn <= " + fmt(fn_max));
  } else {
    rt->fail("polynomial",
             "missing; expected polynomial = [r0, r1, ...] (R(u) = sum r_i u^i, N) or method = "
             "\"holtrop-mennen\"");
  }

  // [propeller] ---------------------------------------------------------------------------
  auto pr = root.table(
      "propeller", {"diameter", "count", "kt", "pitch_ratio", "blade_area_ratio", "blades",
                    "thrust_deduction", "wake_fraction", "max_rate", "reference_froude_number"});
  if (!pr)
    root.fail("propeller",
              "missing; expected a table [propeller] (diameter, kt, thrust_deduction, "
              "wake_fraction, count)");
  const double diameter =
      required_in(*pr, "diameter", cont::Interval::positive(), "propeller diameter [m]");
  if (diameter > p.depth)
    pr->fail("diameter",
             "propeller diameter " + fmt(diameter) + " m exceeds the depth " + fmt(p.depth) + " m");
  rec.given("propeller.diameter", diameter, "m");
  int count = 1;
  if (auto c = pr->integer("count")) {
    if (*c < 1 || *c > 8) pr->fail("count", "must lie in [1, 8], got " + std::to_string(*c));
    count = static_cast<int>(*c);
    rec.given("propeller.count", count, "-");
  }
  std::array<double, 3> kt{};
  const bool b_series = pr->has("pitch_ratio") || pr->has("blade_area_ratio") || pr->has("blades");
  if (pr->has("kt") && b_series)
    pr->fail("kt",
             "give either kt = [k0, k1, k2] or the B-series pitch_ratio, blade_area_ratio, blades, "
             "not both");
  if (auto k = pr->numbers("kt")) {
    if (k->size() != 3)
      pr->fail("kt", "expected 3 coefficients [k0, k1, k2] of K_T(J) = k0 + k1 J + k2 J^2, got " +
                         std::to_string(k->size()));
    kt = {(*k)[0], (*k)[1], (*k)[2]};
    // Open-water thrust coefficients of real propellers: k0 ~ 0.2-0.6, |k1|, |k2| < 1.
    for (double c : kt)
      if (!(std::abs(c) <= 2.0))
        pr->fail("kt", "coefficients must lie in [-2, 2] (K_T of a propeller), got " +
                           cont::shortest_text(c));
    for (int i = 0; i < 3; ++i)
      rec.given("propeller.kt[" + std::to_string(i) + "]", kt[static_cast<std::size_t>(i)], "-");
  } else if (b_series) {
    WageningenB wb;
    const std::string needs =
        "missing; the B-series needs pitch_ratio, blade_area_ratio and blades";
    const auto pd = optional_in(*pr, "pitch_ratio", 0.5, 1.4, false, false,
                                "P/D, range of the B-series regression");
    if (!pd) pr->fail("pitch_ratio", needs);
    const auto ear = optional_in(*pr, "blade_area_ratio", 0.3, 1.05, false, false,
                                 "A_E/A_0, range of the B-series regression");
    if (!ear) pr->fail("blade_area_ratio", needs);
    wb.pitch_ratio = *pd;
    wb.blade_area_ratio = *ear;
    const auto z = pr->integer("blades");
    if (!z) pr->fail("blades", needs);
    if (*z < 2 || *z > 7)
      pr->fail("blades",
               "must lie in [2, 7] (range of the B-series regression), got " + std::to_string(*z));
    wb.blades = static_cast<int>(*z);
    rec.given("propeller.pitch_ratio", wb.pitch_ratio, "-");
    rec.given("propeller.blade_area_ratio", wb.blade_area_ratio, "-");
    rec.given("propeller.blades", wb.blades, "-");
    const ThrustCoefficientFit fit = fit_wageningen_b_quadratic(wb);
    kt = fit.kt;
    const std::string how =
        "Wageningen B" + std::to_string(wb.blades) + "-" + fmt(100 * wb.blade_area_ratio, 3) +
        ", P/D = " + fmt(wb.pitch_ratio, 3) +
        " (Oosterveld & van Oossanen 1975), least-squares quadratic over 0 <= J <= " +
        fmt(fit.advance_ratio_max, 4) + " (max |error| " + fmt(fit.max_abs_error, 3) + ")";
    for (int i = 0; i < 3; ++i)
      rec.estimated("propeller.kt[" + std::to_string(i) + "]", kt[static_cast<std::size_t>(i)], "-",
                    how);
  } else {
    pr->fail("kt",
             "missing; expected kt = [k0, k1, k2] or the B-series pitch_ratio, blade_area_ratio, "
             "blades");
  }
  if (!(kt[0] > 0.0))
    pr->fail("kt", "k0 = K_T(0) must be positive (bollard thrust), got " + fmt(kt[0]));
  const auto single_screw_only = [&](const char* key) {
    if (count != 1)
      pr->fail(
          key,
          "missing; Holtrop's regression only covers single-screw ships, give it for count = " +
              std::to_string(count));
  };
  double t_p, w_p;
  if (auto t =
          optional_in(*pr, "thrust_deduction", 0.0, 1.0, false, true, "thrust deduction t_P")) {
    t_p = *t;
    rec.given("propeller.thrust_deduction", t_p, "-");
  } else {
    single_screw_only("thrust_deduction");
    t_p = holtrop_thrust_deduction_single_screw(holtrop, diameter);
    if (!(t_p >= 0.0 && t_p < 0.5))
      pr->fail("thrust_deduction",
               "Holtrop's regression gives t_P = " + fmt(t_p) + " outside [0, 0.5); give it");
    rec.estimated("propeller.thrust_deduction", t_p, "-", "Holtrop (1984) single-screw regression");
  }
  double fn_ref = kDefaultWakeFroudeNumber;
  if (auto f = optional_in(*pr, "reference_froude_number", 0.05, 1.0, false, false,
                           "Froude number at which w_P is estimated")) {
    fn_ref = *f;
    rec.given("propeller.reference_froude_number", fn_ref, "-");
  }
  if (auto w = optional_in(*pr, "wake_fraction", 0.0, 1.0, false, true, "wake fraction w_P")) {
    w_p = *w;
    rec.given("propeller.wake_fraction", w_p, "-");
  } else {
    single_screw_only("wake_fraction");
    const double cv = holtrop.viscous_resistance_coefficient(fn_ref * sqrt_gl);
    w_p = holtrop_wake_fraction_single_screw(holtrop, diameter, cv);
    if (!(w_p >= 0.0 && w_p < 0.7))
      pr->fail("wake_fraction",
               "Holtrop's regression gives w_P = " + fmt(w_p) + " outside [0, 0.7); give it");
    rec.estimated("propeller.wake_fraction", w_p, "-",
                  "Holtrop (1984) single-screw regression with C_V at Fn = " + fmt(fn_ref) +
                      " (C_V = " + fmt(cv, 4) + ")");
  }
  const auto max_rate =
      optional_in(*pr, "max_rate", cont::Interval::positive(100.0), "highest propeller rate [1/s]");
  if (max_rate) rec.given("propeller.max_rate", *max_rate, "1/s");
  data.propeller = Propeller(diameter, kt, t_p, w_p, count, max_rate);
  const ThrustPolynomial tp = data.propeller.thrust_polynomial(rho);
  rec.derived("propeller.tau0", tp.tau0, "N s^2", "count (1 - t_P) rho D^4 k0");
  rec.derived("propeller.tau1", tp.tau1, "N s^2/m", "count (1 - t_P)(1 - w_P) rho D^3 k1");
  rec.derived("propeller.tau2", tp.tau2, "N s^2/m^2", "count (1 - t_P)(1 - w_P)^2 rho D^2 k2");

  // [loading], [added_mass], [rudder], [autopilot], [roll_damping], [manoeuvring] ------------
  double gm = std::numeric_limits<double>::quiet_NaN();
  if (p.gm)
    gm = *p.gm;
  else if (const Coefficient* c = rec.find("hydrostatics.gm"))
    gm = c->value;
  data.dynamics =
      read_dynamics(root, p, rho, gm, p.kg.value_or(data.kg), cm, data.kinematic_viscosity, rec);
  data.surge_added_mass = data.dynamics.inertia.surge_added_mass;

  rec.check_notes_used(source);
  data.coefficients = rec.take();
  // Every number shown is finite: an infinity or NaN here means the given values, each within
  // its range, combine into a ship the methods cannot describe.
  for (const Coefficient& c : data.coefficients)
    if (!std::isfinite(c.value))
      throw cont::InputError(source, c.key,
                             "comes out " + cont::shortest_text(c.value) + " (" +
                                 to_string(c.provenance) + ": " + c.method +
                                 "); the given values do not make a ship this method describes");
  return Ship(std::move(data));
}
}  // namespace

std::vector<std::string> builtin_ship_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : detail::builtin_ship_texts()) names.emplace_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<std::string_view> builtin_ship_text(std::string_view name) {
  for (const auto& [n, text] : detail::builtin_ship_texts())
    if (n == name) return text;
  return std::nullopt;
}

Ship load_ship(std::string_view name_or_path, const LoadingOverride& loading) {
  if (auto text = builtin_ship_text(name_or_path))
    return parse_ship(*text, "builtin:" + std::string(name_or_path), loading);
  const std::string path(name_or_path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    std::string known;
    for (const auto& n : builtin_ship_names()) known += (known.empty() ? "" : ", ") + n;
    throw cont::InputError(
        path, "ship",
        "no built-in ship of this name (" + known + ") and no readable file at this path");
  }
  return parse_ship(cont::read_input_file(path, path, "ship"), path, loading);
}

}  // namespace ship
