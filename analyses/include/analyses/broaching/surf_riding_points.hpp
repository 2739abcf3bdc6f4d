#pragma once
// Surf-riding equilibria of the surge-sway-yaw-roll model (ship::FourDof): the ship at rest on
// the wave, u cos chi - v sin chi = c, r = p = 0, the course held by the autopilot with the
// rudder balancing the wave's yaw moment. At a given (Fn, chi_c, H/lambda) there are none or
// two (seed 002 sec. 4): one near the crest, a saddle, and one on the down-slope near the
// trough, stable or, in quartering seas at higher speed, unstable.
//
// The reduced surge balance. At v = r = phi = p = delta = 0, chi = chi_c and the speed that
// keeps the ship at rest on the wave, u = c / cos chi_c, the surge force is exactly
//   F(xi) = F0 + a sin(2 pi xi) + b cos(2 pi xi)   (xi = xi_G / lambda),
// F0 = T(u; n) - R(u) and the Froude-Krylov X_w linear in sin and cos of k xi_G (four_dof.hpp),
// so three evaluations of the model give F0, a, b. Its zeros are the surf-riding points of
// the surge equation along the course chi_c (at chi_c = 0 Surge1Dof's, shifted by the hull's
// phase). In the (xi, u) plane, xi' = (u cos chi - c)/lambda, u' = F(xi)/(m + m_x), the
// Jacobian has determinant -F'(xi) cos chi / ((m + m_x) lambda): the zero where F increases
// with xi is a saddle (the crest side), the other the trough side. They exist while
// |F0| <= R = sqrt(a^2 + b^2); the existence fold is F0 = -R (thrust too small), the other
// end F0 = +R. These are the starting guesses that Newton on the whole system corrects: at
// chi_c = 0 they are the equilibria exactly (the lateral states vanish by symmetry).

#include <optional>

#include "cont/core/types.hpp"

namespace ship {
class FourDof;
}

namespace analyses {

struct SurgeBalanceAlongCourse {
  double mean = 0.0;       // F0 = T(u; n) - R(u) at u = c / cos chi_c [N]
  double amplitude = 0.0;  // R = |X_w| [N]
  double phase = 0.0;      // theta: F(xi) = F0 + R sin(2 pi xi + theta)
  double speed = 0.0;      // u = c / cos chi_c [m/s]
};

/// The reduced surge balance at p (p[kCourse] with |chi_c| < 90 deg, autopilot or frozen
/// variant; the frozen rudder angle is ignored: delta = 0).
SurgeBalanceAlongCourse surge_balance_along_course(const ship::FourDof& model, const cont::Vec& p);

struct SurfRidingGuess {
  cont::Vec crest, trough;  // full states (lateral states 0, chi = chi_c), xi in [-1, 1)
};

/// The guesses from the reduced balance; nullopt if |F0| > R (no surf-riding points).
std::optional<SurfRidingGuess> surf_riding_guess(const ship::FourDof& model, const cont::Vec& p);

struct SurfRidingPoint {
  cont::Vec x;
  cont::CVec eigenvalues;  // of f_x, by decreasing real part
  int unstable = 0;        // eigenvalues with Re > 0
  bool stable() const { return unstable == 0; }
};

/// Either point may be missing while the reduced balance has both: off the symmetry plane
/// the autopilot must hold the course against the wave's yaw moment, and where even the
/// rudder's limit cannot, that equilibrium has ceased to exist (a fold in chi_c; in steep
/// quartering waves the trough-side point goes first).
struct SurfRidingPair {
  std::optional<SurfRidingPoint> crest, trough;
};

/// Both equilibria at p, each by Newton on the whole system from `guess` (default: the reduced
/// balance's; where Newton fails from it, walking the course out from chi_c = 0 in steps of
/// at most 1 deg, Newton at each). nullopt if the reduced balance has none; a point that
/// Newton does not reach is missing from the pair.
std::optional<SurfRidingPair> surf_riding_equilibria(const ship::FourDof& model, const cont::Vec& p,
                                                     const SurfRidingGuess* guess = nullptr);

/// The nominal Froude numbers between which the reduced balance has surf-riding points at the
/// course and steepness of p: lower = the existence fold (F0 = -R), celerity = where F0 = 0
/// (thrust balances resistance at u = c / cos chi_c; the points sit at the crest and trough).
/// Both by bisection on F0 to 1e-12; lower is NaN if the wave holds the ship down to Fn_c/200.
struct SurfRidingRange {
  double lower = 0.0, celerity = 0.0;
};
SurfRidingRange surf_riding_range(const ship::FourDof& model, const cont::Vec& p);

}  // namespace analyses
