// Bifurcations of periodic orbits by both methods: the period doubling of the forced Duffing
// oscillator, and the rotations of the damped pendulum with torque whose period blows up at the
// heteroclinic threshold g_c(a).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cont/core/autodiff_vector_field.hpp"
#include "cont/periodic/from_time_series.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/periodic/shooting_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

cont::ShootingSettings adams(int segments, double rtol) {
  cont::ShootingSettings s;
  s.segments = segments;
  s.integrator.method = cont::IntegrationMethod::Adams;  // non-stiff: far fewer steps than BDF
  s.integrator.rtol = rtol;
  s.integrator.atol = 0.1 * rtol;
  return s;
}

// det(M + I) / prod(1 + |mu|): its sign changes exactly where a real multiplier crosses -1.
double flip_test(const cont::CVec& mu) {
  cont::Complex product(1.0, 0.0);
  for (const auto& z : mu) product *= (1.0 + z) / (1.0 + std::abs(z));
  return product.real();
}

// The in-well orbit of the double-well Duffing oscillator at gamma = 0: the equilibrium x = 1
// as a constant orbit of period 2 pi / omega (a regular solution of the forced problem).
cont::PeriodicOrbit duffing_rest(const cont::VectorField& duffing, const Vec& p) {
  cont::PeriodicOrbit o;
  o.mesh = cont::CollocationMesh(40, 4);
  o.values = cont::Mat::Zero(2, o.mesh.points());
  o.values.row(0).setConstant(std::sqrt(-p[1] / p[2]));
  o.period = duffing.forcing_period(p).value();
  o.parameters = p;
  o.shift = Vec::Zero(2);
  return o;
}

cont::OrbitSettings duffing_continuation() {
  cont::OrbitSettings os;
  os.arclength.parameter_max = 0.3;
  os.arclength.max_step = 0.05;
  return os;
}

// The flip of the collocation orbits, located to 1e-13 in gamma by the Illinois method on
// det(M + I) at fixed gamma (correct_periodic_orbit and its periodic-Schur multipliers), in the
// bracket where the collocation family's test function changes sign.
cont::PeriodicOrbit collocation_flip(const cont::VectorField& duffing,
                                     const cont::OrbitBranch& collocation) {
  std::size_t after = 0;
  while (after < collocation.orbits.size() &&
         flip_test(collocation.orbits[after].floquet.values) > 0)
    ++after;
  if (after == 0 || after == collocation.orbits.size()) {
    ADD_FAILURE() << "no sign change of det(M + I) on the collocation family";
    return collocation.orbits.front();
  }
  cont::PeriodicOrbit orbit = collocation.orbits[after];
  double lo = collocation.orbits[after - 1].parameters[3], hi = orbit.parameters[3];
  double flo = flip_test(collocation.orbits[after - 1].floquet.values);
  double fhi = flip_test(orbit.floquet.values);
  int side = 0;
  for (int it = 0; it < 100 && hi - lo > 1e-13; ++it) {
    const double g = (lo * fhi - hi * flo) / (fhi - flo);
    orbit.parameters[3] = g;
    orbit = cont::correct_periodic_orbit(duffing, orbit);
    const double f = flip_test(orbit.floquet.values);
    if ((f > 0) == (flo > 0)) {
      lo = g, flo = f;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      hi = g, fhi = f;
      if (side == +1) flo *= 0.5;
      side = +1;
    }
  }
  return orbit;
}

