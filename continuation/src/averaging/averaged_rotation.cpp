#include "cont/averaging/averaged_rotation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cont/core/errors.hpp"

namespace cont {

namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// The slow flow's fixed-point problem in u = (m with m_rho replaced by omega, a, b). Without a
// rotation (libration) the phase is fixed by b_0 = 0 and its slot holds omega.
class SlowFlowFixedPoint : public ZeroProblem {
 public:
  SlowFlowFixedPoint(const VectorField& f, const Vec& p, int rotation, double period, int direction,
                     double phase_value, int samples)
      : f_(f),
        p_(p),
        n_(f.dim()),
        rho_(rotation),
        period_(period),
        s_(direction),
        phase_(phase_value),
        samples_(samples) {}

  int num_unknowns() const override { return 3 * n_; }
  int num_equations() const override { return 3 * n_; }
  // The slot of omega in u: m_rho, or b_0 for a libration.
  int omega_slot() const { return rho_ >= 0 ? rho_ : 2 * n_; }

  void split(const Vec& u, Vec& m, Vec& a, Vec& b, double& omega) const {
    m = u.head(n_);
    a = u.segment(n_, n_);
    b = u.tail(n_);
    omega = u[omega_slot()];
    if (rho_ >= 0)
      m[rho_] = phase_;
    else
      b[0] = phase_;
  }
  Vec join(const Vec& m, const Vec& a, const Vec& b, double omega) const {
    Vec u(3 * n_);
    u << m, a, b;
    u[omega_slot()] = omega;
    return u;
  }
  Vec state(const Vec& m, const Vec& a, const Vec& b, double theta) const {
    Vec x = m + a * std::cos(theta) + b * std::sin(theta);
    if (rho_ >= 0) x[rho_] += s_ * period_ * theta / kTwoPi;
    return x;
  }

  // The slow flow at fixed omega, and (optionally) its Jacobian in (m, a, b).
  void slow_flow(const Vec& m, const Vec& a, const Vec& b, double omega, Vec& r, Mat* jac) const {
    r = Vec::Zero(3 * n_);
    if (jac) *jac = Mat::Zero(3 * n_, 3 * n_);
    Vec fx;
    Mat fj;
    for (int j = 0; j < samples_; ++j) {
      const double theta = kTwoPi * j / samples_, c = std::cos(theta), s = std::sin(theta);
      const Vec x = state(m, a, b, theta);
      f_.rhs(0.0, x, p_, fx);
      r.head(n_) += fx;
      r.segment(n_, n_) += 2.0 * c * fx;
      r.tail(n_) += 2.0 * s * fx;
      if (!jac) continue;
      f_.jacobian(0.0, x, p_, fj, nullptr);
      const double basis[3] = {1.0, c, s};
      const double weight[3] = {1.0, 2.0 * c, 2.0 * s};
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
          jac->block(row * n_, col * n_, n_, n_) += (weight[row] * basis[col]) * fj;
    }
    r /= samples_;
    if (jac) *jac /= samples_;
    if (rho_ >= 0) r[rho_] -= s_ * period_ * omega / kTwoPi;
    r.segment(n_, n_) -= omega * b;
    r.tail(n_) += omega * a;
    if (jac) {
      jac->block(n_, 2 * n_, n_, n_) -= omega * Mat::Identity(n_, n_);
      jac->block(2 * n_, n_, n_, n_) += omega * Mat::Identity(n_, n_);
    }
  }

  void residual(const Vec& u, Vec& r) const override {
    Vec m, a, b;
    double omega;
    split(u, m, a, b, omega);
    slow_flow(m, a, b, omega, r, nullptr);
  }
  void jacobian(const Vec& u, Mat& J) const override {
    Vec m, a, b, r;
    double omega;
    split(u, m, a, b, omega);
    slow_flow(m, a, b, omega, r, &J);
    // The column of the fixed phase variable becomes that of omega.
    J.col(omega_slot()).setZero();
    if (rho_ >= 0) J(rho_, omega_slot()) = -s_ * period_ / kTwoPi;
    J.block(n_, omega_slot(), n_, 1) -= b;
    J.block(2 * n_, omega_slot(), n_, 1) += a;
  }

 private:
  const VectorField& f_;
  Vec p_;
  int n_, rho_;
  double period_;
  int s_;
  double phase_;
  int samples_;
};

}  // namespace

