#pragma once
// Hydrostatic + incident-wave (Froude-Krylov) pressure integrated over the instantaneous wetted
// hull, templated over the scalar (double or Eigen::AutoDiffScalar) for the right-hand side of
// the 6-DOF equations: the smooth, fast counterpart of HullIntegrator::pressure and ::buoyancy
// (hydrostatics/hull_integrator.hpp; frames, signs and the Wheeler-stretched pressure
// p = rho g (Z + zeta e^{-k Z_s}) of attitude.hpp and water_surface.hpp).
//
// Method, per station of the HullIntegrator (x, Gauss weight, closed section polygon, converted
// once to body coordinates (y, z) about G, z = KG - h down):
//  * the water surface in the section's plane is the straight line tangent to the true (curved)
//    cut "depth below the local surface = 0" where that cut crosses the section's centreline
//    y = 0: the local elevation and transverse slope there. The crossing is found by Newton in
//    double and one last Newton step in S, which carries the exact implicit derivatives. In calm
//    water the line is exact. The reference inserts points along the curved cut; the difference
//    is O(zeta_a (k sin(chi) B)^2) in elevation at the sides (tests/ship/
//    test_wetted_hull_pressure.cpp quantifies it);
//  * the polygon is clipped by that half-plane with S-typed crossing points on its edges (the
//    derivatives are exact through the clipping; a vertex crossing the line is a kink);
//  * the moments int s_y^i s_z^j dA of the wet polygon (s the section's box coordinates in
//    [-1, 1]) follow from Green's theorem edge by edge, exactly (Gauss-Legendre along each edge):
//    for the hull edges wholly wet from prefix sums tabulated at construction (double), for the
//    two partial edges and the cut in S. Buoyancy -rho g V e_z through the centroid is exact
//    (area and first moments);
//  * the wave part of -grad p, a smooth function of the point, is interpolated by a tensor
//    polynomial on Chebyshev nodes of the section's box (samples_y x samples_z evaluations, fixed
//    in the body and independent of the wet shape) and integrated exactly against the moments.
// Cost per call: a few sin/cos per station for the line, samples_y x samples_z exp per station
// with wet points (none for the dry ones, none in calm water), and O(edges cut) polynomial work.

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "ship/detail/scalar.hpp"
#include "ship/forces/froude_krylov_linear.hpp"  // Wrench6
#include "ship/hydrostatics/attitude.hpp"
#include "ship/hydrostatics/hull_integrator.hpp"
#include "ship/hydrostatics/water_surface.hpp"

namespace ship {

struct WettedHullPressureOptions {
  int samples_y = 6;  // Chebyshev nodes across each section (polynomial degree samples_y - 1)
  int samples_z = 5;  // and in depth; both at most kMaxSamples
  static constexpr int kMaxSamples = 10;
};

class WettedHullPressure {
 public:
  /// The stations of `hull` (same sections and weights as its pressure()), G of loading `g`.
  WettedHullPressure(const HullIntegrator& hull, const Loading& g,
                     const WettedHullPressureOptions& options = {});

  /// Hydrostatic plus incident-wave pressure force (X, Y, Z) [N] and moment (K, M, N) [N m]
  /// about G in the horizontal frame (buoyancy included, weight not): heave [m, depth of G],
  /// heel, trim [rad] (Attitude), G at xi_g [m] on the wave (0: trough), heading chi [rad], wave
  /// amplitude zeta_a = H/2 [m], wave number k [1/m]. `model` as in water_surface.hpp
  /// (Hydrostatic: p = rho g Z_s, the frozen waterline without the Smith effect).
  template <class S>
  Wrench6<S> operator()(const S& heave, const S& heel, const S& trim, const S& xi_g,
                        const S& heading, const S& amplitude, double wave_number,
                        WavePressure model = WavePressure::FroudeKrylov) const;

