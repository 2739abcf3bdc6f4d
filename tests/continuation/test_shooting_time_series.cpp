// Periodic orbits started from a time series (periodic_orbit_from_simulation): the attractor is
// recovered and converged, checked against closed forms and against orbits computed without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/periodic/from_time_series.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/periodic/shooting_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

cont::TimeSeriesStartSettings adams() {
  cont::TimeSeriesStartSettings s;
  s.integrator.method = cont::IntegrationMethod::Adams;  // non-stiff test systems
  s.transient_integrator.method = cont::IntegrationMethod::Adams;
  return s;
}

TEST(TimeSeriesStart, RecoversTheStuartLandauCircle) {
  const double mu = 0.5, omega = 1.3;
  cont::testbed::StuartLandau sl;
  Vec p(2), x0(2);
  p << mu, omega;
  x0 << 0.05, 0.0;  // near the unstable focus
  cont::TimeSeriesStartReport report;
  const auto orbit = cont::periodic_orbit_from_simulation(sl, p, x0, adams(), &report);
  const double T = 2 * kPi / omega;
  std::printf(
      "[ shooting ] Stuart-Landau from a time series: %s section, %d crossings, period "
      "estimate %.10f, converged %.12f (exact %.12f)\n",
      report.section.c_str(), report.crossings, report.period_estimate, orbit.period, T);
  EXPECT_EQ(report.section, "hyperplane");
  EXPECT_EQ(report.multiplicity, 1);
  EXPECT_NEAR(report.period_estimate, T, 1e-6 * T);
  EXPECT_NEAR(orbit.period, T, 1e-10);
  for (int k = 0; k < orbit.mesh.points(); ++k)
    EXPECT_NEAR(orbit.values.col(k).norm(), std::sqrt(mu), 1e-10);
  EXPECT_NEAR(orbit.floquet.values[1].real(), std::exp(-2 * mu * T), 1e-10);
  EXPECT_LT(orbit.floquet.trivial_error, 1e-10);
}

TEST(TimeSeriesStart, RecoversTheBrusselatorLimitCycleOfTheHopfFamily) {
  // The reference: the collocation family born at the Hopf point B = 1 + A^2 = 2, at B = 2.5.
  cont::testbed::Brusselator bru;
  Vec p(2), x0(2);
  p << 1.0, 1.5;
  x0 << 1.0, 1.5;
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = 1.0;
  es.arclength.parameter_max = 3.0;
  const auto eq = cont::continue_equilibria(bru, x0, p, 1, es);
  cont::OrbitSettings os;
  os.arclength.parameter_max = 2.5;
  os.arclength.max_step = 0.2;
  const auto family = cont::continue_orbits_from_hopf(bru, eq, eq.special(cont::PointType::Hopf)[0],
                                                      cont::CollocationMesh(40, 4), os);
  const auto& reference = family.orbits.back();
  ASSERT_NEAR(reference.parameters[1], 2.5, 1e-12);

  p[1] = 2.5;
  x0 << 1.0, 1.0;
  const auto orbit = cont::periodic_orbit_from_simulation(bru, p, x0, adams());
  std::printf(
      "[ shooting ] Brusselator from a time series: T = %.12f, Hopf family T = %.12f, "
      "multipliers %.3e / %.3e\n",
      orbit.period, reference.period, orbit.floquet.values[1].real(),
      reference.floquet.values[1].real());
  EXPECT_NEAR(orbit.period, reference.period, 1e-8);
  EXPECT_NEAR(orbit.floquet.values[1].real(), reference.floquet.values[1].real(), 1e-9);
  EXPECT_LT(orbit.floquet.trivial_error, 1e-9);
  // The same closed curve: the points of one orbit lie on the other. Distance to the
  // reference's polynomial pieces: the nearest of 2000 samples, refined by golden section.
  double worst = 0;
  for (int k = 0; k < orbit.mesh.points(); k += 3) {
    const Vec x = orbit.values.col(k);
    auto distance = [&](double tau) { return (reference(tau) - x).norm(); };
    int nearest = 0;
    for (int i = 1; i <= 2000; ++i)
      if (distance(i / 2000.0) < distance(nearest / 2000.0)) nearest = i;
    double lo = std::max(0.0, (nearest - 1) / 2000.0), hi = std::min(1.0, (nearest + 1) / 2000.0);
    const double r = 0.5 * (std::sqrt(5.0) - 1);
    for (int it = 0; it < 80; ++it) {
      const double m1 = hi - r * (hi - lo), m2 = lo + r * (hi - lo);
      if (distance(m1) < distance(m2))
        hi = m2;
      else
        lo = m1;
    }
    worst = std::max(worst, distance(0.5 * (lo + hi)));
  }
  std::printf(
      "[ shooting ] Brusselator: largest distance of the time-series orbit from the Hopf "
      "family's orbit %.2e\n",
      worst);
  // Between representation points a collocation polynomial is accurate to O(h^(NCOL+1)) only
  // (~1e-6 here, see test_shooting_convergence.cpp), not to the superconvergent O(h^(2 NCOL)).
  EXPECT_LT(worst, 1e-6);
}

