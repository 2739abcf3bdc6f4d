#include "analyses/surf_riding/melnikov.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "analyses/surf_riding/wave_checks.hpp"
#include "cont/core/errors.hpp"
#include "ship/forces/froude_krylov_surge.hpp"

namespace analyses {

namespace {

using cont::kNaN;

// The positive root of a n^2 + b n + c0 = 0 when a > 0 and c0 < 0 (then it is unique: the
// product of the roots is c0/a < 0), written without cancellation; NaN otherwise.
double unique_positive_root(double a, double b, double c0) {
  if (!(a > 0.0) || !(c0 < 0.0)) return kNaN;
  const double root = std::sqrt(b * b - 4.0 * a * c0);
  return b <= 0.0 ? (root - b) / (2.0 * a) : -2.0 * c0 / (b + root);
}

// tau0 n^2 + tau1 E[u] n + tau2 E[u^2] - E[R] = 0 with the exact orbit means
// E[u] = c - 2A M_1 = c - 4A/pi and E[u^2] = c^2 - 4cA M_1 + 4A^2 M_2 = c^2 - 8cA/pi + 2A^2.
double melnikov_root(const ship::ThrustPolynomial& t, double c, double a, double mean_resistance) {
  const double mean_u = c - 4.0 * a / ship::kPi;
  const double mean_u2 = c * c - 8.0 * c * a / ship::kPi + 2.0 * a * a;
  return unique_positive_root(t.tau0, t.tau1 * mean_u, t.tau2 * mean_u2 - mean_resistance);
}

// b_j = t_j (-2)^j M_j, so that E[R](A) = sum_j b_j A^j for the celerity of the Taylor
// coefficients t_j (taylor_coefficients(c)): in place.
void orbit_mean_coefficients(std::span<double> taylor) {
  double scale = 1.0;
  for (std::size_t j = 0; j < taylor.size(); ++j, scale *= -2.0)
    taylor[j] *= scale * half_angle_cosine_moment(static_cast<int>(j));
}

double horner(std::span<const double> b, double a) {
  double s = 0.0;
  for (std::size_t j = b.size(); j-- > 0;) s = s * a + b[j];
  return s;
}

// n_cr, u_cr, Fn_cr of one case into `out` (NaN if the threshold does not exist).
bool solve_case(const SurgeForceBalance& balance, double c, double mean_resistance,
                MelnikovThreshold& out) {
  out.n_cr = melnikov_root(balance.thrust, c, out.orbit_amplitude, mean_resistance);
  out.u_cr = std::isnan(out.n_cr) ? kNaN : balance.calm_water_speed(out.n_cr);
  out.fn_cr = balance.froude_number(out.u_cr);
  return !std::isnan(out.fn_cr);
}

}  // namespace

double half_angle_cosine_moment(int j) {
  if (j < 0) return kNaN;
  double m = (j % 2 == 0) ? 1.0 : 2.0 / ship::kPi;
  for (int i = (j % 2 == 0) ? 2 : 3; i <= j; i += 2) m *= static_cast<double>(i - 1) / i;
  return m;
}

double heteroclinic_amplitude(double surge_force_amplitude, double virtual_mass,
                              double wave_number) {
  return std::sqrt(surge_force_amplitude / (virtual_mass * wave_number));
}

double orbit_mean_resistance(const ship::Resistance& resistance, double celerity,
                             double amplitude) {
  std::vector<double> b(resistance.coefficients().size());
  taylor_coefficients(resistance, celerity, b);
  orbit_mean_coefficients(b);
  return horner(b, amplitude);
}

double melnikov_propeller_rate(const SurgeForceBalance& balance, double celerity,
                               double amplitude) {
  return melnikov_root(balance.thrust, celerity, amplitude,
                       orbit_mean_resistance(balance.resistance, celerity, amplitude));
}

MelnikovThreshold melnikov_surf_riding_threshold(const ship::Ship& ship,
                                                 const ship::RegularWave& wave) {
  const SurgeForceBalance balance = surge_force_balance(ship);
  check_wave(wave.length / balance.length, wave.steepness(), "wave");
  MelnikovThreshold out;
  out.lambda_over_l = wave.length / balance.length;
  out.steepness = wave.steepness();
  out.celerity = wave.celerity();
  out.surge_force_amplitude = ship::surge_force_amplitude(ship, wave);
  out.orbit_amplitude =
      heteroclinic_amplitude(out.surge_force_amplitude, balance.virtual_mass, wave.wave_number());
  const double mean_r =
      orbit_mean_resistance(balance.resistance, out.celerity, out.orbit_amplitude);
  if (!solve_case(balance, out.celerity, mean_r, out)) {
    std::ostringstream what;
    what.precision(6);
    what << "lambda/L = " << out.lambda_over_l << ", H/lambda = " << out.steepness;
    if (std::isnan(out.n_cr))
      what << ": the Melnikov quadratic in n has no positive root (orbit mean resistance " << mean_r
           << " N, orbit amplitude A = " << out.orbit_amplitude << " m/s)";
    else
      what << ": no calm-water speed in (0, 1000] m/s at n_cr = " << out.n_cr << " 1/s";
    throw cont::NumericalError("Melnikov surf-riding threshold", what.str());
  }
  return out;
}

MelnikovGrid melnikov_surf_riding_grid(const ship::Ship& ship,
                                       std::span<const double> lambda_over_l,
                                       std::span<const double> steepness) {
  const SurgeForceBalance balance = surge_force_balance(ship);
  for (double r : lambda_over_l)
    for (double s : steepness) check_wave(r, s, "wave");

  MelnikovGrid grid;
  grid.lambda_over_l.assign(lambda_over_l.begin(), lambda_over_l.end());
  grid.steepness.assign(steepness.begin(), steepness.end());
  grid.cases.resize(lambda_over_l.size() * steepness.size());
  if (grid.cases.empty()) return grid;

  std::vector<double> mean_coefficients(balance.resistance.coefficients().size());
  for (std::size_t i = 0; i < lambda_over_l.size(); ++i) {
    // Per wavelength: c, k, f/H (f is linear in H: f = rho g k (H/2) |sum S e^{-kd/2} e^{ikx} dx|)
    // and the coefficients of E[R] as a polynomial in A.
    const double lambda = lambda_over_l[i] * balance.length;
    const ship::RegularWave reference{lambda, steepness.front() * lambda};
    const double c = reference.celerity(), k = reference.wave_number();
    const double force_per_height = ship::surge_force_amplitude(ship, reference) / reference.height;
    taylor_coefficients(balance.resistance, c, mean_coefficients);
    orbit_mean_coefficients(mean_coefficients);

    for (std::size_t j = 0; j < steepness.size(); ++j) {
      MelnikovThreshold& out = grid.cases[i * steepness.size() + j];
      out.lambda_over_l = lambda_over_l[i];
      out.steepness = steepness[j];
      out.celerity = c;
      out.surge_force_amplitude = force_per_height * steepness[j] * lambda;
      out.orbit_amplitude =
          heteroclinic_amplitude(out.surge_force_amplitude, balance.virtual_mass, k);
      if (!solve_case(balance, c, horner(mean_coefficients, out.orbit_amplitude), out))
        ++grid.failures;
    }
  }
  return grid;
}

}  // namespace analyses
