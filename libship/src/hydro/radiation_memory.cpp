#include "ship/hydro/radiation_memory.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "ship/math/constants.hpp"

namespace ship {

namespace {

using cd = std::complex<double>;

// Polynomial sum_j c_j s^j at s.
cd polyval(const Eigen::VectorXd& c, cd s) {
  cd v = 0.0;
  for (int j = static_cast<int>(c.size()) - 1; j >= 0; --j) v = v * s + c[j];
  return v;
}

struct Rational {
  Eigen::VectorXd p;  // P(s) = sum_{j=1}^{n-1} p_j s^j (p_0 = 0)
  Eigen::VectorXd q;  // Q(s) = s^n + sum_{j<n} q_j s^j (q has n + 1 entries, q_n = 1)
  cd operator()(cd s) const { return polyval(p, s) / polyval(q, s); }
};

// Weighted linear least squares for P (and Q unless fixed): residual w_k (P(s_k) - K_k Q(s_k)),
// real and imaginary parts stacked.
Rational solve_levy(const std::vector<cd>& s, const std::vector<cd>& K,
                    const std::vector<double>& w, int n, const Eigen::VectorXd* fixed_q) {
  const int np = n - 1;            // p_1..p_{n-1}
  const int nq = fixed_q ? 0 : n;  // q_0..q_{n-1}
  const int m = static_cast<int>(s.size());
  Eigen::MatrixXd M(2 * m, np + nq);
  Eigen::VectorXd rhs(2 * m);
  for (int k = 0; k < m; ++k) {
    cd sj = s[k];  // s^1
    for (int j = 0; j < np; ++j, sj *= s[k]) {
      M(2 * k, j) = w[k] * sj.real();
      M(2 * k + 1, j) = w[k] * sj.imag();
    }
    cd sq = 1.0;
    for (int j = 0; j < nq; ++j, sq *= s[k]) {
      const cd t = -K[k] * sq;
      M(2 * k, np + j) = w[k] * t.real();
      M(2 * k + 1, np + j) = w[k] * t.imag();
    }
    // Known part: K Q with the monic (or fixed) Q.
    cd known;
    if (fixed_q)
      known = K[k] * polyval(*fixed_q, s[k]);
    else
      known = K[k] * std::pow(s[k], n);
    rhs[2 * k] = w[k] * known.real();
    rhs[2 * k + 1] = w[k] * known.imag();
  }
  // Column scaling: the powers of s span many orders of magnitude.
  Eigen::VectorXd scale = M.colwise().norm().transpose();
  for (int j = 0; j < scale.size(); ++j)
    if (scale[j] > 0) M.col(j) /= scale[j];
  const Eigen::VectorXd x = M.colPivHouseholderQr().solve(rhs).cwiseQuotient(scale);
  Rational r;
  r.p = Eigen::VectorXd::Zero(n);
  r.p.segment(1, np) = x.head(np);
  if (fixed_q) {
    r.q = *fixed_q;
  } else {
    r.q = Eigen::VectorXd::Zero(n + 1);
    r.q.head(n) = x.segment(np, n);
    r.q[n] = 1.0;
  }
  return r;
}

// Q with its roots reflected into the left half-plane (Re -> -|Re|), monic.
Eigen::VectorXd stabilised(const Eigen::VectorXd& q) {
  const int n = static_cast<int>(q.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) companion(0, j) = -q[n - 1 - j];
  for (int j = 1; j < n; ++j) companion(j, j - 1) = 1.0;
  const Eigen::VectorXcd roots = companion.eigenvalues();
  Eigen::VectorXcd poly = Eigen::VectorXcd::Zero(n + 1);
  poly[0] = 1.0;  // coefficients in increasing powers, built by multiplying (s - r)
  int degree = 0;
  for (int i = 0; i < n; ++i) {
    cd r = roots[i];
    if (r.real() >= 0.0)
      r = cd(-std::max(std::abs(r.real()), 1e-12 * std::abs(r) + 1e-300), r.imag());
    Eigen::VectorXcd next = Eigen::VectorXcd::Zero(n + 1);
    for (int j = 0; j <= degree; ++j) {
      next[j + 1] += poly[j];
      next[j] -= r * poly[j];
    }
    poly = next;
    ++degree;
  }
  return poly.real();
}

double fit_error(const Rational& r, const std::vector<cd>& s, const std::vector<cd>& K) {
  double worst = 0.0, size = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    worst = std::max(worst, std::abs(r(s[k]) - K[k]));
    size = std::max(size, std::abs(K[k]));
  }
  return worst / size;
}

}  // namespace

std::vector<double> retardation_function(const std::vector<double>& omega,
                                         const std::vector<double>& damping,
                                         const std::vector<double>& t) {
  if (omega.size() != damping.size() || omega.empty())
    throw std::invalid_argument("retardation_function: omega and damping differ in size");
  std::vector<double> w = omega, b = damping;
  if (w.front() > 0.0) {
    w.insert(w.begin(), 0.0);
    b.insert(b.begin(), 0.0);
  }
  std::vector<double> K;
  for (double tt : t) {
    double sum = 0.0;
    for (std::size_t k = 1; k < w.size(); ++k)
      sum += 0.5 * (b[k] * std::cos(w[k] * tt) + b[k - 1] * std::cos(w[k - 1] * tt)) *
             (w[k] - w[k - 1]);
    K.push_back(2.0 / kPi * sum);
  }
  return K;
}

