#include "ship/hull/hull_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ship/hull/lewis_section.hpp"

namespace ship {

HullGeometry HullGeometry::from_contours(std::vector<double> x,
                                         std::vector<std::vector<SectionPoint>> contours,
                                         std::vector<double> deck) {
  HullGeometry g;
  const std::size_t n = x.size(), k = contours.front().size();
  for (const auto& c : contours)
    if (c.size() != k) throw std::invalid_argument("HullGeometry: contours of unequal length");
  for (std::size_t j = 0; j < k; ++j) {
    std::vector<double> yj(n), hj(n);
    for (std::size_t i = 0; i < n; ++i) {
      yj[i] = contours[i][j].y;
      hj[i] = contours[i][j].h;
    }
    g.y_.emplace_back(x, std::move(yj));
    g.h_.emplace_back(x, std::move(hj));
  }
  g.deck_ = Pchip(x, std::move(deck));
  g.x_ = std::move(x);
  g.station_contours_ = std::move(contours);
  return g;
}

HullGeometry HullGeometry::from_offsets(const OffsetsTable& t, int subdivisions) {
  const std::size_t ns = t.stations.size(), nw = t.waterlines.size();
  const int sub = std::max(1, subdivisions);
  std::vector<double> heights;
  for (std::size_t j = 0; j + 1 < nw; ++j)
    for (int s = 0; s < sub; ++s)
      heights.push_back(t.waterlines[j] + (t.waterlines[j + 1] - t.waterlines[j]) * s / sub);
  heights.push_back(t.waterlines.back());
  std::vector<std::vector<SectionPoint>> contours(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    // Empty cells above the deck continue the side vertically (they only shape the
    // interpolation between stations of different deck height).
    std::vector<double> y(nw);
    double last = 0.0;
    for (std::size_t j = 0; j < nw; ++j) {
      const double v = t.half_breadth(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      y[j] = std::isnan(v) ? last : v;
      last = y[j];
    }
    const Pchip side(t.waterlines, y);
    contours[i].push_back({0.0, t.waterlines.front()});  // keel, on the centreline
    for (double h : heights) contours[i].push_back({std::max(0.0, side(h)), h});
  }
  return from_contours(t.stations, std::move(contours), t.deck);
}

HullGeometry HullGeometry::box(double length, double breadth, double depth) {
  const std::vector<SectionPoint> c = {{0.0, 0.0}, {0.5 * breadth, 0.0}, {0.5 * breadth, depth}};
  return from_contours({-0.5 * length, 0.5 * length}, {c, c}, {depth, depth});
}

HullGeometry HullGeometry::wigley(double length, double breadth, double draught, double depth,
                                  int stations, int waterlines, int subdivisions) {
  OffsetsTable t;
  t.source = "wigley";
  const int ns = std::max(stations, 3), nw = std::max(waterlines, 2);
  for (int j = 0; j < nw; ++j) t.waterlines.push_back(draught * j / (nw - 1));
  if (depth > draught) t.waterlines.push_back(depth);
  t.half_breadth.resize(ns, static_cast<Eigen::Index>(t.waterlines.size()));
  for (int i = 0; i < ns; ++i) {
    const double x = length * (-0.5 + static_cast<double>(i) / (ns - 1));
    const double xi = 2.0 * x / length;
    t.stations.push_back(x);
    t.deck.push_back(std::max(depth, draught));
    for (std::size_t j = 0; j < t.waterlines.size(); ++j) {
      const double h = std::min(t.waterlines[j], draught);
      const double zeta = (draught - h) / draught;
      t.half_breadth(i, static_cast<Eigen::Index>(j)) =
          0.5 * breadth * (1.0 - xi * xi) * (1.0 - zeta * zeta);
    }
  }
  return from_offsets(t, subdivisions);
}

HullGeometry HullGeometry::lewis(const Hull& sections, double length, double draught_aft,
                                 double draught_fore, double depth, int points) {
  const std::size_t n = static_cast<std::size_t>(sections.size());
  std::vector<std::vector<SectionPoint>> contours(n);
  int adjusted = 0;
  std::vector<double> y, z;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = sections.x()[i];
    const double wl = draught_aft + (draught_fore - draught_aft) * (x / length + 0.5);
    const double b = 0.5 * sections.breadth()[i], d = std::min(sections.draught()[i], wl);
    const double sigma = (b > 0.0 && d > 0.0) ? sections.area()[i] / (2.0 * b * d) : 0.0;
    const LewisSection s = lewis_section(b, d, sigma);
    if (s.adjusted && sections.area()[i] > 0.0) ++adjusted;
    s.contour(points, y, z);
    for (int k = 0; k < points; ++k)
      contours[i].push_back({y[static_cast<std::size_t>(k)], wl - z[static_cast<std::size_t>(k)]});
    // Wall-sided above the waterline: two points (the deck cut needs a point above it).
    contours[i].push_back({b, 0.5 * (wl + depth)});
    contours[i].push_back({b, depth});
  }
  HullGeometry g = from_contours(sections.x(), std::move(contours), std::vector<double>(n, depth));
  g.adjusted_ = adjusted;
  return g;
}

double HullGeometry::max_half_breadth() const {
  double m = 0.0;
  for (const auto& c : station_contours_)
    for (const auto& p : c) m = std::max(m, p.y);
  return m;
}

std::vector<SectionPoint> HullGeometry::contour(double x) const {
  const double deck = deck_(x);
  std::vector<SectionPoint> c;
  c.reserve(y_.size() + 1);
  for (std::size_t k = 0; k < y_.size(); ++k) {
    SectionPoint p{std::max(0.0, y_[k](x)), h_[k](x)};
    if (k > 0 && p.h >= deck) {
      const SectionPoint& q = c.back();
      const double t = (p.h > q.h) ? (deck - q.h) / (p.h - q.h) : 1.0;
      c.push_back({q.y + t * (p.y - q.y), deck});
      return c;
    }
    c.push_back(p);
  }
  c.push_back({c.back().y, deck});
  return c;
}

std::vector<SectionPoint> HullGeometry::section(double x) const {
  const std::vector<SectionPoint> c = contour(x);
  std::vector<SectionPoint> poly(c);
  for (auto it = c.rbegin(); it != c.rend(); ++it) poly.push_back({-it->y, it->h});
  return poly;
}

double HullGeometry::keel_height(double x) const {
  const std::vector<SectionPoint> c = contour(x);
  double keel = c.front().h;
  for (const auto& p : c) {
    if (p.y > 0.0) break;
    keel = p.h;
  }
  return keel;
}

SectionProperties HullGeometry::section_properties(double x, double waterline) const {
  const auto depth = [waterline](const SectionPoint& p) { return waterline - p.h; };
  const ClippedPolygon wet = clip_polygon(section(x), depth);
  SectionProperties s;
  const PolygonMoments m = polygon_moments(wet.polygon);
  s.area = m.area;
  s.centroid_h = m.area > 0.0 ? m.first_h / m.area : waterline;
  for (const auto& cut : wet.cuts) s.breadth += std::abs(cut.entry.y - cut.exit.y);
  return s;
}

Hull HullGeometry::calm_water_sections(double length, double draught_aft, double draught_fore,
                                       HullForm form) const {
  std::vector<double> b, d, area;
  for (double x : x_) {
    const double h = draught_aft + (draught_fore - draught_aft) * (x / length + 0.5);
    const SectionProperties s = section_properties(x, h);
    b.push_back(s.breadth);
    d.push_back(std::max(0.0, h - keel_height(x)));
    area.push_back(s.area);
  }
  return Hull::from_sections(x_, std::move(b), std::move(d), std::move(area), form);
}

}  // namespace ship
