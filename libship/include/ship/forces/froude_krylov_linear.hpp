#pragma once
// Linear Froude-Krylov force and moments of a regular wave, all six modes, any heading, on the
// hull at its calm-water attitude (heave, trim; heel 0): the O(H) part of the exact pressure
// integration HullIntegrator::pressure (hydrostatics/hull_integrator.hpp), evaluated section by
// section.
//
// Derivation (deep water, z down, horizontal frame about G; water_surface.hpp conventions):
// the incident-wave pressure is p_d = rho g Re{A e^{-k Z} e^{i k xi_rel}}, A = -zeta_a e^{i k xi_G}
// (elevation -zeta_a cos(k xi)), xi_rel = x_h cos(chi) - y_h sin(chi). Closing the mean wetted
// hull by the calm waterplane WP (Gauss' theorem; p_d != 0 there),
//   F = -rho g Re{A [g I_0 + e_z W_0]},      g = (i k cos chi, -i k sin chi, -k),
//   M = -rho g Re{A [I_r x g + (W_y, -W_x, 0)]},
// with the volume integrals I_0 = int_V e^{-kZ + i k xi_rel} dV, I_r = int_V r (...) dV and the
// waterplane integrals W_0, W_x, W_y = int_WP {1, x_h, y_h} e^{i k xi_rel} dA. Each section's
// integrals are reduced by Green's theorem to its contour, with the depth direction integrated in
// closed form (phi-functions of the complex exponent) and Gauss-Legendre points along the edges;
// the sections are those of the hydrostatics (Gauss points in x).
//
// Finite beam in oblique seas: the transverse phase e^{-i k sin(chi) y} is integrated across each
// section exactly; for a wall-sided section of breadth B this is the factor
// sin(k sin(chi) B/2) / (k sin(chi) B/2) (the integral of e^{-i k_y y} over the beam; the same
// factor multiplies the sectional forces in the slender-body wave forces of Umeda's broaching
// models, e.g. Umeda 1999, J. Mar. Sci. Technol. 4 -- recalled from the literature, not verified
// against the paper).
//
// DepthAttenuation::MidDraught replaces e^{-k Z} by e^{-k d(x)/2} on each section (d the local
// draught), as the SGISC surf-riding formula does: its surge amplitude at chi = 0 and zero trim is
// rho g k zeta_a |int S(x) e^{-k d/2} e^{i k x} dx|, the formula of forces/froude_krylov_surge.hpp.
//
// Templated over the scalar (k, chi, xi_G, amplitude) for AutoDiff; the section data are fixed at
// construction. Cost ~ (sections x edges x 3) exponentials per call; models that need it millions
// of times use FroudeKrylovHeadingTable (below) for a fixed wave.

#include <array>
#include <cmath>
#include <vector>

#include "ship/detail/scalar.hpp"
#include "ship/hydrostatics/attitude.hpp"
#include "ship/hydrostatics/hull_integrator.hpp"
#include "ship/math/periodic_spline.hpp"

