#include "ship/hydrostatics/hull_integrator.hpp"

#include <algorithm>
#include <cmath>

#include "cont/periodic/collocation_mesh.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

namespace {

// Depth below the local water surface of the section point (y, h) at body x, and its gradient
// in (y, h). Z = heave + R(2,:) r_b, xi = xi_G + (R(0,:) r_b) cos chi - (R(1,:) r_b) sin chi.
struct SectionDepth {
  const Eigen::Matrix3d& r;
  const WaterSurface& s;
  double xb, kg, heave;

  Eigen::Vector3d horizontal(const SectionPoint& p) const {
    return r * Eigen::Vector3d(xb, p.y, kg - p.h);
  }
  double operator()(const SectionPoint& p) const {
    const Eigen::Vector3d q = horizontal(p);
    const double z = heave + q.z();
    return s.calm() ? z : z + s.elevation_at(s.xi(q.x(), q.y()));
  }
  SectionPoint gradient(const SectionPoint& p) const {
    SectionPoint g{r(2, 1), -r(2, 2)};
    if (!s.calm()) {
      const Eigen::Vector3d q = horizontal(p);
      const double slope = s.slope_at(s.xi(q.x(), q.y()));
      const double c = s.cos_heading(), sn = s.sin_heading();
      g.y += slope * (r(0, 1) * c - r(1, 1) * sn);
      g.h -= slope * (r(0, 2) * c - r(1, 2) * sn);
    }
    return g;
  }
};

// Radon's 7-point rule, exact for polynomials of degree 5 on a triangle (A.H. Stroud,
// "Approximate calculation of multiple integrals", 1971, formula T2:5-1): barycentric points
// and weights (summing to 1).
struct TrianglePoint {
  double l1, l2, w;
};
const std::vector<TrianglePoint>& radon_rule() {
  static const std::vector<TrianglePoint> rule = [] {
    const double s15 = std::sqrt(15.0);
    const double a = (6.0 - s15) / 21.0, b = 1.0 - 2.0 * a;
    const double c = (6.0 + s15) / 21.0, e = 1.0 - 2.0 * c;
    const double wa = (155.0 - s15) / 1200.0, wc = (155.0 + s15) / 1200.0;
    return std::vector<TrianglePoint>{{1.0 / 3, 1.0 / 3, 9.0 / 40},
                                      {a, a, wa},
                                      {a, b, wa},
                                      {b, a, wa},
                                      {c, c, wc},
                                      {c, e, wc},
                                      {e, c, wc}};
  }();
  return rule;
}

// Integrates f(point) * signed area over the triangle, refined `levels` times into 4.
template <class F>
void integrate_triangle(const SectionPoint& p0, const SectionPoint& p1, const SectionPoint& p2,
                        int levels, F& f) {
  if (levels > 0) {
    const SectionPoint m01{0.5 * (p0.y + p1.y), 0.5 * (p0.h + p1.h)};
    const SectionPoint m12{0.5 * (p1.y + p2.y), 0.5 * (p1.h + p2.h)};
    const SectionPoint m20{0.5 * (p2.y + p0.y), 0.5 * (p2.h + p0.h)};
    integrate_triangle(p0, m01, m20, levels - 1, f);
    integrate_triangle(m01, p1, m12, levels - 1, f);
    integrate_triangle(m20, m12, p2, levels - 1, f);
    integrate_triangle(m01, m12, m20, levels - 1, f);
    return;
  }
  const double area = 0.5 * ((p1.y - p0.y) * (p2.h - p0.h) - (p2.y - p0.y) * (p1.h - p0.h));
  if (area == 0.0) return;
  for (const TrianglePoint& t : radon_rule()) {
    const double l3 = 1.0 - t.l1 - t.l2;
    f(SectionPoint{t.l1 * p0.y + t.l2 * p1.y + l3 * p2.y, t.l1 * p0.h + t.l2 * p1.h + l3 * p2.h},
      t.w * area);
  }
}

}  // namespace

HullIntegrator::HullIntegrator(const HullGeometry& hull, double water_density,
                               const HullIntegratorOptions& options)
    : rho_(water_density), options_(options) {
  const cont::GaussLegendre gauss(std::max(1, options.gauss_points));
  const auto& stations = hull.stations();
  // Split every station interval into the same number of pieces, enough for min_intervals.
  const int intervals = static_cast<int>(stations.size()) - 1;
  const int split = std::max(1, (options.min_intervals + intervals - 1) / std::max(1, intervals));
  std::vector<double> x;
  for (int i = 0; i < intervals; ++i)
    for (int p = 0; p < split; ++p)
      x.push_back(
          stations[static_cast<std::size_t>(i)] +
          (stations[static_cast<std::size_t>(i) + 1] - stations[static_cast<std::size_t>(i)]) * p /
              split);
  x.push_back(stations.back());
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double dx = x[i + 1] - x[i];
    for (Eigen::Index q = 0; q < gauss.nodes.size(); ++q) {
      Station s;
      s.x = x[i] + dx * gauss.nodes[q];
      s.weight = dx * gauss.weights[q];
      s.polygon = hull.section(s.x);
      for (const auto& p : s.polygon) depth_ = std::max(depth_, p.h);
      stations_.push_back(std::move(s));
    }
  }
}