Vec AveragedRotation::state_at(double theta) const {
  Vec x = mean + cosine * std::cos(theta) + sine * std::sin(theta);
  if (rotation >= 0) x[rotation] += direction * rotation_period * theta / kTwoPi;
  return x;
}

double AveragedRotation::dominant_multiplier() const {
  if (multipliers.empty()) return 0.0;
  std::size_t trivial = 0;
  for (std::size_t i = 1; i < multipliers.size(); ++i)
    if (std::abs(multipliers[i] - 1.0) < std::abs(multipliers[trivial] - 1.0)) trivial = i;
  double largest = 0.0;
  for (std::size_t i = 0; i < multipliers.size(); ++i)
    if (i != trivial) largest = std::max(largest, std::abs(multipliers[i]));
  return largest;
}

AveragedRotation averaged_rotation(const VectorField& field, const Vec& p, const Vec& mean_guess,
                                   double frequency_guess, int rotation, int direction,
                                   const AveragedRotationSettings& settings) {
  const int n = field.dim();
  if (mean_guess.size() != n) throw std::invalid_argument("averaged rotation: guess size");
  if (!(frequency_guess > 0.0)) throw std::invalid_argument("averaged rotation: frequency <= 0");
  if (settings.samples < 8 || settings.monodromy_steps < 8)
    throw std::invalid_argument("averaged rotation: samples or monodromy_steps < 8");
  double period = 0.0;
  if (rotation >= 0) {
    for (const PeriodicCoordinate& c : field.periodic_coordinates())
      if (c.index == rotation) period = c.period;
    if (!(period > 0.0) || (direction != 1 && direction != -1))
      throw std::invalid_argument("averaged rotation: not a periodic coordinate, or direction");
  }
  const double phase = rotation >= 0 ? mean_guess[rotation] : 0.0;
  const SlowFlowFixedPoint problem(field, p, rotation, period, rotation >= 0 ? direction : 0, phase,
                                   settings.samples);
  const Vec zero = Vec::Zero(n);
  Vec a0 = zero;
  if (rotation < 0) a0[0] = 1e-3;  // a libration needs a nonzero amplitude to start from
  const Vec u0 = problem.join(mean_guess, a0, zero, frequency_guess);

  AveragedRotation out;
  out.rotation = rotation;
  out.rotation_period = period;
  out.direction = rotation >= 0 ? direction : 0;
  out.newton = newton_solve(problem, u0, settings.newton);
  if (!out.newton.converged)
    throw NumericalError("averaged rotation",
                         "Newton on the slow flow's fixed point: " + out.newton.diagnostics());
  problem.split(out.newton.u, out.mean, out.cosine, out.sine, out.frequency);
  if (!(out.frequency > 0.0))
    throw NumericalError("averaged rotation", "the phase frequency converged to " +
                                                  std::to_string(out.frequency) + " <= 0");

  Vec r;
  Mat jac;
  problem.slow_flow(out.mean, out.cosine, out.sine, out.frequency, r, &jac);
  const Eigen::EigenSolver<Mat> eig(jac);
  for (int i = 0; i < jac.rows(); ++i) out.slow_eigenvalues.push_back(eig.eigenvalues()[i]);
  // Monodromy of the variational equation along the approximate orbit, x(omega t), by the
  // classical Runge-Kutta rule on monodromy_steps equal steps of one period.
  const int steps = settings.monodromy_steps;
  const double h = out.period() / steps;
  Mat phi = Mat::Identity(n, n), fj;
  const auto slope = [&](double t, const Mat& y) {
    field.jacobian(0.0, out.state_at(out.frequency * t), p, fj, nullptr);
    return Mat(fj * y);
  };
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const Mat k1 = slope(t, phi);
    const Mat k2 = slope(t + 0.5 * h, phi + 0.5 * h * k1);
    const Mat k3 = slope(t + 0.5 * h, phi + 0.5 * h * k2);
    const Mat k4 = slope(t + h, phi + h * k3);
    phi += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const Eigen::EigenSolver<Mat> monodromy(phi, false);
  for (int i = 0; i < n; ++i) out.multipliers.push_back(monodromy.eigenvalues()[i]);
  return out;
}

}  // namespace cont
