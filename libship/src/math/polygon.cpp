#include "ship/math/polygon.hpp"

namespace ship {

PolygonMoments polygon_moments(const std::vector<SectionPoint>& p) {
  PolygonMoments m;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const SectionPoint& a = p[i];
    const SectionPoint& b = p[(i + 1) % n];
    const double cross = a.y * b.h - b.y * a.h;
    m.area += cross;
    m.first_y += (a.y + b.y) * cross;
    m.first_h += (a.h + b.h) * cross;
  }
  m.area *= 0.5;
  m.first_y /= 6.0;
  m.first_h /= 6.0;
  return m;
}

}  // namespace ship
