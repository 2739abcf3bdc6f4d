#include "ship/hydrostatics/floating_equilibrium.hpp"

#include <cmath>
#include <sstream>

#include "cont/core/errors.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

Wrench restoring_wrench(const HullIntegrator& hull, const Loading& g, const Attitude& a,
                        const WaterSurface& surface, RestoringModel model) {
  if (model == RestoringModel::Buoyancy || surface.calm()) return hull.buoyancy(g, a, surface);
  return hull.pressure(g, a, surface, WavePressure::FroudeKrylov);
}

FloatingEquilibrium floating_equilibrium(const HullIntegrator& hull, const Loading& g, double heel,
                                         const WaterSurface& surface, const Attitude& guess,
                                         const EquilibriumOptions& options) {
  const double weight = g.mass * kGravity;
  const double length = hull.stations().back().x - hull.stations().front().x;
  const double depth = hull.depth();
  const auto residual = [&](const Attitude& a, Wrench* w) {
    const Wrench r = restoring_wrench(hull, g, a, surface, options.model);
    if (w) *w = r;
    return Eigen::Vector2d((r.force.z() + weight) / weight, r.moment.y() / (weight * length));
  };
  Attitude a = guess;
  a.heel = heel;
  Wrench w;
  Eigen::Vector2d f = residual(a, &w);
  const double step_h = 1e-7 * depth, step_t = 1e-7;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (f.norm() <= options.tolerance) return {a, w, it};
    Eigen::Matrix2d j;
    Attitude ah = a, at = a;
    ah.heave += step_h;
    at.trim += step_t;
    j.col(0) = (residual(ah, nullptr) - f) / step_h;
    j.col(1) = (residual(at, nullptr) - f) / step_t;
    Eigen::Vector2d dx = j.fullPivLu().solve(-f);
    if (!dx.allFinite()) break;
    // Keep steps physical: at most half the depth in heave and 0.3 rad in trim.
    const double scale = std::min({1.0, 0.5 * depth / std::max(std::abs(dx[0]), 1e-300),
                                   0.3 / std::max(std::abs(dx[1]), 1e-300)});
    dx *= scale;
    double lambda = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, lambda *= 0.5) {
      Attitude trial = a;
      trial.heave += lambda * dx[0];
      trial.trim += lambda * dx[1];
      Wrench wt;
      const Eigen::Vector2d ft = residual(trial, &wt);
      if (ft.allFinite() && ft.norm() < f.norm()) {
        a = trial;
        f = ft;
        w = wt;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  if (f.norm() <= options.tolerance) return {a, w, options.max_iterations};
  std::ostringstream s;
  s.precision(4);
  s << "damped Newton on heave and trim at heel " << heel * 180.0 / kPi << " deg from heave "
    << guess.heave << " m, trim " << guess.trim * 180.0 / kPi << " deg: residual " << f.norm()
    << " after " << options.max_iterations
    << " iterations at most (the ship may not float at this heel with its mass)";
  throw cont::NumericalError("floating equilibrium", s.str());
}

Attitude attitude_from_draughts(const Loading& g, double length, double draught_aft,
                                double draught_fore) {
  // Waterline h(x) = d_mid + (d_f - d_a) x / L in the geometry frame; trim bow up for d_a > d_f.
  Attitude a;
  a.trim = std::atan((draught_aft - draught_fore) / length);
  const double d_at_g =
      0.5 * (draught_aft + draught_fore) + (draught_fore - draught_aft) * g.lcg / length;
  // G at height kg lies (h_wl(lcg) - kg) below the waterline, measured normal to it.
  a.heave = (d_at_g - g.kg) * std::cos(a.trim);
  return a;
}

std::pair<double, double> draughts_of(const Loading& g, const Attitude& a, double length) {
  const Eigen::Matrix3d r = attitude_rotation(0.0, a.trim);
  // Depth Z(x, h) = heave + r(2,0)(x - lcg) + r(2,2)(kg - h) = 0 at the waterline height h.
  const auto h_wl = [&](double x) { return g.kg + (a.heave + r(2, 0) * (x - g.lcg)) / r(2, 2); };
  return {h_wl(-0.5 * length), h_wl(0.5 * length)};
}

}  // namespace ship
