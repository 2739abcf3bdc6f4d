#include "ship/hydrostatics/righting_lever_table.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cont/core/errors.hpp"

#include "ship/waves/regular_wave.hpp"

namespace ship {

std::vector<double> periodic_heel_grid(int n) {
  if (n < 8 || n % 2) throw std::invalid_argument("heel grid: need an even number >= 8");
  std::vector<double> h(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) h[static_cast<std::size_t>(i)] = -kPi + 2.0 * kPi * i / n;
  return h;
}

namespace {
// GZ at the grid heels; with `symmetric`, only phi in [0, pi] solved and mirrored.
std::vector<double> gz_on_grid(const HullIntegrator& hull, const Loading& g, const WaterSurface& s,
                               const std::vector<double>& heels, bool symmetric,
                               const Attitude& guess, const EquilibriumOptions& options) {
  const int n = static_cast<int>(heels.size());
  std::vector<double> asked;
  for (int i = 0; i < n; ++i) {
    double phi = heels[static_cast<std::size_t>(i)];
    if (i == 0 && symmetric) phi = kPi;  // -pi == pi, solved on the positive side
    if (!symmetric || phi >= 0.0) asked.push_back(phi);
  }
  const auto points = righting_lever_curve(hull, g, s, asked, guess, options);
  std::vector<double> gz(static_cast<std::size_t>(n));
  std::size_t next = 0;
  for (int i = 0; i < n; ++i) {
    const double phi = heels[static_cast<std::size_t>(i)];
    if (!symmetric || phi >= 0.0 || i == 0) {
      gz[static_cast<std::size_t>(i)] = points[next++].gz;
    }
  }
  if (symmetric) {
    // GZ(-phi) = -GZ(phi): node i (phi < 0, i > 0) mirrors node n - i.
    for (int i = 1; i < n / 2; ++i)
      gz[static_cast<std::size_t>(i)] = -gz[static_cast<std::size_t>(n - i)];
    gz[0] = 0.0;  // GZ(pi) = -GZ(-pi) = -GZ(pi): zero by symmetry
  }
  return gz;
}
}  // namespace

CalmWaterRightingLever::CalmWaterRightingLever(const HullIntegrator& hull, const Loading& g,
                                               int heels, const Attitude& upright_guess,
                                               const EquilibriumOptions& options)
    : heels_(periodic_heel_grid(heels)) {
  gz_ = gz_on_grid(hull, g, WaterSurface(), heels_, true, upright_guess, options);
  spline_ = PeriodicCubicSpline(-kPi, 2.0 * kPi, gz_);
}

WaveRightingLeverTable::WaveRightingLeverTable(const HullIntegrator& hull, const Loading& g,
                                               const RegularWave& wave, double heading, int heels,
                                               int positions, const Attitude& upright_guess,
                                               const EquilibriumOptions& options)
    : heels_(periodic_heel_grid(heels)) {
  if (positions < 4) throw std::invalid_argument("wave GZ table: need >= 4 positions");
  const bool symmetric = std::abs(std::sin(heading)) < 1e-12;
  gz_.resize(heels, positions);
  Attitude guess = upright_guess;
  for (int j = 0; j < positions; ++j) {
    const double p = static_cast<double>(j) / positions;
    positions_.push_back(p);
    const WaterSurface s(wave, p * wave.length, heading);
    std::vector<double> gz;
    try {
      gz = gz_on_grid(hull, g, s, heels_, symmetric, guess, options);
    } catch (const cont::NumericalError& e) {
      std::ostringstream where;
      where.precision(4);
      where << "GZ on the wave (H " << wave.height << " m, lambda " << wave.length
            << " m) with G at xi_G/lambda " << p << ", heading " << heading * 180.0 / kPi
            << " deg: " << e.tried();
      throw cont::NumericalError(e.algorithm(), where.str());
    }
    for (int i = 0; i < heels; ++i) gz_(i, j) = gz[static_cast<std::size_t>(i)];
  }
  spline_ = PeriodicBicubicSpline(-kPi, 2.0 * kPi, 0.0, 1.0, gz_);
}

}  // namespace ship
