#pragma once
// The stability chart of the upright state in (w_e / omega, M) (chart (a) of
// `capsize parametric-roll`): Ince-Strutt tongues of the damped Mathieu equation
// (mathieu_monodromy.hpp), as a grid of Floquet growth rates and as boundary curves.
//
// Grid: one exact monodromy per cell (sixth-order Magnus), split over threads in contiguous
// blocks of rows (deterministic: every cell is computed independently, so the result does not
// depend on the number of threads).
//
// Curves: tongue n's boundary g_n(nu, M) = 0 is a curve in the plane, traced by the engine's
// pseudo-arclength continuation (cont::PseudoArclength) of the zero problem g_n = 0 with its exact
// AutoDiff gradient. Starts: the roots of g_n along the top edge M = M_max of the chart, bracketed
// on a scan of nu around 1/n and polished by Newton; each is traced downwards around the tongue's
// tip (the lowest M of the tongue: the damped threshold, located as the turning point of M
// along the curve, where the tangent's M component changes sign) and back to the chart's edge.
// A tongue whose tip lies above M_max does not appear.

#include <vector>

#include "analyses/parametric_roll/mathieu_monodromy.hpp"
#include "cont/arclength/settings.hpp"

namespace analyses {

struct StabilityChartSettings {
  MonodromySettings monodromy;
  int threads = 1;           // grid only
  int max_tongue = 12;       // tongues n = 1 .. max_tongue whose centre 2/n is in range
  int scan_points = 400;     // samples of the top edge per tongue to bracket roots
  double curve_step = 0.01;  // max pseudo-arclength step in (w_e/omega, M) space
  int max_curve_points = 4000;
};

/// Growth rates of the upright state over a grid (GridTable layout: cell (i, j) of
/// frequency_ratio[i], gm_variation[j] at index i * gm_variation.size() + j).
struct UprightGrid {
  std::vector<double> frequency_ratio;  // w_e / omega
  std::vector<double> gm_variation;     // M
  std::vector<double> growth_rate;      // ln|mu_max| / T_e [1/s]
  std::vector<double> multiplier;       // |mu_max| over one encounter period
  std::vector<double> unstable;         // 1 / 0
};

UprightGrid upright_stability_grid(double omega, double alpha,
                                   const std::vector<double>& frequency_ratio,
                                   const std::vector<double>& gm_variation,
                                   const StabilityChartSettings& settings = {});

/// One traced boundary curve of tongue n (both sides and the tip when the curve passes it).
struct TongueBoundary {
  int tongue = 0;                       // n: centre at w_e / omega = 2 / n
  int multiplier = 0;                   // -1 (odd n) or +1 (even n) on the boundary
  std::vector<double> frequency_ratio;  // w_e / omega along the curve
  std::vector<double> gm_variation;     // M along the curve
  bool has_tip = false;
  double tip_frequency_ratio = 0.0, tip_gm_variation = 0.0;  // lowest M of the tongue
  double max_residual = 0.0;                                 // max |g_n| over the curve points
};

/// Boundaries of the tongues inside [ratio_min, ratio_max] x [0, gm_max]. Throws
/// cont::NumericalError if a trace fails (with what it tried).
std::vector<TongueBoundary> tongue_boundaries(double omega, double alpha, double ratio_min,
                                              double ratio_max, double gm_max,
                                              const StabilityChartSettings& settings = {});

/// The damped threshold at exact tuning of tongue n: the M where g_n(1/n, M) = 0 (bracketed and
/// solved to 1e-13); for n = 1 first-order averaging gives 4 alpha / omega.
double threshold_at_tuning(int tongue, double tuning, double omega, double alpha,
                           double gm_max = 4.0, const MonodromySettings& settings = {});

}  // namespace analyses
