// First-order averaging (cont/averaging): exactness of the composite Gauss rule for
// trigonometric polynomials, exact Jacobians (including a period that moves with a parameter),
// and the averaging theorem on the forced Duffing oscillator in slow-time form: the averaged
// amplitude differs from the exact periodic orbit's by O(eps), the Floquet exponents by O(eps^2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cont/averaging/averaged_rotation.hpp"
#include "cont/averaging/averaged_vector_field.hpp"
#include "cont/core/autodiff_vector_field.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/finite_difference.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/periodic/from_time_series.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Mat;
using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

// x' = cos(k w t) + s sin(j w t) x with period 2 pi / w (w = p[0]): the average of cos(k w t) is
// 0 for k >= 1, and 1 for k = 0.
class Harmonic final : public cont::AutoDiffVectorField<Harmonic> {
 public:
  Harmonic(int k, int j) : k_(k), j_(j) {}
  std::string name() const override { return "harmonic"; }
  int dim() const override { return 1; }
  const cont::Parameters& parameters() const override { return parameters_; }
  std::optional<double> forcing_period(const Vec& p) const override { return 2 * kPi / p[0]; }
  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::cos;
    using std::sin;
    f[0] = cos(p[0] * (k_ * t)) + p[1] * sin(p[0] * (j_ * t)) * x[0];
  }

 private:
  int k_, j_;
  cont::Parameters parameters_{{"w", 1.3, "rad/s", "forcing frequency"},
                               {"s", 0.7, "-", "coefficient"}};
};

// The forced Duffing oscillator x'' + x = eps (-delta x' - kappa x^3 - sigma x + F cos t) in
// slow-time (van der Pol) variables x = u cos t + v sin t, x' = -u sin t + v cos t:
//   u' = -eps g sin t,  v' = eps g cos t,  g = -delta x' - kappa x^3 - sigma x + F cos t,
// exact (variation of parameters), 2 pi-periodic. Its average (derived with <cos^2> = 1/2,
// <x^3 sin t> = 3 r^2 v / 8, <x^3 cos t> = 3 r^2 u / 8, r^2 = u^2 + v^2):
//   u' = eps (-delta u / 2 + (sigma / 2 + 3 kappa r^2 / 8) v),
//   v' = eps (-delta v / 2 - (sigma / 2 + 3 kappa r^2 / 8) u + F / 2).
class DuffingSlowForm final : public cont::AutoDiffVectorField<DuffingSlowForm> {
 public:
  enum { kEps, kDelta, kKappa, kSigma, kF };
  std::string name() const override { return "duffing slow form"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"u", "v"}; }
  std::optional<double> forcing_period(const Vec&) const override { return 2 * kPi; }
  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& y, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    const double c = std::cos(t), s = std::sin(t);
    const S x = y[0] * c + y[1] * s, xd = -y[0] * s + y[1] * c;
    const S g = -p[kDelta] * xd - p[kKappa] * x * x * x - p[kSigma] * x + p[kF] * c;
    f[0] = -p[kEps] * g * s;
    f[1] = p[kEps] * g * c;
  }

 private:
  cont::Parameters parameters_{{"eps", 0.1, "-", "small parameter"},
                               {"delta", 1.0, "-", "damping"},
                               {"kappa", 1.0, "-", "cubic stiffness"},
                               {"sigma", 0.0, "-", "detuning"},
                               {"F", 1.0, "-", "forcing amplitude"}};
};

class Autonomous final : public cont::AutoDiffVectorField<Autonomous> {
 public:
  std::string name() const override { return "autonomous"; }
  int dim() const override { return 1; }
  const cont::Parameters& parameters() const override { return parameters_; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>&,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = -x[0];
  }

 private:
  cont::Parameters parameters_{};
};

Vec averaged_duffing(const Vec& y, const Vec& p) {
  const double r2 = y.squaredNorm();
  const double w = p[DuffingSlowForm::kSigma] / 2 + 3 * p[DuffingSlowForm::kKappa] * r2 / 8;
  Vec f(2);
  f << p[0] * (-p[1] * y[0] / 2 + w * y[1]), p[0] * (-p[1] * y[1] / 2 - w * y[0] + p[4] / 2);
  return f;
}

