// Hydrostatics derived when a ship file is read: what `capsize ship check` shows of the hull at
// its design draughts, and the centre of gravity used for GZ.

#include <limits>

#include "cont/core/errors.hpp"
#include "ship/hydrostatics/floating_equilibrium.hpp"
#include "ship/hydrostatics/righting_lever.hpp"
#include "ship/hydrostatics/water_surface.hpp"
#include "ship_file_parts.hpp"

namespace ship::detail {

void derive_hydrostatics(const TomlTable& pt, const Particulars& p, const HullGeometry& geometry,
                         double rho, bool km_estimated, Record& rec, double& lcg, double& kg) {
  const HullIntegrator integrator(geometry, rho);
  const UprightHydrostatics u =
      upright_hydrostatics(integrator, p.length_bp, p.draught_aft, p.draught_fore);
  const std::string at = "of the hull up to the deck at the design draughts";
  rec.derived("hydrostatics.volume", u.volume, "m^3", "immersed volume " + at);
  rec.derived("hydrostatics.kb", u.kb, "m",
              "height of the centre of buoyancy above the keel " + at);
  rec.derived("hydrostatics.bm", u.bm_transverse, "m", "I_T / V " + at);
  rec.derived("hydrostatics.km", u.km_transverse, "m", "KB + BM");
  rec.derived("hydrostatics.bm_longitudinal", u.bm_longitudinal, "m", "I_L / V about F " + at);
  rec.derived("hydrostatics.waterplane_area", u.waterplane_area, "m^2", "A_W " + at);
  rec.derived("hydrostatics.lcf", u.lcf, "m", "centroid of the waterplane, from midship");
  rec.derived("hydrostatics.tonnes_per_cm", u.tonnes_per_cm, "t/cm", "rho A_W / 1e5");
  rec.derived("hydrostatics.moment_to_trim_cm", u.moment_to_trim_cm, "t m/cm",
              "Delta BM_L / (100 L_bp)");
  if (p.lcg) {
    lcg = *p.lcg;
  } else {
    lcg = p.lcb;
    rec.derived("particulars.lcg", lcg, "m", "LCB (G above B at the given draughts)");
  }
  // Where the hull floats upright with the given mass and LCG (KG does not matter at zero heel):
  // the geometry up to the deck need not carry the displacement exactly at the design draughts
  // (Lewis sections, offsets), and GM belongs to the floating waterline.
  double km = u.km_transverse;
  {
    const Loading g{p.displacement, lcg, u.km_transverse};
    try {
      const FloatingEquilibrium eq = floating_equilibrium(
          integrator, g, 0.0, WaterSurface{},
          attitude_from_draughts(g, p.length_bp, p.draught_aft, p.draught_fore));
      const auto [aft, fore] = draughts_of(g, eq.attitude, p.length_bp);
      const UprightHydrostatics f = upright_hydrostatics(integrator, p.length_bp, aft, fore);
      km = f.km_transverse;
      const std::string how = "of the free-floating upright hull (displacement and LCG)";
      rec.derived("hydrostatics.floating_draught_aft", aft, "m", "draught at the AP " + how);
      rec.derived("hydrostatics.floating_draught_fore", fore, "m", "draught at the FP " + how);
      rec.derived("hydrostatics.km_floating", km, "m", "KB + BM " + how);
    } catch (const cont::NumericalError& e) {
      throw cont::InputError(pt.source(), "particulars.displacement",
                             std::string("the hull up to the deck cannot float upright with this "
                                         "displacement and LCG (") +
                                 e.what() + ")");
    }
  }
  if (p.gm) {
    kg = km - *p.gm;
    if (!(kg > 0.0))
      pt.fail("gm", "GM = " + fmt(*p.gm) + " m exceeds the hull's KM = " + fmt(km) +
                        " m (G would lie below the keel)");
    rec.derived("hydrostatics.kg_fluid", kg, "m",
                "hydrostatics.km_floating - particulars.gm: the height of G that gives the "
                "floating hull the given GM (includes any free-surface correction); used for GZ");
    // With both given, the fluid KG (from GM) lies above the solid KG by the free-surface
    // correction, which cannot be negative; a little below is the error of interpolated offsets,
    // more is a KG and a GM that do not belong together. An estimated hull's KM is no judge (the
    // purse seiner's Lewis sections give KM 3.16 m against the published 4.36 m).
    if (p.kg && !km_estimated && kg - *p.kg < -kConsistencyTolerance * km)
      pt.fail("gm",
              "GM = " + cont::shortest_text(*p.gm) + " m and KG = " + cont::shortest_text(*p.kg) +
                  " m disagree: KM - GM = " + fmt(kg) + " m lies " + fmt(*p.kg - kg) +
                  " m below KG, more than " + percent(kConsistencyTolerance) + " of KM (" +
                  fmt(km) + " m); a free-surface correction cannot be negative; give one of them");
    if (p.kg)
      rec.derived("hydrostatics.kg_difference", kg - *p.kg, "m",
                  "hydrostatics.kg_fluid - particulars.kg: a free-surface correction, or the "
                  "error of the hull's KM where the hull is estimated");
  } else if (p.kg) {
    kg = *p.kg;
    // The same range as a given GM (SHIP_FORMAT.md): a KG far above KM is no loading of a ship.
    if (!(km - kg >= -0.5 * p.breadth))
      pt.fail("kg", "KG = " + cont::shortest_text(kg) + " m gives GM = KM - KG = " + fmt(km - kg) +
                        " m, below -B/2 = " + fmt(-0.5 * p.breadth) + " m");
    rec.derived("hydrostatics.gm", km - kg, "m", "hydrostatics.km_floating - particulars.kg");
  } else {
    kg = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace ship::detail