cd RadiationMemory::transfer(double omega) const {
  const int n = order();
  const Eigen::MatrixXcd M = cd(0.0, omega) * Eigen::MatrixXcd::Identity(n, n) - A.cast<cd>();
  return (C.cast<cd>() * M.partialPivLu().solve(B.cast<cd>()))(0, 0);
}

double RadiationMemory::kernel(double t) const {
  const Eigen::MatrixXd E = (A * t).exp();
  return (C * E * B)(0, 0);
}

bool RadiationMemory::stable() const {
  const Eigen::VectorXcd ev = A.eigenvalues();
  for (int i = 0; i < ev.size(); ++i)
    if (!(ev[i].real() < 0.0)) return false;
  return true;
}

RadiationMemory fit_radiation_memory(const std::vector<double>& omega,
                                     const std::vector<double>& added_mass,
                                     const std::vector<double>& damping, double added_mass_infinity,
                                     double target_error, int max_order, bool require_passive) {
  const std::size_t m = omega.size();
  if (added_mass.size() != m || damping.size() != m)
    throw std::invalid_argument("fit_radiation_memory: samples of different sizes");
  if (max_order < 2 || m < static_cast<std::size_t>(2 * max_order + 1))
    throw std::invalid_argument("fit_radiation_memory: too few samples for the order");
  // The fit is made in s' = s / w0, w0 the largest frequency, for conditioning (the powers of
  // s span many decades otherwise), and scaled back at the end.
  double w0 = 0.0;
  for (double w : omega) w0 = std::max(w0, w);
  std::vector<cd> s, K;
  for (std::size_t k = 0; k < m; ++k) {
    if (!(omega[k] > 0.0)) throw std::invalid_argument("fit_radiation_memory: omega <= 0");
    s.emplace_back(0.0, omega[k] / w0);
    K.emplace_back(damping[k], omega[k] * (added_mass[k] - added_mass_infinity));
  }
  // Passivity, Re K^(i w) >= 0 (the radiation force only takes energy out), checked on a
  // dense grid up to 4 w_max (in s' units, up to 4) with 1e-3 of the largest sample as slack.
  double k_size = 0.0;
  for (const cd& k : K) k_size = std::max(k_size, std::abs(k));
  const auto passive = [&](const Rational& r) {
    for (int j = 1; j <= 2000; ++j)
      if (r(cd(0.0, 4.0 * j / 2000.0)).real() < -1e-3 * k_size) return false;
    return true;
  };
  Rational best;
  bool best_passive = false;
  double best_error = std::numeric_limits<double>::infinity();
  for (int n = 2; n <= max_order; ++n) {
    std::vector<double> w(m, 1.0);
    Rational r;
    for (int iteration = 0; iteration < 8; ++iteration) {  // Sanathanan-Koerner
      r = solve_levy(s, K, w, n, nullptr);
      for (std::size_t k = 0; k < m; ++k)
        w[k] = 1.0 / std::max(std::abs(polyval(r.q, s[k])), 1e-300);
    }
    const Eigen::VectorXd q = stabilised(r.q);
    std::vector<double> w_fixed(m);
    for (std::size_t k = 0; k < m; ++k) w_fixed[k] = 1.0 / std::abs(polyval(q, s[k]));
    r = solve_levy(s, K, w_fixed, n, &q);
    const double e = fit_error(r, s, K);
    const bool p = passive(r);
    // The best so far: passive before non-passive (if required), then the smaller error.
    const bool rank = require_passive ? p : false,
               best_rank = require_passive ? best_passive : false;
    if ((rank && !best_rank) || (rank == best_rank && e < best_error)) {
      best_error = e;
      best = r;
      best_passive = p;
    }
    if (e <= target_error && (p || !require_passive)) break;
  }
  // Back to s: P(s/w0)/Q(s/w0) = (w0^n P(s/w0)) / (w0^n Q(s/w0)), monic again.
  const int n = static_cast<int>(best.q.size()) - 1;
  for (int j = 0; j <= n; ++j) {
    best.q[j] *= std::pow(w0, n - j);
    if (j < n) best.p[j] *= std::pow(w0, n - j);
  }
  // Controllable canonical form of P(s)/Q(s), Q monic of degree n.
  RadiationMemory out;
  out.A = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n - 1; ++j) out.A(j, j + 1) = 1.0;
  for (int j = 0; j < n; ++j) out.A(n - 1, j) = -best.q[j];
  out.B = Eigen::VectorXd::Zero(n);
  out.B[n - 1] = 1.0;
  out.C = Eigen::RowVectorXd::Zero(n);
  for (int j = 0; j < n; ++j) out.C[j] = best.p[j];
  out.fit_error = best_error;
  out.passive = best_passive;
  return out;
}

}  // namespace ship