TEST(AveragingQuadrature, ExactForTrigonometricPolynomialsBelowThePanelCount) {
  // Composite rule with N panels: exact for cos(k w t), k <= N - 1, whatever the points per
  // panel; not exact at k = N (the header's error analysis).
  Vec p(2);
  p << 1.3, 0.0;
  Vec x(1), f;
  x << 0.4;
  for (int points : {1, 2, 4}) {
    const int N = 8;
    for (int k = 0; k <= N; ++k) {
      Harmonic h(k, 0);
      cont::AveragedVectorField avg(h, {N, points});
      avg.rhs(0.0, x, p, f);
      const double exact = k == 0 ? 1.0 : 0.0;
      if (k < N)
        EXPECT_NEAR(f[0], exact, 2e-15) << "k = " << k << ", m = " << points;
      else
        EXPECT_GT(std::abs(f[0] - exact), 1e-6) << "k = N must not be exact, m = " << points;
    }
  }
  // At k = N the error is the m-point Gauss error of exp(2 pi i z) on [0, 1]: it falls fast in m
  // (m = 1, the midpoint rule, samples cos at odd multiples of pi: error exactly 1).
  double previous = 1.0 + 1e-12;
  for (int points = 1; points <= 6; ++points) {
    Harmonic h(8, 0);
    cont::AveragedVectorField avg(h, {8, points});
    avg.rhs(0.0, x, p, f);
    EXPECT_LT(std::abs(f[0]), previous);
    previous = std::abs(f[0]);
  }
  EXPECT_LT(previous, 1e-6);
}

