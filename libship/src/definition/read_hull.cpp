// [hull] of a ship file: the hull form, its calm-water sections and its geometry up to the deck
// (libship/SHIP_FORMAT.md, section [hull]).

#include <filesystem>
#include <stdexcept>

#include "ship/hull/form_coefficients.hpp"
#include "ship/hull/sectional_area_curve.hpp"
#include "ship/hydrostatics/righting_lever.hpp"
#include "ship_file_parts.hpp"

namespace ship::detail {

HullResult read_hull(const TomlTable& root, const Particulars& p, double rho,
                     const std::optional<double>& displacement,
                     const std::optional<double>& block_coefficient,
                     const std::optional<double>& midship_coefficient,
                     const std::optional<double>& waterplane_coefficient, Record& rec) {
  auto hull_table = root.table("hull", {"form", "stations", "x", "breadth", "draught", "area",
                                        "lcb", "waterlines", "offsets", "subdivisions"});
  if (!hull_table)
    root.fail("hull",
              "missing; expected a table [hull] with form = \"box\", \"wigley\", "
              "\"sections\", \"parametric\" or \"offsets\"");
  const TomlTable& h = *hull_table;
  const auto form = h.string("form");
  if (!form)
    h.fail("form",
           "missing; expected \"box\", \"wigley\", \"sections\", \"parametric\" or \"offsets\"");
  const double L = p.length_bp, B = p.breadth, T = p.draught();
  HullResult r;
  // The geometry's own checks (nodes strictly increasing, ...) are internal: any input that
  // reaches them is still this key's fault, not a program error.
  const auto geometry_from = [&](const TomlTable& t, const char* key, const auto& build) {
    try {
      r.geometry = build();
    } catch (const std::invalid_argument& e) {
      t.fail(key,
             std::string("the hull geometry cannot be built from these values (") + e.what() + ")");
    } catch (const std::domain_error& e) {
      t.fail(key,
             std::string("the hull geometry cannot be built from these values (") + e.what() + ")");
    }
  };
  const auto stations = [&](int fallback, int minimum) {
    const auto n = h.integer("stations");
    if (n && *n < minimum)
      h.fail("stations",
             "must be at least " + std::to_string(minimum) + ", got " + std::to_string(*n));
    if (n && *n > kMaxStations)
      h.fail("stations",
             "must be at most " + std::to_string(kMaxStations) + ", got " + std::to_string(*n));
    if (n) rec.given("hull.stations", static_cast<double>(*n), "-");
    return n ? static_cast<int>(*n) : fallback;
  };
  const auto bounded_integer = [&](const char* key, int fallback, int minimum, int maximum) {
    const auto n = h.integer(key);
    if (n && (*n < minimum || *n > maximum))
      h.fail(key, "must lie in [" + std::to_string(minimum) + ", " + std::to_string(maximum) +
                      "], got " + std::to_string(*n));
    if (n) rec.given(std::string("hull.") + key, static_cast<double>(*n), "-");
    return n ? static_cast<int>(*n) : fallback;
  };
  // Lewis sections up to the deck through the calm-water sections (sections, parametric).
  const auto lewis_geometry = [&](const Hull& sections, const std::string& what) {
    geometry_from(h, "form", [&] {
      return HullGeometry::lewis(sections, L, p.draught_aft, p.draught_fore, p.depth);
    });
    std::string note = "Lewis (1929) sections through B(x), d(x), S(x) of the " + what +
                       ", wall-sided from the waterline to the deck at the depth";
    if (r.geometry.adjusted_sections() > 0)
      note += "; " + std::to_string(r.geometry.adjusted_sections()) +
              " sections outside the Lewis range have their area coefficient moved to the "
              "nearest valid one";
    rec.estimated("hull.geometry", sections.size(), "-", note);
  };
  if (*form == "box") {
    h.restrict_to({"form"}, "form = \"box\" takes only");
    r.hull = Hull::box(L, B, p.draught_aft, p.draught_fore);
    r.geometry = HullGeometry::box(L, B, p.depth);
    r.midship_coefficient = 1.0;
    r.waterplane_coefficient = 1.0;
    rec.derived("hull.sections", r.hull.size(), "-",
                "box barge L x B with draught linear from aft to fore");
  } else if (*form == "wigley") {
    h.restrict_to({"form", "stations", "waterlines"}, "form = \"wigley\" takes only");
    if (p.draught_fore != p.draught_aft)
      h.fail("form", "a Wigley hull needs an even keel (particulars.draught_fore = draught_aft)");
    const int n = stations(kDefaultWigleyStations, 3);
    const int nw = bounded_integer("waterlines", kDefaultWigleyWaterlines, 2, 1000);
    r.hull = Hull::wigley(L, B, T, n);
    geometry_from(h, "form", [&] { return HullGeometry::wigley(L, B, T, p.depth, n, nw); });
    rec.derived("hull.geometry", n, "-",
                "Wigley offsets at " + std::to_string(n) + " stations x " + std::to_string(nw) +
                    " waterlines to the draught, wall-sided above it to the deck, PCHIP between");
    r.midship_coefficient = 2.0 / 3.0;
    r.waterplane_coefficient = 2.0 / 3.0;
    rec.derived("hull.sections", n, "-",
                "Wigley hull y = (B/2)(1-(2x/L)^2)(1-(z/T)^2): S = (2/3) B T (1-(2x/L)^2), "
                "equally spaced stations");
  } else if (*form == "sections") {
    h.restrict_to({"form", "x", "breadth", "draught", "area"}, "form = \"sections\" takes only");
    std::vector<std::vector<double>> arrays;
    const char* names[] = {"x", "breadth", "draught", "area"};
    for (const char* name : names) {
      auto a = h.numbers(name);
      if (!a) h.fail(name, "missing; form = \"sections\" needs arrays x, breadth, draught, area");
      arrays.push_back(std::move(*a));
    }
    const std::size_t n = arrays[0].size();
    if (n < 2) h.fail("x", "needs at least 2 stations, got " + std::to_string(n));
    if (n > static_cast<std::size_t>(kMaxStations))
      h.fail("x",
             "at most " + std::to_string(kMaxStations) + " stations, got " + std::to_string(n));
    for (int i = 1; i < 4; ++i)
      if (arrays[static_cast<std::size_t>(i)].size() != n)
        h.fail(names[i], "has " + std::to_string(arrays[static_cast<std::size_t>(i)].size()) +
                             " values but hull.x has " + std::to_string(n) +
                             "; all station arrays must have the same length");
    const auto& x = arrays[0];
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && !(x[i] > x[i - 1]))
        h.fail("x", "must increase strictly from aft to forward; x[" + std::to_string(i) + "] = " +
                        fmt(x[i]) + " follows x[" + std::to_string(i - 1) + "] = " + fmt(x[i - 1]));
      if (std::abs(x[i]) > 0.6 * L)
        h.fail("x", "station x[" + std::to_string(i) + "] = " + fmt(x[i]) +
                        " m lies beyond 0.6 L_bp from midship (x is measured from midship)");
      const double b = arrays[1][i], d = arrays[2][i], a = arrays[3][i];
      const std::string at = "[" + std::to_string(i) + "] = ";
      if (b < 0.0 || b > B * (1.0 + 1e-9))
        h.fail("breadth", "breadth" + at + fmt(b) +
                              " m must lie in [0, particulars.breadth = " + fmt(B) + "]");
      if (d < 0.0 || d > p.depth)
        h.fail("draught", "draught" + at + fmt(d) +
                              " m must lie in [0, particulars.depth = " + fmt(p.depth) + "]");
      if (a < 0.0) h.fail("area", "area" + at + fmt(a) + " m^2 must not be negative");
      if (a > b * d * (1.0 + 1e-9))
        h.fail("area", "area" + at + fmt(a) + " m^2 exceeds breadth x draught = " + fmt(b * d) +
                           " m^2 of that station");
    }
    r.hull = Hull::from_sections(arrays[0], arrays[1], arrays[2], arrays[3], HullForm::Sections);
    if (!(r.hull.volume() > 0.0)) h.fail("area", "the sections enclose no volume");
    const auto& area = r.hull.area();
    const std::size_t im =
        static_cast<std::size_t>(std::max_element(area.begin(), area.end()) - area.begin());
    const double bm = r.hull.breadth()[im] * r.hull.draught()[im];
    r.midship_coefficient = bm > 0.0 ? area[im] / bm : 1.0;
    r.waterplane_coefficient = r.hull.waterplane_area() / (L * B);
    rec.given("hull.sections", static_cast<double>(n), "-");
    lewis_geometry(r.hull, "given sections");
  } else if (*form == "parametric") {
    h.restrict_to({"form", "stations", "lcb"}, "form = \"parametric\" takes only");
    double volume;
    if (displacement)
      volume = *displacement / rho;
    else if (block_coefficient)
      volume = *block_coefficient * L * B * T;
    else
      root.fail("particulars",
                "form = \"parametric\" needs particulars.displacement or "
                "particulars.block_coefficient");
    const double cb = volume / (L * B * T);
    if (!kCoefficientRange.contains(cb))
      root.fail(displacement ? "particulars.displacement" : "particulars.block_coefficient",
                "gives C_b = " + fmt(cb) + " for L_bp x B x draught, outside " +
                    kCoefficientRange.text());
    // C_M, C_WP: given, or estimated from C_b.
    r.midship_coefficient = midship_coefficient.value_or(kerlen_midship_coefficient(cb));
    r.waterplane_coefficient =
        waterplane_coefficient.value_or(schneekluth_waterplane_coefficient(cb));
    if (!midship_coefficient)
      rec.estimated("particulars.midship_coefficient", r.midship_coefficient, "-",
                    "Kerlen (1970): C_M = 1.006 - 0.0056 C_B^-3.56 (Schneekluth & Bertram 1998)");
    if (!waterplane_coefficient)
      rec.estimated("particulars.waterplane_coefficient", r.waterplane_coefficient, "-",
                    "Schneekluth: C_WP = (1 + 2 C_B)/3 (Schneekluth & Bertram 1998)");
    // Kerlen's regression falls below zero for C_b < 0.25: no parametric hull there.
    if (!kCoefficientRange.contains(r.midship_coefficient))
      root.fail("particulars.midship_coefficient",
                "missing; Kerlen's estimate gives C_M = " + fmt(r.midship_coefficient) +
                    " for C_b = " + fmt(cb) + ", outside " + kCoefficientRange.text() +
                    "; give it");
    const double cp = cb / r.midship_coefficient;
    if (cp >= 1.0)
      root.fail("particulars.midship_coefficient",
                "C_P = C_b / C_M = " + fmt(cp) +
                    " >= 1: the midship coefficient is too small for C_b = " + fmt(cb));
    double lcb;
    if (auto given = h.number_in("lcb", cont::Interval{-0.5 * L, 0.5 * L, true, true},
                                 "longitudinal centre of buoyancy from midship [m]")) {
      lcb = *given;
      rec.given("hull.lcb", lcb, "m");
    } else if (p.lcg) {
      lcb = *p.lcg;
    } else {
      h.fail("lcb", "missing; form = \"parametric\" needs hull.lcb or particulars.lcg");
    }
    const int n = stations(kDefaultParametricStations, 5);
    PowerLawSectionalAreaCurve spec{
        L, B, p.draught_aft, p.draught_fore, volume, cp, r.waterplane_coefficient, lcb};
    try {
      const GeneratedSections g = generate_power_law_sections(spec, n);
      r.hull = g.hull;
      rec.estimated("hull.sections", n, "-",
                    "power-law sectional area curve S = A_M (1 - |2x/L|^p) with p_fore = " +
                        fmt(g.exponent_fore, 4) + ", p_aft = " + fmt(g.exponent_aft, 4) +
                        " fitted to C_P = " + fmt(cp, 4) + " and LCB = " + fmt(lcb, 4) +
                        " m; B(x) = B (1 - |2x/L|^" + fmt(g.exponent_waterline, 4) +
                        ") from C_WP; draught linear fore-aft (libship/SHIP_FORMAT.md)");
    } catch (const std::domain_error& e) {
      h.fail(h.has("lcb") ? "lcb" : "form", e.what());
    }
    lewis_geometry(r.hull, "generated sections");
  } else if (*form == "offsets") {
    h.restrict_to({"form", "offsets", "subdivisions"}, "form = \"offsets\" takes only");
    const auto file = h.string("offsets");
    if (!file || file->empty())
      h.fail("offsets", "missing; expected the offsets CSV file (path relative to the ship file)");
    if (root.source().rfind("builtin:", 0) == 0)
      h.fail("offsets", "built-in ships cannot reference offsets files");
    std::filesystem::path path(*file);
    if (path.is_relative()) path = std::filesystem::path(root.source()).parent_path() / path;
    const int sub = bounded_integer("subdivisions", kDefaultOffsetsSubdivisions, 1, 64);
    const OffsetsTable t = read_offsets_csv(path.string());
    const std::string src = path.string();
    const double half = 0.5 * B;
    for (Eigen::Index i = 0; i < t.half_breadth.rows(); ++i)
      for (Eigen::Index j = 0; j < t.half_breadth.cols(); ++j)
        if (t.half_breadth(i, j) > half * 1.005)
          throw cont::InputError(src,
                                 "station x = " + fmt(t.stations[static_cast<std::size_t>(i)]) +
                                     ", waterline " +
                                     fmt(t.waterlines[static_cast<std::size_t>(j)]),
                                 "half-breadth " + fmt(t.half_breadth(i, j)) +
                                     " m exceeds particulars.breadth / 2 = " + fmt(half) + " m");
    if (std::abs(t.stations.front()) > 0.6 * L || std::abs(t.stations.back()) > 0.6 * L)
      throw cont::InputError(src, "x",
                             "stations reach beyond 0.6 L_bp from midship (x is measured from "
                             "midship, + forward; L_bp = " +
                                 fmt(L) + " m)");
    geometry_from(h, "offsets", [&] { return HullGeometry::from_offsets(t, sub); });
    r.hull = r.geometry.calm_water_sections(L, p.draught_aft, p.draught_fore, HullForm::Offsets);
    {  // the volume and LCB of the 3-D hull, more accurate than the station trapezoids
      const HullIntegrator integrator(r.geometry, rho);
      const UprightHydrostatics u =
          upright_hydrostatics(integrator, L, p.draught_aft, p.draught_fore);
      r.hull = r.hull.with_volume_and_lcb(u.volume, u.lcb);
    }
    if (!(r.hull.volume() > 0.0))
      h.fail("offsets", "the offsets enclose no volume below the design waterline");
    const auto& area = r.hull.area();
    const std::size_t im =
        static_cast<std::size_t>(std::max_element(area.begin(), area.end()) - area.begin());
    const double bm = r.hull.breadth()[im] * r.hull.draught()[im];
    r.midship_coefficient = bm > 0.0 ? area[im] / bm : 1.0;
    r.waterplane_coefficient = r.hull.waterplane_area() / (L * B);
    rec.given("hull.sections", static_cast<double>(t.stations.size()), "-");
    rec.given("hull.waterlines", static_cast<double>(t.waterlines.size()), "-");
  } else {
    h.fail("form",
           "expected \"box\", \"wigley\", \"sections\", \"parametric\" or \"offsets\", got \"" +
               *form + "\"");
  }
  return r;
}

}  // namespace ship::detail