TEST(PeriodDoubling, ForcedDuffingFlipByShootingAgreesWithCollocation) {
  // x'' + 0.3 x' - x + x^3 = gamma cos(1.2 t): the period-1 orbit in the right well, continued in
  // gamma from rest, period-doubles near gamma = 0.27 (Holmes 1979). At the flip the multipliers
  // are -1 and -exp(-delta T) (Liouville: mu_1 mu_2 = exp(-delta T)).
  cont::testbed::Duffing duffing;
  const Vec p = duffing.parameters().defaults();
  const double delta = p[0], T = duffing.forcing_period(p).value();
  const auto shooting = cont::continue_shooting_orbits(duffing, duffing_rest(duffing, p), 3,
                                                       duffing_continuation(), adams(4, 1e-12));
  const auto collocation =
      cont::continue_periodic_orbits(duffing, duffing_rest(duffing, p), 3, duffing_continuation());
  double gamma[2];
  int i = 0;
  for (const auto* family : {&shooting, &collocation}) {
    const auto pd = family->special(cont::PointType::PeriodDoubling);
    ASSERT_EQ(pd.size(), 1u) << family->kind << ": " << family->stop_reason;
    const auto& flip = pd[0].point(*family);
    EXPECT_NEAR(flip.eigenvalues[0].real(), -1.0, 1e-9) << family->kind;
    EXPECT_NEAR(flip.eigenvalues[1].real(), -std::exp(-delta * T), 1e-9) << family->kind;
    gamma[i++] = flip.p[3];
  }
  // The continuation's location against the flip of the collocation orbits at fixed gamma.
  const double gamma_fixed = collocation_flip(duffing, collocation).parameters[3];
  std::printf(
      "[ shooting ] Duffing period doubling: gamma_PD shooting %.12f, collocation (NTST 40, "
      "NCOL 4) %.12f, difference %.2e; collocation at fixed gamma %.12f\n",
      gamma[0], gamma[1], gamma[0] - gamma[1], gamma_fixed);
  EXPECT_NEAR(gamma[0], gamma[1], 1e-7);
  EXPECT_NEAR(gamma[1], gamma_fixed, 1e-9);
  // The two methods' orbits at the flip coincide too.
  const auto& x_shooting = shooting.special(cont::PointType::PeriodDoubling)[0].point(shooting).x;
  const auto& x_collocation =
      collocation.special(cont::PointType::PeriodDoubling)[0].point(collocation).x;
  EXPECT_LT((x_shooting - x_collocation).lpNorm<Eigen::Infinity>(), 1e-7);
}

}  // namespace