TEST(AveragedVectorField, JacobiansExactIncludingAMovingPeriod) {
  // The period 2 pi / w depends on w: d<F>/dw uses the by-parts term (header). Compare with
  // central differences of the averaged right-hand side (an independent route).
  Harmonic h(0, 1);  // x' = 1 + s sin(w t) x: averages to 1 for every w (exact rule)
  cont::AveragedVectorField avg(h, {5, 3});
  Vec p(2), x(1);
  p << 1.3, 0.7;
  x << 0.4;
  Mat fx, fp;
  avg.jacobian(0.0, x, p, fx, &fp);
  EXPECT_NEAR(fx(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(fp(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(fp(0, 1), 0.0, 1e-15);

  DuffingSlowForm duffing;
  cont::AveragedVectorField dav(duffing);
  Vec q = duffing.parameters().defaults(), y(2);
  q[DuffingSlowForm::kSigma] = 0.3;
  y << 0.6, -0.2;
  Mat jx, jp, nx, np;
  dav.jacobian(0.0, y, q, jx, &jp);
  cont::finite_difference_jacobian(dav, 0.0, y, q, nx, &np);
  EXPECT_LT((jx - nx).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((jp - np).cwiseAbs().maxCoeff(), 1e-8);
  // And the averaged field itself is the closed form (the integrand is a trigonometric
  // polynomial of degree 4 < 16 panels).
  Vec f;
  dav.rhs(0.0, y, q, f);
  EXPECT_LT((f - averaged_duffing(y, q)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(AveragedVectorField, RejectsAutonomousFieldsAndBadRules) {
  Autonomous autonomous;
  cont::AveragedVectorField avg(autonomous);
  Vec x(1), p(0), f;
  x << 1.0;
  EXPECT_THROW(avg.rhs(0.0, x, p, f), cont::NumericalError);
  EXPECT_THROW(cont::AveragedVectorField(autonomous, {0, 4}), cont::InputError);
  EXPECT_THROW(cont::AveragedVectorField(autonomous, {4, 0}), cont::InputError);
}

// The averaging theorem, checked by convergence: for eps -> 0 the periodic orbit of the slow
// form lies within O(eps) of the averaged fixed point (the first-order near-identity transform
// u = y + eps w(y, t) shifts it by eps w, and the second-order average moves the fixed point
// by O(eps)), and its Floquet exponents ln(mu)/T equal the averaged eigenvalues to O(eps^2)
// (the monodromy is exp(T D<F>) + O(eps^2)).
TEST(AveragingTheorem, DuffingAmplitudeErrorIsFirstOrderInEps) {
  DuffingSlowForm duffing;
  cont::AveragedVectorField avg(duffing);
  std::vector<double> eps = {0.16, 0.08, 0.04, 0.02, 0.01};
  std::vector<double> amplitude_error, exponent_error;
  for (double e : eps) {
    Vec p = duffing.parameters().defaults();
    p[DuffingSlowForm::kEps] = e;
    Vec y0(2);
    y0 << 0.5, 0.5;
    const Vec ystar = cont::find_equilibrium(avg, y0, p);
    // Closed form: r^2 (delta^2 / 4 + (sigma / 2 + 3 kappa r^2 / 8)^2) = F^2 / 4 (delta = F = 1).
    const double r = ystar.norm();
    EXPECT_NEAR(r * r * (0.25 + std::pow(3 * r * r / 8, 2)), 0.25, 1e-13);

    const auto orbit =
        cont::correct_periodic_orbit(duffing, cont::averaged_orbit_guess(avg, ystar, p, 24, 4));
    const Vec u0 = orbit.values.col(0);  // stroboscopic point t = 0
    amplitude_error.push_back(std::abs(u0.norm() - r));

    Mat J;
    avg.jacobian(0.0, ystar, p, J, nullptr);
    Eigen::EigenSolver<Mat> es(J);
    // The averaged fixed point is a stable focus: exponents lambda, conj(lambda).
    const cont::Complex lambda = es.eigenvalues()[0];
    ASSERT_LT(lambda.real(), 0.0);
    ASSERT_EQ(orbit.floquet.values.size(), 2);
    double worst = 0.0;
    for (int i = 0; i < 2; ++i) {
      const cont::Complex exponent = std::log(orbit.floquet.values[i]) / orbit.period;
      worst = std::max(
          worst, std::min(std::abs(exponent - lambda), std::abs(exponent - std::conj(lambda))));
    }
    exponent_error.push_back(worst);
    EXPECT_EQ(orbit.floquet.unstable, 0);
  }
  for (std::size_t i = 0; i + 1 < eps.size(); ++i) {
    const double order = std::log2(amplitude_error[i] / amplitude_error[i + 1]);
    const double exponent_order = std::log2(exponent_error[i] / exponent_error[i + 1]);
    std::printf(
        "  eps %.3f -> %.3f: amplitude error %.3e -> %.3e (order %.3f), "
        "exponent error %.3e -> %.3e (order %.3f)\n",
        eps[i], eps[i + 1], amplitude_error[i], amplitude_error[i + 1], order, exponent_error[i],
        exponent_error[i + 1], exponent_order);
    if (i >= 1) {  // asymptotic regime
      EXPECT_NEAR(order, 1.0, 0.1);
      EXPECT_NEAR(exponent_order, 2.0, 0.15);
    }
  }
  // error / eps tends to a constant (Richardson): the last two ratios agree to a few per cent.
  const double c1 = amplitude_error[3] / eps[3], c2 = amplitude_error[4] / eps[4];
  EXPECT_NEAR(c1 / c2, 1.0, 0.05);
}

}  // namespace

// The averaged (van der Pol, one-harmonic) approximation of the pendulum's rotation
// x'' + a x' + sin x = g against the collocation orbit: the faster the rotation (larger g/a), the
// closer it is to one harmonic and the smaller the error of the period and the mean speed. The
// nontrivial multiplier has the closed form exp(-a T) (Liouville: the trace of the Jacobian is
// -a); the approximate orbit's monodromy approaches it.
TEST(AveragedRotation, PendulumRotationApproachesCollocation) {
  const cont::testbed::Pendulum pendulum;
  const double a = 0.5;
  std::vector<double> errors, multiplier_errors;
  for (double g : {1.0, 2.0, 4.0}) {
    cont::Vec p(2);
    p << a, g;
    cont::Vec x0(2);
    x0 << 0.0, g / a;
    const cont::PeriodicOrbit exact = cont::periodic_orbit_from_simulation(pendulum, p, x0);
    const cont::AveragedRotation avg =
        cont::averaged_rotation(pendulum, p, x0, g / a, /*rotation=*/0, /*direction=*/+1);
    const double error = std::abs(avg.period() / exact.period - 1.0);
    errors.push_back(error);
    const double nontrivial = avg.dominant_multiplier();
    std::printf(
        "g = %.0f: period averaged %.8f, collocation %.8f (rel. error %.2e); multiplier "
        "%.6f, exp(-a T) %.6f; mean speed %.6f, 2 pi / T %.6f\n",
        g, avg.period(), exact.period, error, nontrivial, std::exp(-a * exact.period), avg.mean[1],
        2 * M_PI / exact.period);
    // Liouville for the approximate orbit's monodromy (trace -a): mu_1 mu_2 = exp(-a T).
    ASSERT_EQ(avg.multipliers.size(), 2u);
    EXPECT_NEAR(std::abs(avg.multipliers[0] * avg.multipliers[1]), std::exp(-a * avg.period()),
                1e-9);
    multiplier_errors.push_back(std::abs(nontrivial / std::exp(-a * exact.period) - 1.0));
    EXPECT_NEAR(avg.mean[1], avg.frequency, 1e-10);  // <x'> = omega on a rotation
    EXPECT_LT(std::abs(avg.newton.residual_norms.back()), 1e-10);
  }
  // The error falls at least fourfold per doubling of the torque (the neglected harmonics).
  EXPECT_LT(errors[1], 0.25 * errors[0]);
  EXPECT_LT(errors[2], 0.25 * errors[1]);
  EXPECT_LT(errors[2], 1e-3);
  // The nontrivial multiplier against the exact exp(-a T): as close as the orbit.
  EXPECT_LT(multiplier_errors[0], 0.02);
  EXPECT_LT(multiplier_errors[1], 1e-3);
  EXPECT_LT(multiplier_errors[2], 1e-5);
}