TEST(TimeSeriesStart, RecoversAPendulumRotation) {
  // g > 1: no equilibria, the rotation is the attractor; the period is read off the advance of
  // the angle by 2 pi.
  cont::testbed::Pendulum pendulum;
  const double a = 0.2, g = 1.2;
  Vec p(2), x0(2);
  p << a, g;
  x0 << 0.0, 0.0;
  cont::TimeSeriesStartReport report;
  const auto orbit = cont::periodic_orbit_from_simulation(pendulum, p, x0, adams(), &report);
  EXPECT_EQ(report.section, "periodic coordinate x");
  EXPECT_EQ(orbit.shift[0], 2 * kPi);
  EXPECT_EQ(orbit.shift[1], 0.0);
  // Energy balance over one revolution: 2 pi g = a int_0^T v^2 dt (Gauss quadrature).
  double integral = 0;
  const auto& mesh = orbit.mesh;
  for (int j = 0; j < mesh.intervals(); ++j) {
    const cont::Mat X = orbit.values.middleCols(j * mesh.degree(), mesh.degree() + 1) *
                        mesh.basis_at_gauss().transpose();
    for (int k = 0; k < mesh.degree(); ++k)
      integral += mesh.width(j) * mesh.gauss().weights[k] * X(1, k) * X(1, k);
  }
  integral *= orbit.period;
  EXPECT_NEAR(a * integral, 2 * kPi * g, 1e-10);
  // Liouville: the nontrivial multiplier is exp(-a T) (div f = -a).
  EXPECT_NEAR(orbit.floquet.values[1].real(), std::exp(-a * orbit.period), 1e-10);
  // Shooting from it converges to the same period.
  cont::ShootingSettings shooting;
  shooting.integrator.method = cont::IntegrationMethod::Adams;
  const auto s = cont::correct_shooting_orbit(pendulum, orbit, shooting);
  EXPECT_NEAR(s.period, orbit.period, 1e-9);
}

TEST(TimeSeriesStart, FindsTheSubharmonicOfTheForcedDuffingAfterItsPeriodDoubling) {
  // Below the flip at gamma = 0.26558 the forced response has the forcing period; just above,
  // the stable response has twice the forcing period (stroboscopic points alternate).
  cont::testbed::Duffing duffing;
  Vec p = duffing.parameters().defaults();
  const double Tf = duffing.forcing_period(p).value();
  Vec x0(2);
  x0 << 1.0, 0.0;
  for (const auto& [gamma, m] : {std::pair{0.25, 1}, std::pair{0.27, 2}}) {
    p[3] = gamma;
    cont::TimeSeriesStartReport report;
    const auto orbit = cont::periodic_orbit_from_simulation(duffing, p, x0, adams(), &report);
    EXPECT_EQ(report.section, "stroboscopic");
    EXPECT_EQ(report.multiplicity, m) << "gamma = " << gamma;
    EXPECT_NEAR(orbit.period, m * Tf, 1e-12 * Tf);
    EXPECT_EQ(orbit.floquet.unstable, 0);  // it is the attractor
    EXPECT_FALSE(orbit.floquet.autonomous);
    // A true period-2 response: x(T/2) differs from x(0).
    const double split = (orbit(0.5) - orbit(0.0)).norm();
    if (m == 2) {
      EXPECT_GT(split, 1e-3);
    } else {
      EXPECT_LT((orbit(1.0) - orbit(0.0)).norm(), 1e-12);
    }
  }
}

TEST(TimeSeriesStart, SaysWhatItTriedWhenThereIsNoPeriodicAttractor) {
  // A trajectory that rests on an equilibrium (pendulum below the threshold, started at rest).
  cont::testbed::Pendulum pendulum;
  Vec p(2), x0(2);
  p << 0.2, 0.5;
  x0 << 0.0, 0.0;
  try {
    cont::periodic_orbit_from_simulation(pendulum, p, x0, adams());
    FAIL() << "expected a NumericalError";
  } catch (const cont::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("equilibrium"), std::string::npos) << e.what();
  }
  // A chaotic response (forced Duffing at gamma = 0.5, Holmes 1979): no return of the
  // stroboscopic map within tolerance; the message lists transient, crossings, residuals.
  cont::testbed::Duffing duffing;
  Vec q = duffing.parameters().defaults();
  q[3] = 0.5;
  x0 << 1.0, 0.0;
  try {
    cont::periodic_orbit_from_simulation(duffing, q, x0, adams());
    FAIL() << "expected a NumericalError";
  } catch (const cont::NumericalError& e) {
    const std::string what = e.what();
    std::printf("[ shooting ] chaotic Duffing: %s\n", what.c_str());
    for (const char* word : {"no periodic attractor", "transient", "crossings", "residuals"})
      EXPECT_NE(what.find(word), std::string::npos) << word << " in: " << what;
  }
  // Bad arguments are input errors.
  cont::TimeSeriesStartSettings bad;
  bad.max_crossings = 1;
  EXPECT_THROW(cont::periodic_orbit_from_simulation(pendulum, p, x0, bad), cont::InputError);
}

}  // namespace
