#include "ship/hydrostatics/righting_lever.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cont/core/errors.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

namespace {

double gz_of(const FloatingEquilibrium& e, const Loading& g) {
  return -e.wrench.moment.x() / (g.mass * kGravity);
}

// Equilibrium at `heel` continued from `from` (an equilibrium at from.heel), halving the heel
// step up to 6 times when Newton fails.
FloatingEquilibrium continue_to(const HullIntegrator& hull, const Loading& g, const WaterSurface& s,
                                const FloatingEquilibrium& from, double heel,
                                const EquilibriumOptions& options) {
  try {
    return floating_equilibrium(hull, g, heel, s, from.attitude, options);
  } catch (const cont::NumericalError&) {
  }
  FloatingEquilibrium current = from;
  const double span = heel - from.attitude.heel;
  for (int pieces = 2; pieces <= 64; pieces *= 2) {
    try {
      current = from;
      for (int i = 1; i <= pieces; ++i)
        current = floating_equilibrium(hull, g, from.attitude.heel + span * i / pieces, s,
                                       current.attitude, options);
      return current;
    } catch (const cont::NumericalError&) {
      if (pieces == 64) throw;
    }
  }
  return current;
}

}  // namespace

std::vector<RightingLeverPoint> righting_lever_curve(const HullIntegrator& hull, const Loading& g,
                                                     const WaterSurface& surface,
                                                     const std::vector<double>& heels,
                                                     const Attitude& upright_guess,
                                                     const EquilibriumOptions& options) {
  std::vector<RightingLeverPoint> out(heels.size());
  const FloatingEquilibrium upright =
      floating_equilibrium(hull, g, 0.0, surface, upright_guess, options);
  std::vector<std::size_t> order(heels.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(heels[a]) < std::abs(heels[b]); });
  FloatingEquilibrium last_positive = upright, last_negative = upright;
  for (std::size_t idx : order) {
    const double phi = heels[idx];
    FloatingEquilibrium& from = phi >= 0.0 ? last_positive : last_negative;
    const FloatingEquilibrium e =
        phi == 0.0 ? upright : continue_to(hull, g, surface, from, phi, options);
    from = e;
    out[idx] = {phi, gz_of(e, g), e.attitude};
  }
  return out;
}

double metacentric_height(const HullIntegrator& hull, const Loading& g, const WaterSurface& surface,
                          const Attitude& upright_guess, const EquilibriumOptions& options) {
  const FloatingEquilibrium upright =
      floating_equilibrium(hull, g, 0.0, surface, upright_guess, options);
  const auto slope = [&](double delta) {
    const double plus =
        gz_of(floating_equilibrium(hull, g, delta, surface, upright.attitude, options), g);
    const double minus =
        gz_of(floating_equilibrium(hull, g, -delta, surface, upright.attitude, options), g);
    return (plus - minus) / (2.0 * delta);
  };
  // D(delta) = GM + c1 delta + c2 delta^2 + ...: the odd term c1 comes from a knuckle (a polygon
  // vertex) at the waterline, where GZ has a phi |phi| part; two Richardson steps remove c1, c2.
  const double d1 = slope(8e-3), d2 = slope(4e-3), d3 = slope(2e-3);
  const double r1 = 2.0 * d2 - d1, r2 = 2.0 * d3 - d2;
  return (4.0 * r2 - r1) / 3.0;
}

UprightHydrostatics upright_hydrostatics(const HullIntegrator& hull, double length,
                                         double draught_aft, double draught_fore) {
  const Loading keel{0.0, 0.0, 0.0};  // reference point: midship, on the keel
  const Attitude a = attitude_from_draughts(keel, length, draught_aft, draught_fore);
  const ImmersedVolume v = hull.immersed(keel, a);
  UprightHydrostatics h;
  h.draught_aft = draught_aft;
  h.draught_fore = draught_fore;
  h.volume = v.volume;
  h.displacement = hull.water_density() * v.volume;
  h.lcb = v.centroid_body.x();
  h.kb = -v.centroid_body.z();
  h.waterplane_area = v.waterplane_area;
  // F in the horizontal frame of the reference point, back to body x along the waterline.
  h.lcf = v.waterplane_x * std::cos(a.trim) + std::sin(a.trim) * a.heave;
  const double il = v.waterplane_inertia_x - v.waterplane_area * v.waterplane_x * v.waterplane_x;
  if (v.volume > 0.0) {
    h.bm_transverse = v.waterplane_inertia_t / v.volume;
    h.bm_longitudinal = il / v.volume;
  }
  h.km_transverse = h.kb + h.bm_transverse;
  h.tonnes_per_cm = hull.water_density() * v.waterplane_area / 1e5;
  h.moment_to_trim_cm = h.displacement / 1000.0 * h.bm_longitudinal / (100.0 * length);
  return h;
}

}  // namespace ship
