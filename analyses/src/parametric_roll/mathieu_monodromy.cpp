#include "analyses/parametric_roll/mathieu_monodromy.hpp"

#include <algorithm>

namespace analyses {

namespace {
using cont::kPi;
}

int MonodromySettings::steps(double tuning, double gm_variation) const {
  const double phase = std::sqrt(1.0 + std::abs(gm_variation)) * kPi / tuning;
  return std::max(min_steps, static_cast<int>(std::ceil(steps_per_radian * phase)));
}

namespace detail {

void exponential_kernels(double d, double& C, double& D, double& dC, double& dD) {
  if (std::abs(d) <= 1e-3) {
    // Taylor series, truncation error < 1e-16 relative for |d| <= 1e-3.
    C = 1.0 + d * (1.0 / 2 + d * (1.0 / 24 + d * (1.0 / 720 + d / 40320)));
    D = 1.0 + d * (1.0 / 6 + d * (1.0 / 120 + d * (1.0 / 5040 + d / 362880)));
    dD = 1.0 / 6 + d * (1.0 / 60 + d * (1.0 / 1680 + d / 90720));
  } else if (d > 0.0) {
    const double r = std::sqrt(d);
    C = std::cosh(r);
    D = std::sinh(r) / r;
    dD = (C - D) / (2.0 * d);
  } else {
    const double r = std::sqrt(-d);
    C = std::cos(r);
    D = std::sin(r) / r;
    dD = (C - D) / (2.0 * d);
  }
  dC = 0.5 * D;
}

}  // namespace detail

UprightStability upright_stability(double tuning, double gm_variation, double omega, double alpha,
                                   const MonodromySettings& settings) {
  const Eigen::Matrix2d Phi =
      mathieu_monodromy(tuning, gm_variation, omega, alpha, settings.steps(tuning, gm_variation));
  UprightStability s;
  s.trace = Phi.trace();
  const double period = kPi / (tuning * omega);
  s.determinant = std::exp(-2.0 * alpha * period);  // Liouville; Phi.determinant() agrees
  // Multipliers: roots of mu^2 - tr mu + det = 0.
  const double half = 0.5 * s.trace;
  const double disc = half * half - s.determinant;
  if (disc >= 0.0) {
    const double r = std::sqrt(disc);
    // The larger root without cancellation; the smaller from det / larger.
    const double big = half >= 0.0 ? half + r : half - r;
    s.multipliers[0] = big;
    s.multipliers[1] = big != 0.0 ? s.determinant / big : 0.0;
  } else {
    s.multipliers[0] = {half, std::sqrt(-disc)};
    s.multipliers[1] = {half, -std::sqrt(-disc)};
  }
  s.growth_rate = std::log(std::abs(s.multipliers[0])) / period;
  s.unstable = std::abs(s.trace) > 1.0 + s.determinant;
  return s;
}

double tongue_function(int tongue, double tuning, double gm_variation, double omega, double alpha,
                       int steps, double* gradient) {
  const double sigma = tongue % 2 == 0 ? 1.0 : -1.0;
  if (!gradient) {
    const Eigen::Matrix2d Phi = mathieu_monodromy(tuning, gm_variation, omega, alpha, steps);
    return sigma * Phi.trace() - 1.0 - std::exp(-2.0 * alpha * kPi / (tuning * omega));
  }
  using Scalar = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const Scalar nu(tuning, 2, 0), M(gm_variation, 2, 1);
  const Eigen::Matrix<Scalar, 2, 2> Phi = mathieu_monodromy(nu, M, omega, alpha, steps);
  using std::exp;
  const Scalar g = sigma * (Phi(0, 0) + Phi(1, 1)) - 1.0 - exp(-2.0 * alpha * kPi / (nu * omega));
  gradient[0] = g.derivatives()[0];
  gradient[1] = g.derivatives()[1];
  return g.value();
}

}  // namespace analyses
