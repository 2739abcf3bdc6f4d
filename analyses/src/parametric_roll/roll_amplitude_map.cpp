#include "analyses/parametric_roll/roll_amplitude_map.hpp"

#include <cmath>
#include <limits>

#include "analyses/parametric_roll/mathieu_monodromy.hpp"
#include "cont/core/errors.hpp"
#include "ship/models/roll_1dof.hpp"
#include "ship/models/roll_1dof_averaged.hpp"
#include "ship/waves/regular_wave.hpp"

namespace analyses {

double grim_effective_wave_ratio(double lambda_over_l, double heading) {
  constexpr double pi = ship::kPi;
  const double a = pi * std::cos(heading) / lambda_over_l;
  const double d = pi * pi - a * a;
  // Removable singularity at |a| = pi (lambda = L cos chi): with e = |a| - pi,
  // sin a / (pi^2 - a^2) = sin(e) / (e (2 pi + e)), and sin(e)/e -> 1.
  if (std::abs(std::abs(a) - pi) < 1e-4) {
    const double e = std::abs(a) - pi;
    const double sinc = e == 0.0 ? 1.0 : std::sin(e) / e;
    return std::abs(2.0 * std::abs(a) * sinc / (2.0 * pi + e));
  }
  return std::abs(2.0 * a * std::sin(a) / d);
}

RollAmplitudeMap roll_amplitude_map(const ship::Ship& ship, const ship::RollCoefficients& c,
                                    double lambda_over_l, const std::vector<double>& froude_number,
                                    const std::vector<double>& heading) {
  const double g0 = grim_effective_wave_ratio(lambda_over_l, 0.0);
  if (!(g0 > 1e-3))
    throw cont::InputError("--lambda-over-l", std::to_string(lambda_over_l),
                           "the effective wave of a following sea vanishes at this wavelength "
                           "(lambda = L/2, L/3, ...): the GM variation cannot be referred to it");
  RollAmplitudeMap map;
  map.froude_number = froude_number;
  map.heading = heading;
  map.lambda_over_l = lambda_over_l;
  map.gm_variation_reference = c.gm_variation;
  const auto wave = ship::RegularWave::from_ratios(ship.length(), lambda_over_l, 0.0);
  const double sqrt_gl = std::sqrt(ship::kGravity * ship.length());
  const ship::Roll1DofAveraged averaged(c);
  cont::Vec p = averaged.parameters().defaults();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double omega = c.natural_frequency;
  for (double fn : froude_number)
    for (double chi : heading) {
      const double we = wave.encounter_frequency(fn * sqrt_gl, chi);
      const double nu = std::abs(we) / (2.0 * omega);
      const double M = c.gm_variation * grim_effective_wave_ratio(lambda_over_l, chi) / g0;
      map.encounter_frequency.push_back(we);
      map.tuning.push_back(nu);
      map.gm_variation.push_back(M);
      if (!(nu > 1e-6)) {  // the wave rides with the ship: no parametric resonance
        map.amplitude.push_back(nan);
        map.regime.push_back(nan);
        map.upright_unstable_averaged.push_back(nan);
        map.upright_unstable_exact.push_back(nan);
        continue;
      }
      p[ship::Roll1Dof::kTuning] = nu;
      p[ship::Roll1Dof::kGmVariation] = M;
      const auto ev = ship::Roll1DofAveraged::upright_eigenvalues(p);
      const bool upright_unstable = ev[0].real() > 0.0;
      double amplitude = 0.0;
      for (const auto& s : averaged.steady_states(p))
        if (s.stable()) amplitude = std::max(amplitude, s.amplitude);
      double regime = 0.0;
      if (upright_unstable)
        regime = amplitude > 0.0 ? 1.0 : 3.0;
      else if (amplitude > 0.0)
        regime = 2.0;
      map.amplitude.push_back(regime == 3.0 ? nan : amplitude);
      map.regime.push_back(regime);
      map.upright_unstable_averaged.push_back(upright_unstable ? 1.0 : 0.0);
      map.upright_unstable_exact.push_back(
          upright_stability(nu, M, omega, c.damping).unstable ? 1.0 : 0.0);
    }
  return map;
}

}  // namespace analyses
