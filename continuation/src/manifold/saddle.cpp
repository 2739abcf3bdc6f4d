#include "cont/manifold/saddle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cont/bifurcation/second_derivatives.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/linalg/eigenvalues.hpp"

namespace cont {

namespace {

// The unit null vector of the (numerically) singular matrix M: the right singular vector of
// its smallest singular value.
Vec null_vector(const Mat& M) {
  Eigen::JacobiSVD<Mat> svd(M, Eigen::ComputeFullV);
  return svd.matrixV().col(M.cols() - 1);
}

}  // namespace

std::optional<EigenDirection> eigen_direction(const Mat& A, double target, const Vec* orientation) {
  const int n = static_cast<int>(A.rows());
  const CVec ev = eigenvalues_by_real_part(A);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (std::abs(ev[i] - target) < std::abs(ev[best] - target)) best = i;
  const Complex lambda = ev[best];
  const double size = 1.0 + A.lpNorm<Eigen::Infinity>();
  if (std::abs(lambda.imag()) > 1e-12 * size) return std::nullopt;
  EigenDirection d;
  d.eigenvalue = lambda.real();
  const Mat shifted = A - d.eigenvalue * Mat::Identity(n, n);
  d.right = null_vector(shifted);
  d.left = null_vector(shifted.transpose());
  if (orientation && orientation->size() == n) {
    if (d.right.dot(*orientation) < 0) d.right = -d.right;
  } else {
    Eigen::Index k = 0;
    d.right.cwiseAbs().maxCoeff(&k);
    if (d.right[k] < 0) d.right = -d.right;
  }
  const double wv = d.left.dot(d.right);
  if (!(std::abs(wv) > 1e-14)) return std::nullopt;  // not simple (Jordan block)
  d.left /= wv;
  return d;
}

Saddle analyse_saddle(const VectorField& field, const Vec& x, const Vec& p) {
  Mat A;
  field.jacobian(0.0, x, p, A, nullptr);
  Saddle s;
  s.x = x;
  s.p = p;
  s.eigenvalues = eigenvalues_by_real_part(A);
  const double size = 1.0 + A.lpNorm<Eigen::Infinity>();
  s.leading_stable_rate = 0.0;
  s.leading_unstable_rate = 0.0;
  for (const Complex& l : s.eigenvalues) {
    if (std::abs(l.real()) < 1e-10 * size) {
      std::ostringstream what;
      what << "the equilibrium is not hyperbolic: eigenvalue " << l.real()
           << (l.imag() >= 0 ? "+" : "") << l.imag() << "i has |Re| < 1e-10 (1 + |f_x|)";
      throw NumericalError("saddle", what.str());
    }
    if (l.real() > 0) {
      ++s.unstable_dimension;
      if (s.leading_unstable_rate == 0.0 || l.real() < s.leading_unstable_rate)
        s.leading_unstable_rate = l.real();
    } else {
      ++s.stable_dimension;
      if (s.leading_stable_rate == 0.0 || l.real() > s.leading_stable_rate)
        s.leading_stable_rate = l.real();
    }
  }
  if (s.unstable_dimension == 1) s.unstable = eigen_direction(A, s.eigenvalues[0].real());
  if (s.stable_dimension == 1)
    s.stable = eigen_direction(A, s.eigenvalues[s.eigenvalues.size() - 1].real());
  return s;
}

Saddle locate_saddle(const VectorField& field, const Vec& x_guess, const Vec& p,
                     const NewtonSettings& newton) {
  return analyse_saddle(field, find_equilibrium(field, x_guess, p, newton), p);
}

Vec manifold_second_order_term(const VectorField& field, const Vec& x, const Vec& p,
                               const EigenDirection& direction) {
  const int n = static_cast<int>(x.size());
  Mat A;
  field.jacobian(0.0, x, p, A, nullptr);
  const Vec b = 0.5 * second_derivative(field, x, p, direction.right, direction.right);
  const Mat M = 2.0 * direction.eigenvalue * Mat::Identity(n, n) - A;
  Eigen::FullPivLU<Mat> lu(M);
  // Resonance 2 lambda = eigenvalue of A: no second-order term of this form exists.
  if (lu.rcond() < 1e-12) return Vec::Constant(n, std::numeric_limits<double>::quiet_NaN());
  return lu.solve(b);
}

double manifold_seed_distance(const Vec& h, const Vec& scale, double tolerance, double min_distance,
                              double max_distance, double* error_estimate) {
  const double size = h.size() ? h.cwiseQuotient(scale).norm() : 0.0;
  double e = max_distance;
  if (std::isfinite(size) && size > 0.0)
    e = std::clamp(std::sqrt(tolerance / size), min_distance, max_distance);
  if (error_estimate)
    *error_estimate = std::isfinite(size) ? e * e * size : std::numeric_limits<double>::quiet_NaN();
  return e;
}

}  // namespace cont
