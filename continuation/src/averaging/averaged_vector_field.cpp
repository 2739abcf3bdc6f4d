#include "cont/averaging/averaged_vector_field.hpp"

#include <cmath>
#include <string>

#include "cont/core/errors.hpp"
#include "cont/periodic/collocation_mesh.hpp"

namespace cont {

AveragedVectorField::AveragedVectorField(const VectorField& field, AveragingQuadrature quadrature)
    : field_(field), quadrature_(quadrature) {
  if (quadrature.panels < 1)
    throw InputError(
        "averaging", "panels",
        "the composite rule needs at least 1 panel, got " + std::to_string(quadrature.panels));
  if (quadrature.points < 1 || quadrature.points > 32)
    throw InputError("averaging", "points",
                     "Gauss-Legendre points per panel must be in [1, 32], got " +
                         std::to_string(quadrature.points));
  const GaussLegendre gauss(quadrature.points);
  const int N = quadrature.panels, m = quadrature.points;
  nodes_.resize(N * m);
  weights_.resize(N * m);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < m; ++i) {
      nodes_[j * m + i] = (j + gauss.nodes[i]) / N;
      weights_[j * m + i] = gauss.weights[i] / N;
    }
}

double AveragedVectorField::period(const Vec& p) const {
  const auto T = field_.forcing_period(p);
  if (!T || !(*T > 0.0) || !std::isfinite(*T))
    throw NumericalError("averaging",
                         "the wrapped field " + field_.name() +
                             (T ? " has a forcing period " + std::to_string(*T) + " <= 0"
                                : " is autonomous: there is no period to average over"));
  return *T;
}

void AveragedVectorField::rhs(double /*t*/, const Vec& x, const Vec& p, Vec& f) const {
  const double T = period(p);
  f = Vec::Zero(dim());
  Vec fk(dim());
  for (Eigen::Index k = 0; k < nodes_.size(); ++k) {
    field_.rhs(T * nodes_[k], x, p, fk);
    f += weights_[k] * fk;
  }
}

Vec AveragedVectorField::period_gradient(const Vec& p, double T) const {
  Vec g = Vec::Zero(p.size());
  for (Eigen::Index j = 0; j < p.size(); ++j) {
    const double h = 1e-3 * (std::abs(p[j]) + 1e-3);
    const auto at = [&](double offset) {
      Vec q = p;
      q[j] += offset;
      return period(q);
    };
    const double t1 = at(h), t_1 = at(-h), t2 = at(2 * h), t_2 = at(-2 * h);
    if (t1 == T && t_1 == T && t2 == T && t_2 == T) continue;  // T does not depend on p_j
    g[j] = (-t2 + 8.0 * t1 - 8.0 * t_1 + t_2) / (12.0 * h);
  }
  return g;
}

void AveragedVectorField::jacobian(double /*t*/, const Vec& x, const Vec& p, Mat& fx,
                                   Mat* fp) const {
  const int n = dim();
  const int np = static_cast<int>(p.size());
  const double T = period(p);
  fx = Mat::Zero(n, n);
  if (fp) *fp = Mat::Zero(n, np);
  Mat jx, jp;
  Vec mean = Vec::Zero(n), fk(n);
  for (Eigen::Index k = 0; k < nodes_.size(); ++k) {
    const double t = T * nodes_[k];
    field_.jacobian(t, x, p, jx, fp ? &jp : nullptr);
    fx += weights_[k] * jx;
    if (fp) {
      *fp += weights_[k] * jp;
      field_.rhs(t, x, p, fk);
      mean += weights_[k] * fk;
    }
  }
  if (!fp) return;
  // The moving end of the period (header): (dT/dp / T) (F(x, 0) - <F>).
  const Vec dT = period_gradient(p, T);
  if (dT.isZero(0.0)) return;
  Vec f0(n);
  field_.rhs(0.0, x, p, f0);
  *fp += (f0 - mean) * (dT.transpose() / T);
}

PeriodicOrbit averaged_orbit_guess(const AveragedVectorField& averaged, const Vec& fixed_point,
                                   const Vec& p, int ntst, int ncol, int subharmonic) {
  PeriodicOrbit orbit;
  orbit.mesh = CollocationMesh(ntst, ncol);
  orbit.values = fixed_point.replicate(1, orbit.mesh.points());
  orbit.period = subharmonic * averaged.period(p);
  orbit.parameters = p;
  orbit.shift = Vec::Zero(fixed_point.size());
  return orbit;
}

}  // namespace cont
