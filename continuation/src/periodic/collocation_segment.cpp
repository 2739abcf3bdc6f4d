#include "cont/periodic/collocation_segment.hpp"

#include <cmath>
#include <limits>

#include "cont/core/finite_difference.hpp"

namespace cont {

CollocationIntervalTerms collocation_interval(const VectorField& field, const CollocationMesh& mesh,
                                              const Mat& U, double T, const Vec& p,
                                              const std::vector<int>& free, int j, bool derivatives,
                                              bool period_column, bool forced) {
  const int n = static_cast<int>(U.rows());
  const int m = mesh.degree();
  const double h = mesh.width(j);
  const Mat local = U.middleCols(j * m, m + 1);
  const Mat X = local * mesh.basis_at_gauss().transpose();       // n x m, u at Gauss points
  const Mat dX = local * mesh.slope_at_gauss().transpose() / h;  // n x m, du/dtau
  const int nfree = static_cast<int>(free.size());
  CollocationIntervalTerms terms;
  terms.residual.resize(n, m);
  if (derivatives) {
    terms.du = Mat::Zero(n * m, n * (m + 1));
    if (period_column) terms.dT = Mat::Zero(n * m, 1);
    terms.dp = Mat::Zero(n * m, nfree);
  }
  Vec f(n), fplus(n), fminus(n);
  Mat fx, fp;
  for (int k = 0; k < m; ++k) {
    const double tau = mesh.mesh()[j] + h * mesh.gauss().nodes[k];
    const double t = T * tau;
    const Vec x = X.col(k);
    field.rhs(t, x, p, f);
    terms.residual.col(k) = dX.col(k) - T * f;
    if (!derivatives) continue;
    field.jacobian(t, x, p, fx, nfree ? &fp : nullptr);
    for (int i = 0; i <= m; ++i)
      terms.du.block(k * n, i * n, n, n) = (mesh.slope_at_gauss()(k, i) / h) * Mat::Identity(n, n) -
                                           (T * mesh.basis_at_gauss()(k, i)) * fx;
    if (period_column && !forced) terms.dT.block(k * n, 0, n, 1) = -f;
    if (period_column && forced) {
      // t = T tau moves with T: d/dT [T f(T tau, u)] = f + T tau f_t.
      const double ht = central_difference_step(t);
      field.rhs(t + ht, x, p, fplus);
      field.rhs(t - ht, x, p, fminus);
      const Vec ft = (fplus - fminus) / (2 * ht);
      terms.dT.block(k * n, 0, n, 1) = -(f + T * tau * ft);
    }
    for (int q = 0; q < nfree; ++q)
      terms.dp.block(k * n, q, n, 1) = -T * fp.col(free[static_cast<std::size_t>(q)]);
  }
  return terms;
}

}  // namespace cont
