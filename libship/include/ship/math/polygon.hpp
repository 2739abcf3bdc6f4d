#pragma once
// Plane polygons of hull sections: exact area moments (shoelace / Green's theorem) and the part
// of a polygon where a smooth "depth below the water surface" is positive. The polygons need not
// be convex: Sutherland-Hodgman clipping against one smooth boundary leaves, for several wet
// pieces, zero-area bridges along the cut that the moments ignore exactly (straight cut) or to
// the refinement tolerance (curved cut).

#include <cmath>
#include <concepts>
#include <utility>
#include <vector>

namespace ship {

/// A point of a transverse section: y [m, + starboard], h [m above keel].
struct SectionPoint {
  double y = 0.0, h = 0.0;
};

/// Signed area and first moments of a closed polygon (counter-clockwise in (y, h) positive):
/// area = int dA, first_y = int y dA, first_h = int h dA.
struct PolygonMoments {
  double area = 0.0, first_y = 0.0, first_h = 0.0;
};
PolygonMoments polygon_moments(const std::vector<SectionPoint>& polygon);

/// A cut of the clipped polygon: from the point where the boundary leaves the wet region (exit)
/// to where it re-enters (entry), along the surface depth = 0.
struct PolygonCut {
  SectionPoint exit, entry;
};

struct ClippedPolygon {
  std::vector<SectionPoint> polygon;  // the wet part (with the cut points)
  std::vector<PolygonCut> cuts;
};

/// Options of clip_polygon: `curved` inserts points on the surface between exit and entry (by
/// bisection, projecting midpoints onto depth = 0) until the chord's midpoint lies within
/// `tolerance` of it, at most 2^max_depth - 1 points per cut.
struct ClipOptions {
  bool curved = false;
  double tolerance = 1e-9;
  int max_depth = 8;
};

namespace detail {
// Root of depth along the segment a -> b, where depth changes sign (Illinois regula falsi; one
// step for a depth linear in the point, which the calm water surface is).
template <class Depth>
SectionPoint edge_crossing(const SectionPoint& a, const SectionPoint& b, double da, double db,
                           const Depth& depth) {
  double t0 = 0.0, t1 = 1.0, f0 = da, f1 = db;
  double t = f0 / (f0 - f1);
  const auto at = [&](double s) {
    return SectionPoint{a.y + s * (b.y - a.y), a.h + s * (b.h - a.h)};
  };
  const double scale = std::abs(da) + std::abs(db);
  int side = 0;
  for (int it = 0; it < 60; ++it) {
    const double f = depth(at(t));
    if (std::abs(f) <= 1e-14 * scale) break;
    if ((f > 0.0) == (f0 > 0.0)) {
      t0 = t;
      f0 = f;
      if (side == -1) f1 *= 0.5;
      side = -1;
    } else {
      t1 = t;
      f1 = f;
      if (side == 1) f0 *= 0.5;
      side = 1;
    }
    t = t0 + f0 / (f0 - f1) * (t1 - t0);
    if (t1 - t0 < 1e-15) break;
  }
  return at(t);
}

template <class Depth>
concept has_gradient = requires(const Depth& d, const SectionPoint& p) {
  { d.gradient(p) } -> std::convertible_to<SectionPoint>;
};

// Points on depth = 0 between e and n, appended to out in order.
template <class Depth>
void surface_points(const SectionPoint& e, const SectionPoint& n, const Depth& depth,
                    const ClipOptions& options, int level, std::vector<SectionPoint>& out) {
  if (level >= options.max_depth) return;
  SectionPoint m{0.5 * (e.y + n.y), 0.5 * (e.h + n.h)};
  double f = depth(m);
  if (std::abs(f) <= options.tolerance) return;
  for (int it = 0; it < 8 && std::abs(f) > 1e-3 * options.tolerance; ++it) {
    const SectionPoint g = depth.gradient(m);
    const double g2 = g.y * g.y + g.h * g.h;
    if (!(g2 > 0.0)) return;
    m.y -= f * g.y / g2;
    m.h -= f * g.h / g2;
    f = depth(m);
  }
  surface_points(e, m, depth, options, level + 1, out);
  out.push_back(m);
  surface_points(m, n, depth, options, level + 1, out);
}
}  // namespace detail

/// The part of `polygon` where depth(p) > 0. Depth is callable as double(SectionPoint); curved
/// cuts need a member SectionPoint gradient(SectionPoint) (without it cuts are straight).
template <class Depth>
ClippedPolygon clip_polygon(const std::vector<SectionPoint>& polygon, const Depth& depth,
                            const ClipOptions& options = {}) {
  ClippedPolygon out;
  const std::size_t n = polygon.size();
  if (n < 3) return out;
  std::vector<double> d(n);
  bool all_in = true, all_out = true;
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = depth(polygon[i]);
    all_in = all_in && d[i] > 0.0;
    all_out = all_out && !(d[i] > 0.0);
  }
  if (all_out) return out;
  if (all_in) {
    out.polygon = polygon;
    return out;
  }
  bool have_exit = false;
  SectionPoint exit{};
  std::size_t first_entry_cut = 0;
  bool entry_before_exit = false;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = (i + n - 1) % n;
    const bool in_p = d[p] > 0.0, in_c = d[i] > 0.0;
    if (in_p && in_c) {
      out.polygon.push_back(polygon[i]);
    } else if (in_p && !in_c) {
      exit = detail::edge_crossing(polygon[p], polygon[i], d[p], d[i], depth);
      out.polygon.push_back(exit);
      have_exit = true;
    } else if (!in_p && in_c) {
      const SectionPoint entry = detail::edge_crossing(polygon[p], polygon[i], d[p], d[i], depth);
      if (have_exit) {
        if constexpr (detail::has_gradient<Depth>)
          if (options.curved) detail::surface_points(exit, entry, depth, options, 0, out.polygon);
        out.cuts.push_back({exit, entry});
        have_exit = false;
      } else {  // the polygon started outside: this entry closes the last exit
        entry_before_exit = true;
        first_entry_cut = out.polygon.size();
      }
      out.polygon.push_back(entry);
      out.polygon.push_back(polygon[i]);
    }
  }
  if (entry_before_exit && have_exit) {
    const SectionPoint entry = out.polygon[first_entry_cut];
    if constexpr (detail::has_gradient<Depth>)
      if (options.curved) detail::surface_points(exit, entry, depth, options, 0, out.polygon);
    out.cuts.push_back({exit, entry});
  }
  return out;
}

}  // namespace ship