namespace ship {

enum class DepthAttenuation { Exact, MidDraught };

namespace detail {

/// Minimal complex arithmetic over any scalar (std::complex is unspecified for AutoDiff types).
template <class S>
struct Cx {
  S re, im;
  Cx() : re(0.0), im(0.0) {}
  Cx(S r, S i) : re(std::move(r)), im(std::move(i)) {}
  Cx operator+(const Cx& o) const { return {re + o.re, im + o.im}; }
  Cx operator-(const Cx& o) const { return {re - o.re, im - o.im}; }
  Cx operator*(const Cx& o) const { return {re * o.re - im * o.im, re * o.im + im * o.re}; }
  Cx operator*(const S& s) const { return {re * s, im * s}; }
  Cx& operator+=(const Cx& o) {
    re += o.re;
    im += o.im;
    return *this;
  }
};

template <class S>
Cx<S> cexp(const Cx<S>& z) {
  using std::cos;
  using std::exp;
  using std::sin;
  const S m = exp(z.re);
  return {m * cos(z.im), m * sin(z.im)};
}

template <class S>
Cx<S> cdiv(const Cx<S>& a, const Cx<S>& b) {
  const S d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}

/// phi1(z) = (e^z - 1)/z and psi(z) = int_0^1 t e^{z t} dt = (e^z (z - 1) + 1)/z^2: Taylor
/// series to z^9 for |z| < 0.1 (truncation < 1e-16), closed forms otherwise (cancellation
/// error < 1e-13 there).
template <class S>
void phi_functions(const Cx<S>& z, Cx<S>& phi1, Cx<S>& psi) {
  const double size = std::hypot(scalar_value(z.re), scalar_value(z.im));
  if (size < 0.1) {
    // Horner in z: phi1 = sum z^n/(n+1)!, psi = sum z^n/(n! (n+2)), n = 0..9.
    static constexpr double a[10] = {1.0,          1.0 / 2,      1.0 / 6,    1.0 / 24,
                                     1.0 / 120,    1.0 / 720,    1.0 / 5040, 1.0 / 40320,
                                     1.0 / 362880, 1.0 / 3628800};
    static constexpr double b[10] = {1.0 / 2,      1.0 / 3,      1.0 / 8,    1.0 / 30,
                                     1.0 / 144,    1.0 / 840,    1.0 / 5760, 1.0 / 45360,
                                     1.0 / 403200, 1.0 / 3991680};
    phi1 = Cx<S>(S(a[9]), S(0.0));
    psi = Cx<S>(S(b[9]), S(0.0));
    for (int n = 8; n >= 0; --n) {
      phi1 = phi1 * z + Cx<S>(S(a[n]), S(0.0));
      psi = psi * z + Cx<S>(S(b[n]), S(0.0));
    }
    return;
  }
  const Cx<S> one(S(1.0), S(0.0));
  const Cx<S> e = cexp(z);
  phi1 = cdiv(e - one, z);
  psi = cdiv(e * (z - one) + one, z * z);
}

}  // namespace detail

/// Six components about G in the horizontal frame: force (X, Y, Z) [N], moment (K, M, N) [N m].
template <class S>
using Wrench6 = std::array<S, 6>;

class LinearFroudeKrylov {
 public:
  /// The wet sections of `hull` at the calm attitude `a` of loading `g` (heel must be 0).
  LinearFroudeKrylov(const HullIntegrator& hull, const Loading& g, const Attitude& a,
                     DepthAttenuation depth = DepthAttenuation::Exact, int edge_points = 3);

  /// Wave number k [1/m], heading chi [rad], position xi_G [m] of G on the wave (0: trough at G),
  /// amplitude zeta_a [m].
  template <class S>
  Wrench6<S> operator()(const S& k, const S& heading, const S& xi_g, const S& amplitude) const;

  /// The complex amplitudes C_j (k, chi): F_j = Re{-zeta_a e^{i k xi_G} C_j}.
  template <class S>
  std::array<detail::Cx<S>, 6> coefficients(const S& k, const S& heading) const;

  DepthAttenuation depth_attenuation() const { return depth_; }