namespace {

// int_0^T v^2 dt of a collocation orbit by Gauss quadrature on its polynomials.
double integral_of_v_squared(const cont::PeriodicOrbit& o) {
  const auto& mesh = o.mesh;
  const int m = mesh.degree();
  double sum = 0;
  for (int j = 0; j < mesh.intervals(); ++j) {
    const cont::Mat X = o.values.middleCols(j * m, m + 1) * mesh.basis_at_gauss().transpose();
    for (int k = 0; k < m; ++k) sum += mesh.width(j) * mesh.gauss().weights[k] * X(1, k) * X(1, k);
  }
  return o.period * sum;
}

cont::OrbitSettings towards_the_threshold() {
  cont::OrbitSettings os;
  os.arclength.direction = -1;  // g decreasing
  os.arclength.max_step = 0.5;
  os.arclength.max_points = 200;
  // g - g_c ~ exp(-lambda_u T) with lambda_u ~ 0.9 at the saddle: at T = 30, g is g_c to ~1e-11.
  os.max_period = 30.0;
  return os;
}

// The rotation at torque g = 6 a (mean speed ~ g / a = 6) from a simulation started spinning.
cont::PeriodicOrbit fast_rotation(const cont::VectorField& pendulum, double a) {
  Vec p(2), x0(2);
  p << a, 6 * a;
  x0 << 0.0, 6.0;
  cont::TimeSeriesStartSettings ts;
  ts.transient = 20 / a;  // the rotation attracts at rate ~a
  ts.integrator.method = cont::IntegrationMethod::Adams;
  return cont::periodic_orbit_from_simulation(pendulum, p, x0, ts);
}

TEST(Rotations, PendulumPeriodBlowsUpAtTheHeteroclinicThresholdByBothMethods) {
  // x'' + a x' + sin x = g, x an angle: rotations x(T) = x(0) + 2 pi, continued down in g until
  // the period exceeds 30, where g is the heteroclinic threshold g_c(a) to ~1e-11.
  cont::testbed::Pendulum pendulum;
  const double a = 0.2;
  const cont::PeriodicOrbit start = fast_rotation(pendulum, a);
  ASSERT_NEAR(start.shift[0], 2 * kPi, 1e-14);
  const auto collocation =
      cont::continue_periodic_orbits(pendulum, start, 1, towards_the_threshold());
  const auto shooting =
      cont::continue_shooting_orbits(pendulum, start, 1, towards_the_threshold(), adams(6, 1e-11));
  // Near g_c the family is vertical in g and g is fixed only as well as the corrector's residual
  // (1e-10 relative to |x| ~ 2 pi) fixes it, O(1) sensitivity: ~1e-11 observed for collocation,
  // up to ~5e-10 for shooting, whose residual also carries the integration error amplified by
  // the saddle passage.
  const std::pair<const cont::OrbitBranch*, double> families[] = {{&collocation, 1e-10},
                                                                  {&shooting, 2e-9}};
  for (const auto& [family, g_tolerance] : families) {
    ASSERT_GT(family->orbits.back().period, 30.0) << family->stop_reason;
    // Monotone: the period grows as g falls.
    for (std::size_t i = 1; i < family->orbits.size(); ++i) {
      EXPECT_GT(family->orbits[i].period, family->orbits[i - 1].period) << family->kind;
      EXPECT_LT(family->orbits[i].parameters[1], family->orbits[i - 1].parameters[1] + g_tolerance)
          << family->kind << ", T = " << family->orbits[i].period;
    }
    for (const auto& o : family->orbits) EXPECT_EQ(o.shift[0], 2 * kPi);
  }
  // Energy balance of every rotation, d/dt (v^2/2 - cos x) = v (g - a v) over one period:
  // 2 pi g = a int_0^T v^2 dt.
  double worst_balance = 0;
  for (const auto& o : collocation.orbits)
    worst_balance =
        std::max(worst_balance, std::abs(a * integral_of_v_squared(o) - 2 * kPi * o.parameters[1]) /
                                    (2 * kPi * o.parameters[1]));
  EXPECT_LT(worst_balance, 1e-9);
  // Both methods, orbit by orbit: the collocation orbit at each shooting orbit's g, while the
  // period is a well-conditioned function of g (dT/dg ~ 1 / (lambda (g - g_c)) amplifies the
  // corrector's 1e-10 by ~100 at T = 9 already).
  double worst_period = 0;
  for (const auto& s : shooting.orbits) {
    if (s.period > 5) break;
    // On a mesh adapted to this orbit (the shooting orbits are sampled on the start's mesh).
    const auto c = cont::correct_periodic_orbit(
        pendulum, cont::adapt_mesh(cont::correct_periodic_orbit(pendulum, s)));
    worst_period = std::max(worst_period, std::abs(c.period - s.period) / s.period);
  }
  EXPECT_LT(worst_period, 1e-8);
  const double gc_collocation = collocation.orbits.back().parameters[1];
  const double gc_shooting = shooting.orbits.back().parameters[1];
  std::printf(
      "[ shooting ] pendulum a = %.2f: g_c collocation %.12f (T = %.1f), shooting %.12f "
      "(T = %.1f), difference %.1e; Melnikov 4a/pi = %.12f; max period difference %.1e "
      "(T <= 5); energy balance %.1e\n",
      a, gc_collocation, collocation.orbits.back().period, gc_shooting,
      shooting.orbits.back().period, gc_collocation - gc_shooting, 4 * a / kPi, worst_period,
      worst_balance);
  EXPECT_NEAR(gc_collocation, gc_shooting, 1e-8);
}

TEST(Rotations, PendulumThresholdApproachesMelnikovAtSecondOrder) {
  // g_c(a) is odd in a ((t, x, a, g) -> (-t, -x, -a, -g) maps rotations to rotations), so
  // g_c / (4 a / pi) = 1 - c a^2 + O(a^4): the Melnikov value is exact to first order and the
  // relative deviation falls by 4 per halving of a.
  cont::testbed::Pendulum pendulum;
  std::vector<double> deviation;
  for (double a : {0.05, 0.1, 0.2}) {
    auto os = towards_the_threshold();
    os.compute_floquet = false;
    const auto family = cont::continue_periodic_orbits(pendulum, fast_rotation(pendulum, a), 1, os);
    ASSERT_GT(family.orbits.back().period, 30.0) << family.stop_reason;
    const double gc = family.orbits.back().parameters[1];
    const double ratio = gc / (4 * a / kPi);
    deviation.push_back((1 - ratio) / (a * a));
    std::printf(
        "[ shooting ] pendulum a = %.2f: g_c = %.12f, g_c / (4a/pi) = %.8f, (1 - ratio) / "
        "a^2 = %.5f\n",
        a, gc, ratio, deviation.back());
    EXPECT_LT(ratio, 1.0);
  }
  for (std::size_t k = 1; k < deviation.size(); ++k)
    EXPECT_NEAR(deviation[k] / deviation[0], 1.0, 0.01);
}

}  // namespace

