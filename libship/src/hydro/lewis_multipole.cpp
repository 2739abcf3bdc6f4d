#include "ship/hydro/lewis_multipole.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>

#include "cont/core/errors.hpp"
#include "cont/periodic/collocation_mesh.hpp"
#include "ship/hydro/exponential_integral.hpp"
#include "ship/math/constants.hpp"

namespace ship {

namespace {

using cd = std::complex<double>;
const cd kI(0.0, 1.0);

// The singularity at the origin and its gradient at a point (y >= 0, z <= 0) of the starboard
// half: the source G (3) for heave, the horizontal dipole dG/dy for sway and roll. With
// w = nu (z + i y), E = e^w E1(w), E' = E - 1/w, E'' = E' + 1/w^2, and dw/dz = nu, dw/dy = i nu.
struct Singularity {
  cd value, dy, dz;
};

Singularity singularity(bool dipole, double y, double z, double nu) {
  const cd w = nu * cd(z, y);
  const cd E = std::exp(w) * exponential_integral_e1(w);
  const cd dE = E - 1.0 / w, d2E = dE + 1.0 / (w * w);
  const cd wave = 2.0 * kPi * std::exp(nu * z) * std::exp(cd(0.0, -nu * y));  // 2 pi e^{nu(z-iy)}
  if (!dipole)
    return {-2.0 * E.real() + kI * wave, -2.0 * nu * (kI * dE).real() + nu * wave,
            -2.0 * nu * dE.real() + kI * nu * wave};
  return {-2.0 * nu * (kI * dE).real() + nu * wave,
          2.0 * nu * nu * d2E.real() - kI * nu * nu * wave,
          -2.0 * nu * nu * (kI * d2E).real() + nu * nu * wave};
}

// Multipole k of the basis, k = 1..N, as c_p zeta^{-p} terms: (4) for heave, (5) for sway and
// roll, or the infinite-frequency i zeta^{-p}.
struct Term {
  cd coefficient;
  int power;  // zeta^{-power}
};

// Infinite frequency: one term, the others zero.
std::array<Term, 4> multipole(bool odd, int k, double nu_M, double a1, double a3, bool infinite) {
  const int n = odd ? 2 * k + 1 : 2 * k;  // the leading cos n alpha / rho^n
  if (infinite) return {{{kI, odd ? 2 * k : 2 * k - 1}, {0.0, 0}, {0.0, 0}, {0.0, 0}}};
  return {{{1.0, n},
           {-kI * nu_M / double(n - 1), n - 1},
           {kI * nu_M * a1 / double(n + 1), n + 1},
           {3.0 * kI * nu_M * a3 / double(n + 3), n + 3}}};
}

// Physical point, mapping derivative and normal at alpha on the hull (rho = 1).
struct HullPoint {
  double y, z;
  cd dW;      // W'(zeta)
  cd zeta;    // e^{i alpha}
  cd normal;  // N = zeta W' / |W'| = n_y + i n_s
};

HullPoint hull_point(const LewisSection& s, double alpha) {
  const cd zeta = std::exp(cd(0.0, alpha));
  const double M = s.scale;
  const cd W = M * (zeta + s.a1 / zeta + s.a3 / (zeta * zeta * zeta));
  const cd dW = M * (1.0 - s.a1 / (zeta * zeta) - 3.0 * s.a3 / std::pow(zeta, 4));
  return {std::max(W.real(), 0.0), std::min(-W.imag(), 0.0), dW, zeta, zeta * dW / std::abs(dW)};
}

// Generalised normals (sway, heave, roll) at a hull point: n_y, n_s (= -n_z), z n_y - y n_z.
Eigen::Vector3d generalised_normals(const HullPoint& p) {
  const double ny = p.normal.real(), nz = -p.normal.imag();
  return {ny, -nz, p.z * ny - p.y * nz};
}

// The potential basis of one parity at a hull point: column 0 the singularity (absent at
// infinite frequency), then the multipoles; value and normal derivative.
struct Basis {
  Eigen::RowVectorXcd value, normal_derivative;
};

Basis basis(const LewisSection& s, const HullPoint& p, bool odd, int terms, double nu,
            bool infinite) {
  const int offset = infinite ? 0 : 1;
  Basis b{Eigen::RowVectorXcd::Zero(terms + offset), Eigen::RowVectorXcd::Zero(terms + offset)};
  if (!infinite) {
    const Singularity g = singularity(odd, p.y, p.z, nu);
    b.value[0] = g.value;
    b.normal_derivative[0] = g.dy * p.normal.real() - g.dz * p.normal.imag();
  }
  const double abs_dW = std::abs(p.dW);
  for (int k = 1; k <= terms; ++k) {
    cd F = 0.0, zeta_dF = 0.0;  // F and zeta F'
    for (const Term& t : multipole(odd, k, nu * s.scale, s.a1, s.a3, infinite)) {
      const cd zp = t.coefficient * std::pow(p.zeta, -t.power);
      F += zp;
      zeta_dF -= double(t.power) * zp;
    }
    b.value[offset + k - 1] = F.real();
    b.normal_derivative[offset + k - 1] = zeta_dF.real() / abs_dW;
  }
  return b;
}

// The coefficients with N multipoles and K collocation points.
SectionHydrodynamics solve_with(const LewisSection& section, double omega, int N, int K,
                                const LewisMultipoleSettings& settings) {
  const bool infinite = std::isinf(omega);
  const double g = settings.gravity, rho = settings.water_density;
  const double nu = infinite ? 0.0 : omega * omega / g;
  const int unknowns = N + (infinite ? 0 : 1);

  // Least squares on the body condition, rows weighted by sqrt(dl): points at the midpoints of
  // K equal intervals of alpha in (0, pi/2).
  const double d_alpha = 0.5 * kPi / K;
  Eigen::MatrixXcd A_even(K, unknowns), A_odd(K, unknowns);
  Eigen::MatrixXcd rhs_even(K, 1), rhs_odd(K, 2);
  for (int i = 0; i < K; ++i) {
    const HullPoint p = hull_point(section, (i + 0.5) * d_alpha);
    const double w = std::sqrt(std::abs(p.dW) * d_alpha);
    const Eigen::Vector3d n = generalised_normals(p);
    A_even.row(i) = w * basis(section, p, false, N, nu, infinite).normal_derivative;
    A_odd.row(i) = w * basis(section, p, true, N, nu, infinite).normal_derivative;
    rhs_even(i, 0) = w * n[1];
    rhs_odd(i, 0) = w * n[0];
    rhs_odd(i, 1) = w * n[2];
  }
  // Scale the columns (the multipoles grow with their order on the hull) for the solve and the
  // condition estimate.
  const auto solve = [](const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& rhs, double& rcond) {
    const Eigen::VectorXd scale = A.colwise().norm().transpose().cwiseInverse();
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXcd> qr(A * scale.asDiagonal());
    // |R_nn / R_11| of the pivoted QR: a cheap estimate of the reciprocal condition number.
    const auto R = qr.matrixQR().diagonal().cwiseAbs();
    rcond = R[R.size() - 1] / R[0];
    return Eigen::MatrixXcd(scale.asDiagonal() * qr.solve(rhs));
  };
  double rcond_even = 0.0, rcond_odd = 0.0;
  const Eigen::MatrixXcd c_even = solve(A_even, rhs_even, rcond_even);
  const Eigen::MatrixXcd c_odd = solve(A_odd, rhs_odd, rcond_odd);

  // Potentials and the force integrals at Gauss-Legendre nodes of alpha in (0, pi/2).
  const cont::GaussLegendre gauss(settings.quadrature_points);
  const int Q = settings.quadrature_points;
  SectionHydrodynamics out;
  out.frequency = omega;
  out.midpoints.resize(Q, 2);
  out.lengths.resize(Q);
  out.normals.resize(Q, 3);
  out.potentials.resize(Q, 3);
  for (int q = 0; q < Q; ++q) {
    const double alpha = 0.5 * kPi * gauss.nodes[q];
    const HullPoint p = hull_point(section, alpha);
    out.midpoints.row(q) << p.y, p.z;
    out.lengths[q] = 0.5 * kPi * gauss.weights[q] * std::abs(p.dW);
    out.normals.row(q) = generalised_normals(p).transpose();
    const Eigen::RowVectorXcd v_even = basis(section, p, false, N, nu, infinite).value;
    const Eigen::RowVectorXcd v_odd = basis(section, p, true, N, nu, infinite).value;
    out.potentials(q, 0) = (v_odd * c_odd.col(0))(0);
    out.potentials(q, 1) = (v_even * c_even.col(0))(0);
    out.potentials(q, 2) = (v_odd * c_odd.col(1))(0);
  }
  out.added_mass.setZero();
  out.damping.setZero();
  const bool odd[3] = {true, false, true};
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      if (odd[j] != odd[k]) continue;  // heave does not couple with sway and roll
      cd c = 0.0;
      for (int q = 0; q < Q; ++q) c += out.potentials(q, j) * out.normals(q, k) * out.lengths[q];
      c *= -2.0 * rho;  // both halves
      out.added_mass(k, j) = c.real();
      out.damping(k, j) = infinite ? 0.0 : -omega * c.imag();
    }
  out.reciprocal_condition = Eigen::Vector3d(rcond_odd, rcond_even, rcond_odd);
  out.wave_amplitude_ratio.setZero();
  out.energy_damping.setZero();
  if (!infinite) {
    // Far-field potential amplitudes: 2 pi A (source), 2 pi nu A (dipole).
    const double far[3] = {2.0 * kPi * nu * std::abs(c_odd(0, 0)),
                           2.0 * kPi * std::abs(c_even(0, 0)),
                           2.0 * kPi * nu * std::abs(c_odd(0, 1))};
    for (int j = 0; j < 3; ++j) {
      out.wave_amplitude_ratio[j] = nu * far[j];
      out.energy_damping[j] =
          rho * g * g * std::pow(out.wave_amplitude_ratio[j], 2) / std::pow(omega, 3);
    }
  }
  return out;
}

// The truncation error of a result: the largest difference between the pressure and the energy
// damping (finite frequency) or of the added masses of two results (infinite frequency), in the
// scale rho l^2 (x l per roll index, x omega for damping), l = max(b, d).
double energy_error(const SectionHydrodynamics& c, double rho, double l) {
  double e = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double scale = rho * l * l * (j == 2 ? l * l : 1.0) * c.frequency;
    e = std::max(e, std::abs(c.damping(j, j) - c.energy_damping[j]) / scale);
  }
  return e;
}

