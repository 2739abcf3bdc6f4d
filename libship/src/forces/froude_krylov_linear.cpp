#include "ship/forces/froude_krylov_linear.hpp"

#include <algorithm>

#include "cont/periodic/collocation_mesh.hpp"
#include "ship/math/polygon.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

LinearFroudeKrylov::LinearFroudeKrylov(const HullIntegrator& hull, const Loading& g,
                                       const Attitude& a, DepthAttenuation depth, int edge_points)
    : r_(attitude_rotation(0.0, a.trim)),
      heave_(a.heave),
      kg_(g.kg),
      stretch_(1.0 / std::cos(a.trim)),
      rho_g_(hull.water_density() * kGravity),
      depth_(depth) {
  const cont::GaussLegendre gauss(std::max(1, edge_points));
  for (const HullIntegrator::Station& st : hull.stations()) {
    Section sec;
    sec.weight = st.weight;
    sec.xb = st.x - g.lcg;
    const double z0 = heave_ + r_(2, 0) * sec.xb + r_(2, 2) * kg_;
    const auto depth_of = [&](const SectionPoint& p) { return z0 - r_(2, 2) * p.h; };
    const ClippedPolygon wet = clip_polygon(st.polygon, depth_of);
    if (wet.polygon.size() < 3) continue;
    const std::size_t n = wet.polygon.size();
    double deepest = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const SectionPoint& p = wet.polygon[i];
      const SectionPoint& q = wet.polygon[(i + 1) % n];
      deepest = std::max(deepest, depth_of(p));
      const double dy = q.y - p.y;
      if (dy == 0.0) continue;  // vertical edges do not enter -oint Q dy
      for (Eigen::Index m = 0; m < gauss.nodes.size(); ++m) {
        const double t = gauss.nodes[m];
        sec.nodes.push_back({p.y + t * dy, p.h + t * (q.h - p.h), -dy * gauss.weights[m]});
      }
    }
    sec.half_depth = 0.5 * deepest;
    for (const PolygonCut& c : wet.cuts) {
      const double hm = 0.5 * (c.exit.h + c.entry.h);
      const double xh = r_(0, 0) * sec.xb + r_(0, 2) * (kg_ - hm);
      sec.chords.push_back({c.entry.y, c.exit.y, xh});
    }
    sections_.push_back(std::move(sec));
  }
}

FroudeKrylovHeadingTable::FroudeKrylovHeadingTable(const LinearFroudeKrylov& fk, double wave_number,
                                                   int headings)
    : k_(wave_number) {
  std::array<std::vector<double>, 6> re, im;
  for (int i = 0; i < headings; ++i) {
    const double chi = -kPi + 2.0 * kPi * i / headings;
    const auto c = fk.coefficients(wave_number, chi);
    for (std::size_t j = 0; j < 6; ++j) {
      re[j].push_back(c[j].re);
      im[j].push_back(c[j].im);
    }
  }
  for (std::size_t j = 0; j < 6; ++j) {
    re_[j] = PeriodicCubicSpline(-kPi, 2.0 * kPi, re[j]);
    im_[j] = PeriodicCubicSpline(-kPi, 2.0 * kPi, im[j]);
  }
}

}  // namespace ship
