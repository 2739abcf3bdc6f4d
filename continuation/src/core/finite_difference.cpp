#include "cont/core/finite_difference.hpp"

#include <cmath>
#include <limits>

#include "cont/core/vector_field.hpp"

namespace cont {

void finite_difference_jacobian(const VectorField& field, double t, const Vec& x, const Vec& p,
                                Mat& fx, Mat* fp) {
  const int n = field.dim();
  Vec fplus(n), fminus(n);
  fx.resize(n, x.size());
  Vec xs = x;
  for (int j = 0; j < x.size(); ++j) {
    const double h = central_difference_step(x[j]);
    xs[j] = x[j] + h;
    field.rhs(t, xs, p, fplus);
    xs[j] = x[j] - h;
    field.rhs(t, xs, p, fminus);
    xs[j] = x[j];
    fx.col(j) = (fplus - fminus) / (2.0 * h);
  }
  if (!fp) return;
  fp->resize(n, p.size());
  Vec ps = p;
  for (int j = 0; j < p.size(); ++j) {
    const double h = central_difference_step(p[j]);
    ps[j] = p[j] + h;
    field.rhs(t, x, ps, fplus);
    ps[j] = p[j] - h;
    field.rhs(t, x, ps, fminus);
    ps[j] = p[j];
    fp->col(j) = (fplus - fminus) / (2.0 * h);
  }
}

}  // namespace cont
