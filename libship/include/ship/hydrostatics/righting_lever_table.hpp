#pragma once
// Precomputed righting levers for models that evaluate GZ millions of times: GZ(phi) in calm
// water and GZ(phi; xi_G/lambda) on a regular wave, as periodic cubic B-spline interpolants
// (math/periodic_spline.hpp; C2, exact AutoDiff derivatives). The heel is periodic with 2 pi,
// the position on the wave with one wavelength.
//
// Templated evaluation: operator()<S> for S = double or Eigen::AutoDiffScalar.
// Grids are uniform: heel phi_i = -pi + 2 pi i / n (n even, so phi = 0 and pi are nodes),
// position xi_j / lambda = j / m (0: G in a trough). For a heading with sin(chi) = 0 (following
// or head sea) GZ(-phi) = -GZ(phi) and only phi in [0, pi] is computed.

#include <Eigen/Dense>
#include <vector>

#include "ship/hydrostatics/righting_lever.hpp"
#include "ship/math/periodic_spline.hpp"

namespace ship {

class CalmWaterRightingLever {
 public:
  CalmWaterRightingLever() = default;
  /// `heels` even, >= 8 grid angles over a full turn.
  CalmWaterRightingLever(const HullIntegrator& hull, const Loading& g, int heels,
                         const Attitude& upright_guess, const EquilibriumOptions& options = {});

  template <class S>
  S operator()(const S& heel) const {
    return spline_(heel);
  }
  double slope(double heel) const { return spline_.derivative(heel); }
  const std::vector<double>& heels() const { return heels_; }
  const std::vector<double>& values() const { return gz_; }

 private:
  std::vector<double> heels_, gz_;
  PeriodicCubicSpline spline_;
};

class WaveRightingLeverTable {
 public:
  WaveRightingLeverTable() = default;
  /// GZ on the wave with heading chi [rad] on a `heels` x `positions` grid (even heels >= 8,
  /// positions >= 4).
  WaveRightingLeverTable(const HullIntegrator& hull, const Loading& g, const RegularWave& wave,
                         double heading, int heels, int positions, const Attitude& upright_guess,
                         const EquilibriumOptions& options = {});

  template <class S>
  S operator()(const S& heel, const S& xi_over_lambda) const {
    return spline_(heel, xi_over_lambda);
  }
  const std::vector<double>& heels() const { return heels_; }
  const std::vector<double>& positions() const { return positions_; }  // xi_G / lambda
  const Eigen::MatrixXd& values() const { return gz_; }                // (heel, position)

 private:
  std::vector<double> heels_, positions_;
  Eigen::MatrixXd gz_;
  PeriodicBicubicSpline spline_;
};

/// The uniform heel grid -pi + 2 pi i / n.
std::vector<double> periodic_heel_grid(int n);

}  // namespace ship