ImmersedVolume HullIntegrator::immersed(const Loading& g, const Attitude& a,
                                        const WaterSurface& surface) const {
  const Eigen::Matrix3d r = attitude_rotation(a.heel, a.trim);
  ClipOptions clip;
  clip.curved = !surface.calm();
  clip.tolerance = options_.cut_tolerance * depth_;
  ImmersedVolume out;
  double vx = 0.0, vy = 0.0, vz = 0.0, wa = 0.0, wx = 0.0, wxx = 0.0, wyy = 0.0;
  for (const Station& st : stations_) {
    const SectionDepth depth{r, surface, st.x - g.lcg, g.kg, a.heave};
    const ClippedPolygon wet = clip_polygon(st.polygon, depth, clip);
    if (wet.polygon.empty()) continue;
    const PolygonMoments m = polygon_moments(wet.polygon);
    out.volume += st.weight * m.area;
    vx += st.weight * (st.x - g.lcg) * m.area;
    vy += st.weight * m.first_y;
    vz += st.weight * (g.kg * m.area - m.first_h);
    for (const PolygonCut& c : wet.cuts) {
      // Counter-clockwise polygons run a cut from the starboard exit to the port entry.
      const double len = c.exit.y - c.entry.y;
      const double yy = (c.exit.y * c.exit.y * c.exit.y - c.entry.y * c.entry.y * c.entry.y) / 3.0;
      const SectionPoint mid{0.5 * (c.exit.y + c.entry.y), 0.5 * (c.exit.h + c.entry.h)};
      const double xh = depth.horizontal(mid).x();
      wa += st.weight * len;
      wx += st.weight * len * xh;
      wxx += st.weight * len * xh * xh;
      wyy += st.weight * yy;
    }
  }
  if (out.volume > 0.0) {
    out.centroid_body = Eigen::Vector3d(vx, vy, vz) / out.volume;
    out.centroid_horizontal = r * out.centroid_body;
  }
  // A body section strip dx_b projects onto dx_h = dx_b / cos(theta) of the waterplane (heel 0).
  const double stretch = 1.0 / std::cos(a.trim);
  out.waterplane_area = wa * stretch;
  out.waterplane_x = wa != 0.0 ? wx / wa : 0.0;
  out.waterplane_inertia_t = wyy * stretch;
  out.waterplane_inertia_x = wxx * stretch;
  return out;
}

Wrench HullIntegrator::buoyancy(const Loading& g, const Attitude& a,
                                const WaterSurface& surface) const {
  const ImmersedVolume v = immersed(g, a, surface);
  Wrench w;
  w.force = Eigen::Vector3d(0.0, 0.0, -rho_ * kGravity * v.volume);
  w.moment = v.centroid_horizontal.cross(w.force);
  return w;
}

Wrench HullIntegrator::pressure(const Loading& g, const Attitude& a, const WaterSurface& surface,
                                WavePressure model) const {
  Wrench w = buoyancy(g, a, surface);  // the hydrostatic part rho g Z, exactly
  if (surface.calm()) return w;
  const Eigen::Matrix3d r = attitude_rotation(a.heel, a.trim);
  ClipOptions clip;
  clip.curved = true;
  clip.tolerance = options_.cut_tolerance * depth_;
  const double k = surface.wave_number(), rg = rho_ * kGravity;
  const double c = surface.cos_heading(), sn = surface.sin_heading();
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (const Station& st : stations_) {
    const SectionDepth depth{r, surface, st.x - g.lcg, g.kg, a.heave};
    const ClippedPolygon wet = clip_polygon(st.polygon, depth, clip);
    if (wet.polygon.size() < 3) continue;
    const PolygonMoments m = polygon_moments(wet.polygon);
    const SectionPoint centre =
        m.area != 0.0 ? SectionPoint{m.first_y / m.area, m.first_h / m.area} : wet.polygon.front();
    // grad of the wave part of p in the horizontal frame, weighted into force and moment.
    auto accumulate = [&](const SectionPoint& p, double weight) {
      const Eigen::Vector3d q = depth.horizontal(p);
      const double xi = surface.xi(q.x(), q.y());
      const double zeta = surface.elevation_at(xi), slope = surface.slope_at(xi);
      Eigen::Vector3d grad;
      if (model == WavePressure::Hydrostatic) {
        grad = rg * slope * Eigen::Vector3d(c, -sn, 0.0);
      } else {
        const double decay = std::exp(-k * (a.heave + q.z() + zeta));
        const double dxi = rg * slope * decay * (1.0 - k * zeta);
        grad = Eigen::Vector3d(dxi * c, -dxi * sn, -rg * k * zeta * decay);
      }
      const double dv = st.weight * weight;
      force -= dv * grad;
      moment -= dv * q.cross(grad);
    };
    const std::size_t n = wet.polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
      const SectionPoint& p1 = wet.polygon[i];
      const SectionPoint& p2 = wet.polygon[(i + 1) % n];
      const double size = std::max({std::hypot(p1.y - centre.y, p1.h - centre.h),
                                    std::hypot(p2.y - centre.y, p2.h - centre.h),
                                    std::hypot(p2.y - p1.y, p2.h - p1.h)});
      int levels = 0;
      while (levels < 6 && k * size / (1 << levels) > options_.triangle_scale) ++levels;
      integrate_triangle(centre, p1, p2, levels, accumulate);
    }
  }
  w.force += force;
  w.moment += moment;
  return w;
}

}  // namespace ship