namespace {

// Bautin-type normal form r' = r (mu + 2 r^2 - r^4), theta' = omega in Cartesian coordinates:
// circles r^2 = 1 +- sqrt(1 + mu) of period 2 pi / omega, meeting in a fold of cycles at
// mu = -1, r = 1, where the radial multiplier exp(T d/dr[r (mu + 2 r^2 - r^4)]) = exp(0) = 1.
class FoldOfCycles final : public cont::AutoDiffVectorField<FoldOfCycles> {
 public:
  std::string name() const override { return "fold-of-cycles normal form"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return parameters_; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    const S r2 = x[0] * x[0] + x[1] * x[1];
    const S g = p[0] + 2.0 * r2 - r2 * r2;
    f[0] = g * x[0] - p[1] * x[1];
    f[1] = g * x[1] + p[1] * x[0];
  }

 private:
  cont::Parameters parameters_{{"mu", -0.5, "-", "unfolding parameter"},
                               {"omega", 1.0, "rad/s", "angular frequency"}};
};

// A Stuart-Landau oscillator (x, y) beside a second one (u, v) at its origin:
// u' = sigma u - omega2 v - u |w|^2, v' = omega2 u + sigma v - v |w|^2. The circle
// x^2 + y^2 = mu, w = 0 has multipliers 1, exp(-2 mu T) and exp((sigma +- i omega2) T): a
// Neimark-Sacker point at sigma = 0 with rotation angle omega2 T (mod 2 pi).
class TorusNormalForm final : public cont::AutoDiffVectorField<TorusNormalForm> {
 public:
  std::string name() const override { return "torus normal form"; }
  int dim() const override { return 4; }
  const cont::Parameters& parameters() const override { return parameters_; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    const S r2 = x[0] * x[0] + x[1] * x[1], w2 = x[2] * x[2] + x[3] * x[3];
    f[0] = p[0] * x[0] - x[1] - x[0] * r2;
    f[1] = x[0] + p[0] * x[1] - x[1] * r2;
    f[2] = p[1] * x[2] - p[2] * x[3] - x[2] * w2;
    f[3] = p[2] * x[2] + p[1] * x[3] - x[3] * w2;
  }

