#pragma once
// Stability of the upright state of Roll1Dof: the damped Mathieu equation
//
//   phi'' + 2 alpha phi' + omega^2 (1 + M cos(w_e t)) phi = 0,    w_e = 2 nu omega,
//
// (eq. 4.1 linearised at phi = 0: the cubic and quadratic terms vanish to first order; the roll
// excitation, zero in following and head seas, does not change the stability of this linear
// part). Its monodromy Phi over one encounter period T_e = 2 pi / w_e has det Phi =
// exp(-2 alpha T_e) (Liouville), so the Floquet multipliers are either a complex pair of modulus
// exp(-alpha T_e) (stable) or real; the upright state is unstable iff |tr Phi| > 1 + det Phi.
// The boundaries of the instability tongues (Ince-Strutt chart with damping) are
//
//   g_n(nu, M) = sigma_n tr Phi - (1 + det Phi) = 0,   sigma_n = (-1)^n,
//
// tongue n lying near nu = 1/n (w_e / omega = 2/n): a multiplier -1 on the odd tongues (n = 1:
// principal parametric roll, the roll period twice the encounter period), +1 on the even ones
// (n = 2: roll period equal to the encounter period). g_n > 0 inside tongue n.
//
// Phi is computed with the sixth-order Magnus integrator of Blanes, Casas & Ros (2000; Blanes,
// Casas, Oteo & Ros, Phys. Rep. 470 (2009) sec. 5.4) on a fixed number of steps in the phase
// s = w_e t in [0, 2 pi]: three Gauss-Legendre samples of the matrix per step, commutators and one
// exact 2 x 2 matrix exponential. It preserves det Phi = exp(-2 alpha T_e) to rounding (the
// commutators are traceless), costs the same at every (nu, M), and is written over the scalar
// type so that Eigen's AutoDiff gives the exact derivatives of the computed g_n with respect to
// (nu, M), for the boundary curves traced by pseudo-arclength.

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

namespace analyses {

struct MonodromySettings {
  double steps_per_radian = 10.0;  // Magnus steps per radian of the fastest roll phase
                                   // (omega sqrt(1 + M) t): ~63 per roll cycle; error in
                                   // Phi ~1e-9 at M = 1 (sixth order: halving the step
                                   // divides it by 64; tests)
  int min_steps = 32;

  /// Steps over one encounter period at tuning nu and GM variation M.
  int steps(double tuning, double gm_variation) const;
};

namespace detail {

template <class S>
double value_of(const S& s) {
  if constexpr (std::is_arithmetic_v<S>)
    return s;
  else
    return s.value();
}

// C(d) = cosh(sqrt d), D(d) = sinh(sqrt d)/sqrt d, entire in d (cos/sin for d < 0), with their
// derivatives C' = D/2, D' = (C - D)/(2 d) (series near 0) carried for AutoDiff scalars.
void exponential_kernels(double d, double& C, double& D, double& dC, double& dD);

template <class S>
void exponential_kernels(const S& d, S& C, S& D) {
  double c, s, dc, ds;
  exponential_kernels(value_of(d), c, s, dc, ds);
  if constexpr (std::is_arithmetic_v<S>) {
    C = c;
    D = s;
  } else {
    C = S(c, dc * d.derivatives());
    D = S(s, ds * d.derivatives());
  }
}

}  // namespace detail

/// exp(X) of a real 2 x 2 matrix: exp(tr/2) [C(d) I + D(d) (X - tr/2 I)], d = tr^2/4 - det.
template <class S>
Eigen::Matrix<S, 2, 2> exp2x2(const Eigen::Matrix<S, 2, 2>& X) {
  using std::exp;
  const S half = 0.5 * (X(0, 0) + X(1, 1));
  const S d = half * half - (X(0, 0) * X(1, 1) - X(0, 1) * X(1, 0));
  S C, D;
  detail::exponential_kernels(d, C, D);
  Eigen::Matrix<S, 2, 2> R = D * X;
  R(0, 0) += C - D * half;
  R(1, 1) += C - D * half;
  return exp(half) * R;
}

/// The monodromy matrix over one encounter period of the damped Mathieu equation above, for the
/// state (phi, phi'), at tuning nu, GM variation M, natural frequency omega, damping alpha, by
/// `steps` sixth-order Magnus steps. S = double or an Eigen::AutoDiffScalar (derivatives with
/// respect to whatever nu and M are seeded with).
template <class S>
Eigen::Matrix<S, 2, 2> mathieu_monodromy(const S& tuning, const S& gm_variation, double omega,
                                         double alpha, int steps) {
  using Mat2 = Eigen::Matrix<S, 2, 2>;
  constexpr double kPi = 3.14159265358979323846;
  // In the phase s = w_e t: y' = B(s) y, B = (1 / w_e) [[0, 1], [-omega^2 (1 + M cos s), -2
  // alpha]].
  const S we = 2.0 * tuning * omega;
  const S b01 = 1.0 / we;
  const S b11 = -2.0 * alpha / we;
  const S k = -omega * omega / we;
  const double h = 2.0 * kPi / steps;
  const double r15 = std::sqrt(15.0);
  const double c[3] = {0.5 - r15 / 10.0, 0.5, 0.5 + r15 / 10.0};
  const auto B = [&](double s) {
    Mat2 m;
    m(0, 0) = S(0.0);
    m(0, 1) = b01;
    m(1, 0) = k * (1.0 + gm_variation * std::cos(s));
    m(1, 1) = b11;
    return m;
  };
  const auto commutator = [](const Mat2& x, const Mat2& y) -> Mat2 { return x * y - y * x; };
  Mat2 Phi = Mat2::Identity();
  for (int j = 0; j < steps; ++j) {
    const double s0 = j * h;
    const Mat2 A1 = B(s0 + c[0] * h), A2 = B(s0 + c[1] * h), A3 = B(s0 + c[2] * h);
    const Mat2 a1 = h * A2;
    const Mat2 a2 = (r15 * h / 3.0) * (A3 - A1);
    const Mat2 a3 = (10.0 * h / 3.0) * (A3 - 2.0 * A2 + A1);
    const Mat2 C1 = commutator(a1, a2);
    const Mat2 C2 = (-1.0 / 60.0) * commutator(a1, 2.0 * a3 + C1);
    const Mat2 Omega = a1 + a3 / 12.0 + commutator(-20.0 * a1 - a3 + C1, a2 + C2) / 240.0;
    Phi = exp2x2(Omega) * Phi;
  }
  return Phi;
}

/// The upright state at one (nu, M).
struct UprightStability {
  std::complex<double> multipliers[2];  // over one encounter period, |mu_0| >= |mu_1|
  double trace = 0.0;                   // tr Phi
  double determinant = 0.0;             // det Phi = exp(-2 alpha T_e)
  double growth_rate = 0.0;             // ln|mu_0| / T_e [1/s]: > 0 unstable
  bool unstable = false;                // |tr Phi| > 1 + det Phi
};

UprightStability upright_stability(double tuning, double gm_variation, double omega, double alpha,
                                   const MonodromySettings& settings = {});

/// g_n(nu, M) (header) and, if `gradient` is given, its exact derivatives (d/dnu, d/dM) at a
/// fixed number of steps.
double tongue_function(int tongue, double tuning, double gm_variation, double omega, double alpha,
                       int steps, double* gradient = nullptr);

}  // namespace analyses