  /// Calm water: the buoyancy only (exact, no sampling).
  template <class S>
  Wrench6<S> calm(const S& heave, const S& heel, const S& trim) const;

  int sections() const { return static_cast<int>(stations_.size()); }
  const WettedHullPressureOptions& options() const { return options_; }

 private:
  static constexpr int kMaxMoments =
      (WettedHullPressureOptions::kMaxSamples + 1) * (WettedHullPressureOptions::kMaxSamples + 1);

  struct Station {
    double xb = 0.0, weight = 0.0;
    double yc = 0.0, zc = 0.0, hy = 1.0, hz = 1.0;  // box centre and half sizes [m]
    std::vector<double> y, z;                       // vertices, counter-clockwise in (y, z)
    std::vector<double> sy, sz;                     // the same in box coordinates
    std::vector<double> prefix;                     // (n + 1) x moments: Green sums of edges [0, e)
  };

  template <class S>
  Wrench6<S> evaluate(const S& heave, const S& heel, const S& trim, const S& xi_g, const S& heading,
                      const S& amplitude, double k, bool wave, WavePressure model) const;

  // Adds the Green contributions of the edge p -> q (box coordinates) to m.
  template <class S, class P, class Q>
  void add_edge(const Station& st, const P& py, const P& pz, const Q& qy, const Q& qz,
                std::array<S, kMaxMoments>& m) const;

