#pragma once
// The change of the righting lever on a regular wave, Delta GZ(phi, xi_G/lambda, chi) =
// GZ on the wave - GZ in calm water, for the heading chi as a third variable: the restoring of a
// model that runs through headings (ship::FourDof with Restoring::OnTheWave). Bow and stern
// flare make the waterplane narrower with a crest amidships and wider with a trough, so GZ falls
// on a crest and rises in a trough (seed 002 sec. 4; Kerwin 1955).
//
// Each node is the quasi-static GZ of righting_lever.hpp: free sinkage and trim at constant
// displacement with the wave frozen at G's position xi_G (0: trough at G) and heading chi (+ to
// starboard, chi = 0 following sea; hydrostatics/water_surface.hpp), minus the calm-water GZ at
// the same heel. Grids are uniform and periodic in all three: heel phi_i = -pi + 2 pi i / n_h,
// position j / n_x, heading chi_m = 2 pi m / n_c (n_c even). Only chi in [0, pi] is computed:
// a port-starboard symmetric hull (offsets are half-breadths) gives, reflected in its centre
// plane, Delta GZ(-phi, xi, -chi) = -Delta GZ(phi, xi, chi).
//
// The interpolant is the tensor-product periodic cubic B-spline (math/periodic_spline.hpp): the
// collocation system is solved along the heading first, then every heading node carries the
// bicubic spline of those coefficients over (phi, xi), and an evaluation sums four of them with
// the cubic B-spline weights of chi. C2 in every variable, exact AutoDiff derivatives.

#include <vector>

#include "ship/hydrostatics/righting_lever_table.hpp"
#include "ship/math/periodic_spline.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

class WaveRightingLeverVariation {
 public:
  WaveRightingLeverVariation() = default;
  /// Delta GZ on `wave` (its height is the reference height of the table) on a heels x positions
  /// x headings grid: heels even >= 8, positions >= 4, headings even >= 4. `calm` supplies the
  /// calm-water GZ and must use the same number of heels.
  WaveRightingLeverVariation(const HullIntegrator& hull, const Loading& g, const RegularWave& wave,
                             const CalmWaterRightingLever& calm, int positions, int headings,
                             const Attitude& upright_guess, const EquilibriumOptions& options = {});

  /// Delta GZ [m] at heel [rad], xi_G / lambda and heading [rad].
  template <class S>
  S operator()(const S& heel, const S& xi_over_lambda, const S& heading) const {
    S u;
    const int m = detail::periodic_cell(S(heading / spacing_), headings(), u);
    S w[4];
    detail::cubic_bspline_weights(u, w);
    S value(0.0);
    for (int b = 0; b < 4; ++b)
      value += w[b] * slices_[static_cast<std::size_t>((m + b - 1 + headings()) % headings())](
                          heel, xi_over_lambda);
    return value;
  }

  double wave_height() const { return height_; }  // H of the table [m]
  int headings() const { return static_cast<int>(slices_.size()); }
  /// The computed node values Delta GZ(phi_i, xi_j) at heading node m (for tests and plots).
  const Eigen::MatrixXd& nodes(int m) const { return nodes_[static_cast<std::size_t>(m)]; }

 private:
  double height_ = 0.0, spacing_ = 1.0;
  std::vector<Eigen::MatrixXd> nodes_;
  std::vector<PeriodicBicubicSpline> slices_;
};

}  // namespace ship
