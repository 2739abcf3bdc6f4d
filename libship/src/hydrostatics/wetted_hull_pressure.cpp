#include "ship/hydrostatics/wetted_hull_pressure.hpp"

#include <algorithm>
#include <stdexcept>

#include "cont/periodic/collocation_mesh.hpp"

namespace ship {

namespace {

std::vector<double> chebyshev_nodes(int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i)
    t[static_cast<std::size_t>(i)] = std::cos(pi * (2 * i + 1) / (2.0 * n));
  return t;
}

// Inverse of V(l, i) = t_l^i: the monomial coefficients of the interpolant of the samples.
Eigen::MatrixXd inverse_vandermonde(const std::vector<double>& t) {
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd v(n, n);
  for (Eigen::Index l = 0; l < n; ++l)
    for (Eigen::Index i = 0; i < n; ++i) v(l, i) = std::pow(t[static_cast<std::size_t>(l)], i);
  return v.inverse();
}

}  // namespace

WettedHullPressure::WettedHullPressure(const HullIntegrator& hull, const Loading& g,
                                       const WettedHullPressureOptions& options)
    : options_(options),
      ny_(options.samples_y),
      nz_(options.samples_z),
      moments_((options.samples_y + 1) * (options.samples_z + 1)),
      rho_g_(hull.water_density() * kGravity),
      depth_scale_(std::max(1.0, hull.depth())) {
  constexpr int kMax = WettedHullPressureOptions::kMaxSamples;
  if (ny_ < 1 || nz_ < 1 || ny_ > kMax || nz_ > kMax)
    throw std::invalid_argument("WettedHullPressure: samples_y and samples_z must be in [1, 10]");
  nodes_y_ = chebyshev_nodes(ny_);
  nodes_z_ = chebyshev_nodes(nz_);
  fit_y_ = inverse_vandermonde(nodes_y_);
  fit_z_ = inverse_vandermonde(nodes_z_);
  // Green's integrands s_y^{i+1} s_z^j ds_z have degree <= ny + nz + 1 along an edge.
  const cont::GaussLegendre gauss((ny_ + nz_ + 3) / 2);
  for (Eigen::Index q = 0; q < gauss.nodes.size(); ++q) {
    edge_t_.push_back(gauss.nodes[q]);
    edge_w_.push_back(gauss.weights[q]);
  }
  const std::size_t nm = static_cast<std::size_t>(moments_);
  // The sample box: common to all sections, so that the transverse and vertical factors of the
  // wave pressure are computed once per call.
  double ymin = 0.0, ymax = 0.0, zmin = 0.0, zmax = 0.0;
  bool first = true;
  for (const HullIntegrator::Station& hs : hull.stations())
    for (const SectionPoint& v : hs.polygon) {
      const double z = g.kg - v.h;
      if (first) {
        ymin = ymax = v.y;
        zmin = zmax = z;
        first = false;
      }
      ymin = std::min(ymin, v.y);
      ymax = std::max(ymax, v.y);
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
  box_yc_ = 0.5 * (ymin + ymax);
  box_zc_ = 0.5 * (zmin + zmax);
  box_hy_ = std::max(0.5 * (ymax - ymin), 1e-9);
  box_hz_ = std::max(0.5 * (zmax - zmin), 1e-9);
  for (const HullIntegrator::Station& hs : hull.stations()) {
    Station st;
    st.xb = hs.x - g.lcg;
    st.weight = hs.weight;
    // (y, h) counter-clockwise -> (y, z = KG - h) clockwise: reverse. Drop a repeated closing
    // point.
    std::vector<SectionPoint> p = hs.polygon;
    if (p.size() > 1 && p.front().y == p.back().y && p.front().h == p.back().h) p.pop_back();
    if (p.size() < 3) continue;
    if (p.size() > kMaxVertices)
      throw std::invalid_argument("WettedHullPressure: a section polygon has too many vertices");
    std::reverse(p.begin(), p.end());
    for (const SectionPoint& v : p) {
      st.y.push_back(v.y);
      st.z.push_back(g.kg - v.h);
    }
    st.yc = box_yc_;
    st.zc = box_zc_;
    st.hy = box_hy_;
    st.hz = box_hz_;
    const std::size_t n = st.y.size();
    for (std::size_t i = 0; i < n; ++i) {
      st.sy.push_back((st.y[i] - st.yc) / st.hy);
      st.sz.push_back((st.z[i] - st.zc) / st.hz);
    }
    st.prefix.assign((n + 1) * nm, 0.0);
    std::array<double, kMaxMoments> m{};
    for (std::size_t e = 0; e < n; ++e) {
      const std::size_t f = (e + 1) % n;
      std::fill(m.begin(), m.end(), 0.0);
      add_edge(st, st.sy[e], st.sz[e], st.sy[f], st.sz[f], m);
      for (std::size_t q = 0; q < nm; ++q)
        st.prefix[(e + 1) * nm + q] = st.prefix[e * nm + q] + m[q];
    }
    stations_.push_back(std::move(st));
  }
}

}  // namespace ship
