#include "ship/propulsion/wageningen_b.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace ship {

namespace {

struct KtKqTerm {
  double c;
  int s, t, u, v;  // powers of J, P/D, A_E/A_0, Z
};

// Oosterveld & van Oossanen (1975), K_T coefficients (Re = 2e6).
constexpr KtKqTerm kThrustTerms[] = {
    {0.00880496, 0, 0, 0, 0},   {-0.204554, 1, 0, 0, 0},    {0.166351, 0, 1, 0, 0},
    {0.158114, 0, 2, 0, 0},     {-0.147581, 2, 0, 1, 0},    {-0.481497, 1, 1, 1, 0},
    {0.415437, 0, 2, 1, 0},     {0.0144043, 0, 0, 0, 1},    {-0.0530054, 2, 0, 0, 1},
    {0.0143481, 0, 1, 0, 1},    {0.0606826, 1, 1, 0, 1},    {-0.0125894, 0, 0, 1, 1},
    {0.0109689, 1, 0, 1, 1},    {-0.133698, 0, 3, 0, 0},    {0.00638407, 0, 6, 0, 0},
    {-0.00132718, 2, 6, 0, 0},  {0.168496, 3, 0, 1, 0},     {-0.0507214, 0, 0, 2, 0},
    {0.0854559, 2, 0, 2, 0},    {-0.0504475, 3, 0, 2, 0},   {0.010465, 1, 6, 2, 0},
    {-0.00648272, 2, 6, 2, 0},  {-0.00841728, 0, 3, 0, 1},  {0.0168424, 1, 3, 0, 1},
    {-0.00102296, 3, 3, 0, 1},  {-0.0317791, 0, 3, 1, 1},   {0.018604, 1, 0, 2, 1},
    {-0.00410798, 0, 2, 2, 1},  {-0.000606848, 0, 0, 0, 2}, {-0.0049819, 1, 0, 0, 2},
    {0.0025983, 2, 0, 0, 2},    {-0.000560528, 3, 0, 0, 2}, {-0.00163652, 1, 2, 0, 2},
    {-0.000328787, 1, 6, 0, 2}, {0.000116502, 2, 6, 0, 2},  {0.000690904, 0, 0, 1, 2},
    {0.00421749, 0, 3, 1, 2},   {0.0000565229, 3, 6, 1, 2}, {-0.00146564, 0, 3, 2, 2},
};

double ipow(double x, int p) {
  double r = 1.0;
  for (int i = 0; i < p; ++i) r *= x;
  return r;
}

}  // namespace

double wageningen_b_thrust_coefficient(const WageningenB& p, double j) {
  double kt = 0.0;
  for (const KtKqTerm& term : kThrustTerms)
    kt += term.c * ipow(j, term.s) * ipow(p.pitch_ratio, term.t) *
          ipow(p.blade_area_ratio, term.u) * ipow(static_cast<double>(p.blades), term.v);
  return kt;
}

double wageningen_b_zero_thrust_advance_ratio(const WageningenB& p) {
  double lo = 0.0, hi = 2.0;
  if (wageningen_b_thrust_coefficient(p, lo) <= 0.0) return 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (wageningen_b_thrust_coefficient(p, mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ThrustCoefficientFit fit_wageningen_b_quadratic(const WageningenB& p, double advance_ratio_max) {
  ThrustCoefficientFit fit;
  fit.advance_ratio_max =
      advance_ratio_max > 0.0 ? advance_ratio_max : wageningen_b_zero_thrust_advance_ratio(p);
  constexpr int n = 201;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const double j = fit.advance_ratio_max * i / (n - 1);
    a(i, 0) = 1.0;
    a(i, 1) = j;
    a(i, 2) = j * j;
    b[i] = wageningen_b_thrust_coefficient(p, j);
  }
  const Eigen::Vector3d k = a.colPivHouseholderQr().solve(b);
  fit.kt = {k[0], k[1], k[2]};
  for (int i = 0; i < n; ++i)
    fit.max_abs_error = std::max(fit.max_abs_error, std::abs((a.row(i) * k)(0) - b[i]));
  return fit;
}

}  // namespace ship