double added_mass_change(const SectionHydrodynamics& a, const SectionHydrodynamics& b, double rho,
                         double l) {
  double e = 0.0;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      const double scale = rho * l * l * (j == 2 ? l : 1.0) * (k == 2 ? l : 1.0);
      e = std::max(e, std::abs(a.added_mass(k, j) - b.added_mass(k, j)) / scale);
    }
  return e;
}

}  // namespace

SectionHydrodynamics lewis_multipole(const LewisSection& section, double omega,
                                     const LewisMultipoleSettings& settings) {
  const std::string where = "lewis_multipole";
  if (!(section.half_breadth > 0.0) || !(section.draught > 0.0) || !(section.scale > 0.0))
    throw cont::InputError(where, "section", "a Lewis section with positive breadth and draught");
  if (!(omega > 0.0)) throw cont::InputError(where, "omega", "must be positive");
  if (settings.terms < 1) throw cont::InputError(where, "terms", "at least one multipole");
  const bool infinite = std::isinf(omega);
  const auto points = [&](int N) {
    return settings.collocation_points > 0 ? settings.collocation_points : 4 * (N + 1);
  };
  const auto unknowns = [&](int N) { return N + (infinite ? 0 : 1); };
  if (points(settings.terms) < unknowns(settings.terms))
    throw cont::InputError(where, "collocation_points", "fewer than the unknowns");

  // Double the multipoles while the truncation error is above the tolerance (slender or
  // near-cusped forms, whose map is nearly singular close to the hull, and short waves).
  const double rho = settings.water_density;
  const double l = std::max(section.half_breadth, section.draught);
  int N = settings.terms;
  SectionHydrodynamics c = solve_with(section, omega, N, points(N), settings);
  while (settings.max_terms > N) {
    const int next = std::min(2 * N, settings.max_terms);
    if (points(next) < unknowns(next)) break;
    if (!infinite && energy_error(c, rho, l) <= settings.tolerance) break;
    SectionHydrodynamics refined = solve_with(section, omega, next, points(next), settings);
    const bool converged = infinite && added_mass_change(c, refined, rho, l) <= settings.tolerance;
    c = std::move(refined);
    N = next;
    if (converged) break;
  }
  c.multipole_terms = N;
  return c;
}

}  // namespace ship