 private:
  cont::Parameters parameters_{{"mu", 0.5, "1/s", "growth rate of the first oscillator"},
                               {"sigma", -0.3, "1/s", "growth rate of the second oscillator"},
                               {"omega2", std::sqrt(2.0), "rad/s", "its angular frequency"}};
};

cont::PeriodicOrbit circle(double radius, double period, const Vec& p, int dim) {
  cont::PeriodicOrbit o;
  o.mesh = cont::CollocationMesh(20, 4);
  o.values = cont::Mat::Zero(dim, o.mesh.points());
  for (int k = 0; k < o.mesh.points(); ++k) {
    const double a = 2 * kPi * o.mesh.time(k);
    o.values(0, k) = radius * std::cos(a);
    o.values(1, k) = radius * std::sin(a);
  }
  o.period = period;
  o.parameters = p;
  o.shift = Vec::Zero(dim);
  return o;
}

TEST(FoldOfCycles, LocatedAtTheClosedFormByShootingAndCollocation) {
  FoldOfCycles field;
  Vec p(2);
  p << -0.9, 1.0;
  const auto start = circle(std::sqrt(1 + std::sqrt(0.1)), 2 * kPi, p, 2);  // the stable circle
  cont::OrbitSettings os;
  os.arclength.direction = -1;
  os.arclength.max_step = 0.1;
  os.arclength.parameter_min = -2.0;
  os.arclength.max_points = 20;
  const auto shooting = cont::continue_shooting_orbits(field, start, 0, os, adams(4, 1e-12));
  const auto collocation = cont::continue_periodic_orbits(field, start, 0, os);
  for (const auto* family : {&shooting, &collocation}) {
    const auto lpc = family->special(cont::PointType::Fold);
    ASSERT_EQ(lpc.size(), 1u) << family->kind;
    const auto& fold = lpc[0].point(*family);
    std::printf(
        "[ shooting ] fold of cycles (%s): mu = %.12f (exact -1), r = %.10f, "
        "multipliers %.8f %.8f\n",
        family->kind.c_str(), fold.p[0], fold.x.norm(), fold.eigenvalues[0].real(),
        fold.eigenvalues[1].real());
    EXPECT_NEAR(fold.p[0], -1.0, 1e-9) << family->kind;
    // At distance d = |mu + 1| from the fold r^2 = 1 +- sqrt(d) and the radial multiplier is
    // exp(-+4 sqrt(d) T (1 +- sqrt(d))): both are only sqrt(d)-close to their fold values.
    const double root = std::sqrt(std::abs(fold.p[0] + 1.0));
    EXPECT_NEAR(fold.x.norm(), 1.0, root + 1e-9) << family->kind;
    EXPECT_NEAR(std::abs(fold.eigenvalues[1]), 1.0, 5 * root * 2 * kPi + 1e-9) << family->kind;
    // Past the fold: the inner, unstable circles r^2 = 1 - sqrt(1 + mu).
    EXPECT_EQ(family->points.back().unstable, 1) << family->kind;
  }
}

TEST(NeimarkSacker, LocatedAtTheClosedFormByShootingAndCollocation) {
  TorusNormalForm field;
  const double mu = 0.5, omega2 = std::sqrt(2.0), T = 2 * kPi;
  Vec p(3);
  p << mu, -0.3, omega2;
  const auto start = circle(std::sqrt(mu), T, p, 4);
  cont::OrbitSettings os;
  os.arclength.max_step = 0.1;
  os.arclength.parameter_max = 0.3;
  const auto shooting = cont::continue_shooting_orbits(field, start, 1, os, adams(4, 1e-12));
  const auto collocation = cont::continue_periodic_orbits(field, start, 1, os);
  const double angle = std::remainder(omega2 * T, 2 * kPi);
  for (const auto* family : {&shooting, &collocation}) {
    const auto ns = family->special(cont::PointType::NeimarkSacker);
    ASSERT_EQ(ns.size(), 1u) << family->kind;
    const auto& torus = ns[0].point(*family);
    std::printf(
        "[ shooting ] Neimark-Sacker (%s): sigma = %.3e (exact 0), rotation angle "
        "%.10f (exact %.10f)\n",
        family->kind.c_str(), torus.p[1], ns[0].data.at("rotation_angle"), angle);
    EXPECT_NEAR(torus.p[1], 0.0, 1e-9) << family->kind;
    EXPECT_NEAR(std::abs(ns[0].data.at("rotation_angle")), std::abs(angle), 1e-8);
    EXPECT_EQ(family->points.back().unstable, 2) << family->kind;
  }
}

}  // namespace
