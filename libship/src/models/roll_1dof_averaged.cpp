#include "ship/models/roll_1dof_averaged.hpp"

#include <algorithm>
#include <unsupported/Eigen/Polynomials>

namespace ship {

// The averages behind Roll1DofAveraged (phi = a cos th + b sin th, th = w t, r^2 = a^2 + b^2;
// <.> over th in [0, 2 pi]):
//   <phi sin> = b/2, <phi cos> = a/2, <phi' sin> = -w a/2, <phi' cos> = w b/2,
//   <cos 2th phi sin> = -b/4, <cos 2th phi cos> = a/4,
//   <phi^3 sin> = 3 r^2 b / 8, <phi^3 cos> = 3 r^2 a / 8,
//   <sin 2th sin> = <sin 2th cos> = 0 (the excitation drops out),
//   <phi'|phi'| sin> = -(4/(3 pi)) w^2 A a, <phi'|phi'| cos> = +(4/(3 pi)) w^2 A b: with
//   phi' = -A w sin(psi), psi = th - eps, <sin psi |sin psi| sin(psi + eps)> = <|sin|^3> cos eps
//   and <sin psi |sin psi| cos(psi + eps)> = -<|sin|^3> sin eps, <|sin|^3> = 4 / (3 pi).
// Inserting them in a' = -<G sin>/w, b' = <G cos>/w gives the header's equations.

Roll1DofSlowForm::Roll1DofSlowForm(const RollCoefficients& coefficients)
    : parameters_(roll_parameters(coefficients)) {}

Roll1DofAveraged::Roll1DofAveraged(const RollCoefficients& coefficients)
    : parameters_(roll_parameters(coefficients)) {}

std::array<std::complex<double>, 2> Roll1DofAveraged::upright_eigenvalues(const cont::Vec& p) {
  const double omega = p[Roll1Dof::kNaturalFrequency];
  const double w = p[Roll1Dof::kTuning] * omega;
  const double delta0 = 0.5 * w - omega * omega / (2.0 * w);
  const double m = omega * omega * p[Roll1Dof::kGmVariation] / (4.0 * w);
  const std::complex<double> root = std::sqrt(std::complex<double>(m * m - delta0 * delta0, 0.0));
  const double alpha = p[Roll1Dof::kDamping];
  return {-alpha + root, -alpha - root};
}

std::vector<AveragedSteadyState> Roll1DofAveraged::steady_states(const cont::Vec& p) const {
  const double omega = p[Roll1Dof::kNaturalFrequency];
  const double w = p[Roll1Dof::kTuning] * omega;
  const double delta0 = 0.5 * w - omega * omega / (2.0 * w);
  const double m = omega * omega * p[Roll1Dof::kGmVariation] / (4.0 * w);
  const double k = 3.0 * omega * omega * p[Roll1Dof::kGzCubic] / (8.0 * w);
  const double q = 4.0 * p[Roll1Dof::kQuadraticDamping] * w / (3.0 * kPi);
  const double alpha = p[Roll1Dof::kDamping];
  std::vector<AveragedSteadyState> states;
  if (!(m > 0.0)) return states;

  // F(A) = k^2 A^4 + (q^2 - 2 Delta_0 k) A^2 + 2 alpha q A + Delta_0^2 + alpha^2 - m^2.
  Eigen::VectorXd coeff(5);
  coeff << delta0 * delta0 + alpha * alpha - m * m, 2.0 * alpha * q, q * q - 2.0 * delta0 * k, 0.0,
      k * k;
  int degree = 4;
  while (degree > 0 && coeff[degree] == 0.0) --degree;
  if (degree == 0) return states;  // beta = c2 = 0: no isolated steady state
  std::vector<double> roots;
  if (degree == 1) {
    roots.push_back(-coeff[0] / coeff[1]);
  } else {
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coeff.head(degree + 1));
    for (const auto& z : solver.roots())
      if (std::abs(z.imag()) <= 1e-7 * (1.0 + std::abs(z.real()))) roots.push_back(z.real());
  }
  const auto F = [&](double A) {
    return ((coeff[4] * A + coeff[3]) * A + coeff[2]) * A * A + coeff[1] * A + coeff[0];
  };
  const auto dF = [&](double A) {
    return ((4.0 * coeff[4] * A + 3.0 * coeff[3]) * A + 2.0 * coeff[2]) * A + coeff[1];
  };
  std::sort(roots.begin(), roots.end());
  double previous = -1.0;
  cont::Mat J;
  for (double A : roots) {
    // Newton polish (the companion-matrix roots carry ~1e-12 relative error; a double root at a
    // fold has dF = 0 and is kept as found).
    for (int it = 0; it < 4; ++it) {
      const double d = dF(A);
      if (d == 0.0) break;
      const double step = F(A) / d;
      if (!std::isfinite(step) || std::abs(step) > 1e-6 * (1.0 + std::abs(A))) break;
      A -= step;
    }
    if (!(A > 0.0) || A - previous <= 1e-12 * (1.0 + A)) continue;
    previous = A;
    const double delta = delta0 - k * A * A;
    const double alpha_a = alpha + q * A;
    const double eps = 0.5 * std::atan2(-alpha_a / m, delta / m);
    AveragedSteadyState s;
    s.amplitude = A;
    s.phase = eps;
    s.a = A * std::cos(eps);
    s.b = A * std::sin(eps);
    cont::Vec x(2);
    x << s.a, s.b;
    jacobian(0.0, x, p, J, nullptr);
    const Eigen::EigenSolver<cont::Mat> es(J, false);
    s.eigenvalues = {es.eigenvalues()[0], es.eigenvalues()[1]};
    if (s.eigenvalues[0].real() < s.eigenvalues[1].real())
      std::swap(s.eigenvalues[0], s.eigenvalues[1]);
    states.push_back(s);
  }
  return states;
}

}  // namespace ship