 private:
  struct Node {
    double y, h, dy;  // edge Gauss point and its weight in -dy (Green's theorem, CCW)
  };
  struct Section {
    double weight = 0.0;      // Gauss weight in x
    double xb = 0.0;          // body x of the section (from G)
    double half_depth = 0.0;  // d(x)/2 for MidDraught
    std::vector<Node> nodes;
    // waterplane chords (heel 0): from y_low to y_high at the horizontal position x_h
    struct Chord {
      double y_low, y_high, x_h;
    };
    std::vector<Chord> chords;
  };
  Eigen::Matrix3d r_;
  double heave_ = 0.0, kg_ = 0.0, stretch_ = 1.0, rho_g_ = 0.0;
  DepthAttenuation depth_;
  std::vector<Section> sections_;
};

template <class S>
std::array<detail::Cx<S>, 6> LinearFroudeKrylov::coefficients(const S& k, const S& heading) const {
  using detail::Cx;
  using std::cos;
  using std::sin;
  const S c = cos(heading), s = sin(heading);
  const Eigen::Matrix3d& r = r_;
  const bool exact = depth_ == DepthAttenuation::Exact;
  // Exponent E(y, h) = E0 + cy y + ch h on a section (r_h = a + R e_y y - R e_z h).
  const Cx<S> cy(exact ? S(-k * r(2, 1)) : S(0.0), k * (r(0, 1) * c - r(1, 1) * s));
  const Cx<S> ch(exact ? S(k * r(2, 2)) : S(0.0), -k * (r(0, 2) * c - r(1, 2) * s));
  Cx<S> i0, ix, iy, iz, w0, wx, wy;
  for (const Section& sec : sections_) {
    const Eigen::Vector3d a = r * Eigen::Vector3d(sec.xb, 0.0, kg_);
    const S decay = exact ? S(-k * (heave_ + a.z())) : S(-k * sec.half_depth);
    const Cx<S> e0(decay, k * (a.x() * c - a.y() * s));
    Cx<S> m0, my, mh;  // int {1, y, h} e^E dA over the wet section
    for (const Node& n : sec.nodes) {
      Cx<S> phi1, psi;
      detail::phi_functions(ch * n.h, phi1, psi);  // h_ref = 0 (the keel)
      const Cx<S> base = detail::cexp(e0 + cy * n.y) * n.dy;
      const Cx<S> q0 = base * phi1 * n.h;
      m0 += q0;
      my += q0 * n.y;
      mh += base * psi * (n.h * n.h);
    }
    const S w(sec.weight);
    i0 += m0 * w;
    // body moments (x_b, y, KG - h) -> horizontal r = R r_b
    const Cx<S> bx = m0 * sec.xb, by = my, bz = m0 * kg_ - mh;
    ix += (bx * r(0, 0) + by * r(0, 1) + bz * r(0, 2)) * w;
    iy += (bx * r(1, 0) + by * r(1, 1) + bz * r(1, 2)) * w;
    iz += (bx * r(2, 0) + by * r(2, 1) + bz * r(2, 2)) * w;
    for (const auto& chord : sec.chords) {
      // e^{i k xi_rel} along the chord at heel 0: xi_rel = x_h c - y s.
      const S len(chord.y_high - chord.y_low);
      const Cx<S> start = detail::cexp(Cx<S>(S(0.0), k * (chord.x_h * c - chord.y_low * s)));
      Cx<S> phi1, psi;
      detail::phi_functions(Cx<S>(S(0.0), -k * s * len), phi1, psi);
      const Cx<S> integral = start * phi1 * len;
      const Cx<S> first = start * (phi1 * chord.y_low + psi * len) * len;
      const S ws(sec.weight * stretch_);
      w0 += integral * ws;
      wx += integral * (ws * chord.x_h);
      wy += first * ws;
    }
  }
  // g = (i k c, -i k s, -k)
  const Cx<S> gx(S(0.0), k * c), gy(S(0.0), -k * s), gz(-k, S(0.0));
  const double rg = rho_g_;
  std::array<Cx<S>, 6> out;
  out[0] = (gx * i0) * rg;
  out[1] = (gy * i0) * rg;
  out[2] = (gz * i0 + w0) * rg;
  out[3] = (iy * gz - iz * gy + wy) * rg;
  out[4] = (iz * gx - ix * gz - wx) * rg;
  out[5] = (ix * gy - iy * gx) * rg;
  return out;
}

template <class S>
Wrench6<S> LinearFroudeKrylov::operator()(const S& k, const S& heading, const S& xi_g,
                                          const S& amplitude) const {
  using std::cos;
  using std::sin;
  const auto cj = coefficients(k, heading);
  // F_j = -Re{A C_j}, A = -zeta_a e^{i k xi_G}: F_j = zeta_a Re{e^{i k xi_G} C_j}.
  const S ck = cos(k * xi_g), sk = sin(k * xi_g);
  Wrench6<S> f;
  for (int j = 0; j < 6; ++j)
    f[static_cast<std::size_t>(j)] = amplitude * (ck * cj[j].re - sk * cj[j].im);
  return f;
}

}  // namespace ship

namespace ship {

/// LinearFroudeKrylov for one wave number, tabulated over the heading: each complex coefficient
/// C_j(chi) as two periodic cubic splines (math/periodic_spline.hpp) on `headings` uniform
/// headings. Evaluation costs 12 spline lookups; templated over the scalar.
class FroudeKrylovHeadingTable {
 public:
  FroudeKrylovHeadingTable() = default;
  FroudeKrylovHeadingTable(const LinearFroudeKrylov& fk, double wave_number, int headings = 72);

  template <class S>
  Wrench6<S> operator()(const S& heading, const S& xi_g, const S& amplitude) const {
    using std::cos;
    using std::sin;
    const S ck = cos(k_ * xi_g), sk = sin(k_ * xi_g);
    Wrench6<S> f;
    for (std::size_t j = 0; j < 6; ++j)
      f[j] = amplitude * (ck * re_[j](heading) - sk * im_[j](heading));
    return f;
  }
  double wave_number() const { return k_; }

 private:
  double k_ = 0.0;
  std::array<PeriodicCubicSpline, 6> re_, im_;
};

}  // namespace ship