  WettedHullPressureOptions options_;
  int ny_ = 0, nz_ = 0, moments_ = 0;  // moments (ny + 1) x (nz + 1), index i (nz + 1) + j
  double rho_g_ = 0.0, depth_scale_ = 1.0;
  std::vector<double> nodes_y_, nodes_z_;  // Chebyshev nodes in [-1, 1]
  Eigen::MatrixXd fit_y_, fit_z_;          // inverse Vandermonde matrices
  std::vector<double> edge_t_, edge_w_;    // Gauss-Legendre on [0, 1] along the edges
  std::vector<Station> stations_;
};

// ---------------------------------------------------------------------------------------------

namespace detail {
/// Gives AutoDiff arguments without derivatives (e.g. AD(0.7) for a constant) zero derivatives
/// of the common size; no-op for double and fixed-size derivatives.
template <class S, std::size_t N>
void cohere_derivatives(std::array<S, N>& v) {
  if constexpr (!std::is_arithmetic_v<S>) {
    Eigen::Index n = 0;
    for (const S& x : v) n = std::max<Eigen::Index>(n, x.derivatives().size());
    for (S& x : v)
      if (x.derivatives().size() != n)
        x.derivatives() = std::decay_t<decltype(x.derivatives())>::Zero(n);
  }
}
}  // namespace detail

template <class S, class P, class Q>
void WettedHullPressure::add_edge(const Station& st, const P& py, const P& pz, const Q& qy,
                                  const Q& qz, std::array<S, kMaxMoments>& m) const {
  // int s_y^i s_z^j dA = hy hz oint s_y^{i+1} / (i + 1) s_z^j ds_z (counter-clockwise).
  const S dy = S(qy - py), dz = S(qz - pz);
  const double jac = st.hy * st.hz;
  std::array<S, WettedHullPressureOptions::kMaxSamples + 2> powy;
  std::array<S, WettedHullPressureOptions::kMaxSamples + 1> powz;
  for (std::size_t g = 0; g < edge_t_.size(); ++g) {
    const S y = S(py + edge_t_[g] * dy), z = S(pz + edge_t_[g] * dz);
    powy[0] = S(dz * (edge_w_[g] * jac));
    for (int i = 1; i <= ny_ + 1; ++i) powy[static_cast<std::size_t>(i)] = powy[i - 1] * y;
    powz[0] = S(dz * 0.0 + 1.0);
    for (int j = 1; j <= nz_; ++j) powz[static_cast<std::size_t>(j)] = powz[j - 1] * z;
    for (int i = 0; i <= ny_; ++i) {
      const S a = powy[static_cast<std::size_t>(i) + 1] * (1.0 / (i + 1));
      for (int j = 0; j <= nz_; ++j)
        m[static_cast<std::size_t>(i * (nz_ + 1) + j)] += a * powz[static_cast<std::size_t>(j)];
    }
  }
}

template <class S>
Wrench6<S> WettedHullPressure::operator()(const S& heave, const S& heel, const S& trim,
                                          const S& xi_g, const S& heading, const S& amplitude,
                                          double wave_number, WavePressure model) const {
  // In double a zero amplitude is calm water; an AutoDiff zero may carry a derivative.
  const bool wave = !std::is_arithmetic_v<S> || detail::scalar_value(amplitude) != 0.0;
  return evaluate(heave, heel, trim, xi_g, heading, amplitude, wave_number, wave, model);
}

template <class S>
Wrench6<S> WettedHullPressure::calm(const S& heave, const S& heel, const S& trim) const {
  const S zero = heave * 0.0;
  return evaluate(heave, heel, trim, zero, zero, zero, 0.0, false, WavePressure::Hydrostatic);
}

template <class S>
Wrench6<S> WettedHullPressure::evaluate(const S& heave_in, const S& heel_in, const S& trim_in,
                                        const S& xi_g_in, const S& heading_in,
                                        const S& amplitude_in, double k, bool wave,
                                        WavePressure model) const {
  std::array<S, 6> in{heave_in, heel_in, trim_in, xi_g_in, heading_in, amplitude_in};
  detail::cohere_derivatives(in);
  const S &heave = in[0], &heel = in[1], &trim = in[2], &xi_g = in[3], &heading = in[4],
          &amplitude = in[5];
  // Every constant of S carries zero derivatives of the inputs' size (an empty dynamic
  // derivative vector inside a compound AutoDiff expression is undefined behaviour).
  const S zero = heave * 0.0;
  using detail::scalar_value;
  using std::cos;
  using std::exp;
  using std::sin;
  constexpr int kMax = WettedHullPressureOptions::kMaxSamples;
  const bool fk = model == WavePressure::FroudeKrylov;
  const double rg = rho_g_;

  // R = R_y(theta) R_x(phi) (attitude.hpp).
  const S cp = cos(heel), sp = sin(heel), ct = cos(trim), st = sin(trim);
  const S r00 = ct, r01 = st * sp, r02 = st * cp;
  const S r11 = cp, r12 = -sp;
  const S r20 = -st, r21 = ct * sp, r22 = ct * cp;
  // xi = xi_G + x_h cos(chi) - y_h sin(chi): its rates along body x, y, z.
  const S ch = wave ? S(cos(heading)) : S(zero + 1.0), sh = wave ? S(sin(heading)) : zero;
  const S ax = r00 * ch, ay = r01 * ch - r11 * sh, az = r02 * ch - r12 * sh;
  const double a_v = scalar_value(amplitude), r20_v = scalar_value(r20), r22_v = scalar_value(r22),
               az_v = scalar_value(az), heave_v = scalar_value(heave);

  S vol(zero), bx(zero), by(zero), bz(zero);   // buoyancy: int {1, x, y, z} dV
  S sa(zero), xa(zero), ya(zero), za(zero);    // int {1, x, y, z} A dV
  S sb(zero), xb_b(zero), yb(zero), zb(zero);  // int {1, x, y, z} B dV
  std::array<S, kMaxMoments> ms;               // moments of the S-typed edges
  std::array<double, kMaxMoments> md;          // of the fixed hull edges
  std::array<S, kMax * kMax> fa, fb, tmp;      // samples, then coefficients
  std::array<S, kMax> cyc, cys, czc, czs;      // e^{i k xi} factors
  const std::size_t nm = static_cast<std::size_t>(moments_);

  for (const Station& sec : stations_) {
    const double xbv = sec.xb;
    const S zc0 = heave + r20 * xbv;  // depth of the section's body origin (y = z = 0)
    const S xi0 = xi_g + ax * xbv;
    // The line L(y, z) = d0 + dy y + dz (z - zr) > 0 below the water.
    S d0, dy, dz, zr;
    if (!wave) {
      d0 = zc0;
      dy = r21;
      dz = r22;
      zr = zero;
    } else {
      // Newton in double for the centreline crossing D(0, z) = 0, then one step in S.
      const double zc0_v = heave_v + r20_v * xbv, xi0_v = scalar_value(xi0);
      double z = std::abs(r22_v) > 0.05 ? -zc0_v / r22_v : sec.zc;
      const double span = 4.0 * (sec.hy + sec.hz) + 4.0 * a_v;
      bool ok = false;
      for (int it = 0; it < 30; ++it) {
        const double ph = k * (xi0_v + az_v * z);
        const double d = zc0_v + r22_v * z - a_v * std::cos(ph);
        const double ddz = r22_v + a_v * k * std::sin(ph) * az_v;
        if (!(std::abs(ddz) > 1e-3)) break;
        const double step = d / ddz;
        z -= step;
        z = std::min(std::max(z, sec.zc - span), sec.zc + span);
        if (std::abs(step) < 1e-14 * depth_scale_) {
          ok = true;
          break;
        }
      }
      const S ph = k * (xi0 + az * z);
      const S cph = cos(ph), sph = sin(ph);
      const S slope = amplitude * k * sph;
      S d = zc0 + r22 * z - amplitude * cph;
      S ddz = r22 + slope * az;
      if (ok) {
        zr = z - d / ddz;  // value z (converged), derivative the implicit one
        const S ph2 = k * (xi0 + az * zr);
        const S c2 = cos(ph2), s2 = sin(ph2);
        const S slope2 = amplitude * k * s2;
        d0 = zc0 + r22 * zr - amplitude * c2;
        dy = r21 + slope2 * ay;
        dz = r22 + slope2 * az;
      } else {  // no crossing found (e.g. heel near 90 deg): the tangent at the fixed point
        zr = S(zero + z);
        d0 = d;
        dy = r21 + slope * ay;
        dz = ddz;
      }
    }
    const double d0v = scalar_value(d0), dyv = scalar_value(dy), dzv = scalar_value(dz),
                 zrv = scalar_value(zr);
    const std::size_t n = sec.y.size();
    // Wet flags of the vertices (values only).
    auto depth_v = [&](std::size_t i) { return d0v + dyv * sec.y[i] + dzv * (sec.z[i] - zrv); };
    std::size_t wet_count = 0, start = n;
    for (std::size_t i = 0; i < n; ++i) {
      const bool w = depth_v(i) > 0.0;
      wet_count += w;
      if (w && start == n && !(depth_v((i + n - 1) % n) > 0.0)) start = i;  // an entry vertex
    }
    if (wet_count == 0) continue;

    for (std::size_t q = 0; q < nm; ++q) {
      ms[q] = zero;
      md[q] = 0.0;
    }
    bool s_edges = false;
    if (wet_count == n) {
      for (std::size_t q = 0; q < nm; ++q) md[q] = sec.prefix[n * nm + q];
    } else {
      // Walk from the first entry vertex: chains of wet vertices [a, b], each entered from the
      // crossing on edge (a - 1, a) and left through the crossing on edge (b, b + 1); every exit
      // is joined along the line to the next entry (Sutherland-Hodgman order).
      auto crossing = [&](std::size_t i, std::size_t j, S& cy, S& cz) {
        const S li = d0 + dy * sec.y[i] + dz * (sec.z[i] - zr);
        const S lj = d0 + dy * sec.y[j] + dz * (sec.z[j] - zr);
        const S t = li / (li - lj);
        cy = sec.sy[i] + t * (sec.sy[j] - sec.sy[i]);
        cz = sec.sz[i] + t * (sec.sz[j] - sec.sz[i]);
      };
      auto add_range = [&](std::size_t a, std::size_t b) {  // edges a .. b-1 (cyclic), a != b
        const double* pb = &sec.prefix[b * nm];
        const double* pa = &sec.prefix[a * nm];
        if (b >= a) {
          for (std::size_t q = 0; q < nm; ++q) md[q] += pb[q] - pa[q];
        } else {
          const double* pn = &sec.prefix[n * nm];
          for (std::size_t q = 0; q < nm; ++q) md[q] += pn[q] - pa[q] + pb[q];
        }
      };
      S first_y(zero), first_z(zero), exit_y(zero), exit_z(zero);
      bool have_exit = false;
      std::size_t i = start;
      for (std::size_t visited = 0; visited < n;) {
        // i is an entry vertex: the crossing on the edge (i - 1, i).
        const std::size_t prev = (i + n - 1) % n;
        S ey, ez;
        crossing(prev, i, ey, ez);
        add_edge(sec, ey, ez, sec.sy[i], sec.sz[i], ms);
        if (have_exit) {
          add_edge(sec, exit_y, exit_z, ey, ez, ms);
        } else {
          first_y = ey;
          first_z = ez;
        }
        // Follow the wet chain.
        std::size_t b = i;
        std::size_t steps = 0;
        while (depth_v((b + 1) % n) > 0.0 && steps < n) {
          b = (b + 1) % n;
          ++steps;
        }
        if (b != i) add_range(i, b);
        const std::size_t next = (b + 1) % n;
        crossing(b, next, exit_y, exit_z);
        add_edge(sec, sec.sy[b], sec.sz[b], exit_y, exit_z, ms);
        have_exit = true;
        visited += steps + 1;
        // Skip the dry vertices to the next entry.
        std::size_t j = next;
        while (!(depth_v(j) > 0.0) && visited < n) {
          j = (j + 1) % n;
          ++visited;
        }
        if (j == start || visited >= n) break;
        i = j;
      }
      add_edge(sec, exit_y, exit_z, first_y, first_z, ms);
      s_edges = true;
    }
    auto moment = [&](int i, int j) -> S {
      const std::size_t q = static_cast<std::size_t>(i * (nz_ + 1) + j);
      return s_edges ? S(ms[q] + md[q]) : S(zero + md[q]);
    };
    const double w = sec.weight;
    {
      const S m00 = moment(0, 0);
      vol += w * m00;
      bx += w * (xbv * m00);
      by += w * (sec.yc * m00 + sec.hy * moment(1, 0));
      bz += w * (sec.zc * m00 + sec.hz * moment(0, 1));
    }
    if (!wave) continue;

    // Samples of the wave part of grad p = A (cos chi, -sin chi, 0) + B e_z on the grid.
    const S dzdy = r21, dzdz = r22;
    for (int i = 0; i < ny_; ++i) {
      const double yi = sec.yc + sec.hy * nodes_y_[static_cast<std::size_t>(i)];
      const S ph = k * (xi0 + ay * yi);
      cyc[static_cast<std::size_t>(i)] = cos(ph);
      cys[static_cast<std::size_t>(i)] = sin(ph);
    }
    for (int j = 0; j < nz_; ++j) {
      const double zj = sec.zc + sec.hz * nodes_z_[static_cast<std::size_t>(j)];
      const S ph = k * (az * zj);
      czc[static_cast<std::size_t>(j)] = cos(ph);
      czs[static_cast<std::size_t>(j)] = sin(ph);
    }
    const S ak = amplitude * k;
    for (int i = 0; i < ny_; ++i) {
      const double yi = sec.yc + sec.hy * nodes_y_[static_cast<std::size_t>(i)];
      const S zi = zc0 + dzdy * yi;
      for (int j = 0; j < nz_; ++j) {
        const double zj = sec.zc + sec.hz * nodes_z_[static_cast<std::size_t>(j)];
        const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
        const S c = cyc[a] * czc[b] - cys[a] * czs[b];  // cos(k xi)
        const S s = cys[a] * czc[b] + cyc[a] * czs[b];  // sin(k xi)
        const std::size_t q = static_cast<std::size_t>(i * nz_ + j);
        if (fk) {
          const S zeta = -amplitude * c;
          const S decay = exp(-k * (zi + dzdz * zj + zeta));
          fa[q] = rg * ak * s * decay * (1.0 - k * zeta);
          fb[q] = -rg * k * zeta * decay;
        } else {
          fa[q] = rg * ak * s;
          fb[q] = zero;
        }
      }
    }
    // Coefficients c = Vy^{-1} F Vz^{-T} and the integrals int {1, y, z} f dA.
    auto integrate = [&](std::array<S, kMax * kMax>& f, S& i0, S& iy, S& iz) {
      for (int i = 0; i < ny_; ++i)
        for (int j = 0; j < nz_; ++j) {
          S acc(zero);
          for (int l = 0; l < ny_; ++l)
            acc += fit_y_(i, l) * f[static_cast<std::size_t>(l * nz_ + j)];
          tmp[static_cast<std::size_t>(i * nz_ + j)] = acc;
        }
      i0 = zero;
      S sy(zero), sz(zero);
      for (int i = 0; i < ny_; ++i)
        for (int j = 0; j < nz_; ++j) {
          S c(zero);
          for (int l = 0; l < nz_; ++l)
            c += fit_z_(j, l) * tmp[static_cast<std::size_t>(i * nz_ + l)];
          i0 += c * moment(i, j);
          sy += c * moment(i + 1, j);
          sz += c * moment(i, j + 1);
        }
      iy = sec.yc * i0 + sec.hy * sy;
      iz = sec.zc * i0 + sec.hz * sz;
    };
    S i0, iy, iz;
    integrate(fa, i0, iy, iz);
    sa += w * i0;
    xa += w * (xbv * i0);
    ya += w * iy;
    za += w * iz;
    if (fk) {
      integrate(fb, i0, iy, iz);
      sb += w * i0;
      xb_b += w * (xbv * i0);
      yb += w * iy;
      zb += w * iz;
    }
  }

  Wrench6<S> out;
  // Buoyancy -rho g V e_z through the centroid u = R (bx, by, bz) / V: moment -rho g u x e_z V.
  const S ux = r00 * bx + r01 * by + r02 * bz;
  const S uy = r11 * by + r12 * bz;
  out[0] = zero;
  out[1] = zero;
  out[2] = -rg * vol;
  out[3] = -rg * uy;
  out[4] = rg * ux;
  out[5] = zero;
  if (!wave) return out;
  // Wave part: F = -sum (A h + B e_z) dV, M = -sum r x (A h + B e_z) dV, r = x R e_x + y R e_y
  // + z R e_z, h = (cos chi, -sin chi, 0).
  const S hx = ch, hy = -sh;
  out[0] -= sa * hx;
  out[1] -= sa * hy;
  out[2] -= sb;
  // v x (a h + b e_z) = (v_y b - v_z a h_y, v_z a h_x - v_x b, a (v_x h_y - v_y h_x)).
  auto cross_add = [&](const S& vx, const S& vy, const S& vz, const S& a, const S& b) {
    out[3] -= vy * b - vz * a * hy;
    out[4] -= vz * a * hx - vx * b;
    out[5] -= a * (vx * hy - vy * hx);
  };
  cross_add(r00, zero, r20, xa, xb_b);  // R e_x = (ct, 0, -st)
  cross_add(r01, r11, r21, ya, yb);     // R e_y
  cross_add(r02, r12, r22, za, zb);     // R e_z
  return out;
}

}  // namespace ship
