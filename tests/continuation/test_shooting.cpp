// Periodic orbits by multiple shooting: closed-form orbits and multipliers, the exact Jacobian
// against finite differences, Floquet multipliers by periodic Schur and by eig(product), and the
// agreement with collocation (periods, multipliers) on the Stuart-Landau family and on Lorenz
// orbits of moderate period.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/integrate/integrator.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/periodic/shooting_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

// A distorted circle: a guess that is not an orbit.
cont::PeriodicOrbit circle_guess(double radius, double period, const Vec& p, double distortion) {
  cont::PeriodicOrbit o;
  o.mesh = cont::CollocationMesh(20, 4);
  o.values.resize(2, o.mesh.points());
  for (int k = 0; k < o.mesh.points(); ++k) {
    const double a = 2 * kPi * o.mesh.time(k);
    const double r = radius * (1 + distortion * std::sin(3 * a));
    o.values.col(k) << r * std::cos(a + 0.1), r * std::sin(a + 0.1);
  }
  o.period = period * (1 + distortion);
  o.parameters = p;
  o.shift = Vec::Zero(2);
  return o;
}

TEST(Shooting, StuartLandauOrbitPeriodAndMultipliersInClosedForm) {
  // r = sqrt(mu), T = 2 pi / omega, multipliers 1 and exp(-2 mu T).
  const double mu = 0.7, omega = 1.3;
  cont::testbed::StuartLandau sl;
  Vec p(2);
  p << mu, omega;
  const double T = 2 * kPi / omega;
  cont::ShootingSettings shooting;
  shooting.segments = 6;
  const auto orbit = cont::correct_shooting_orbit(sl, circle_guess(0.9, T, p, 0.05), shooting);
  EXPECT_NEAR(orbit.period, T, 1e-9);
  for (int k = 0; k < orbit.mesh.points(); ++k)
    EXPECT_NEAR(orbit.values.col(k).norm(), std::sqrt(mu), 1e-9);
  const auto& f = orbit.floquet;
  ASSERT_EQ(f.values.size(), 2);
  EXPECT_LT(f.trivial_error, 1e-9);
  EXPECT_NEAR(f.values[1].real(), std::exp(-2 * mu * T), 1e-9);
  EXPECT_EQ(f.values[1].imag(), 0.0);
  EXPECT_EQ(f.unstable, 0);
}

TEST(Shooting, JacobianIsTheDerivativeOfTheResidual) {
  // Exact Jacobian (variational equations) against central differences of the residual, for an
  // autonomous orbit with T and a free parameter, and for a forced orbit whose period follows
  // the free parameter omega (d phi / dT has the start-time term there).
  const auto check = [](const cont::VectorField& field, const cont::PeriodicOrbit& orbit,
                        std::vector<int> free, const char* what) {
    cont::ShootingSettings s;
    s.segments = 3;
    s.integrator.rtol = 1e-13;
    s.integrator.atol = 1e-14;
    const cont::MultipleShootingProblem problem(field, orbit, free, 1, s);
    Vec u = problem.pack(orbit);
    u.head(problem.state_unknowns()).array() += 0.01;  // off the solution: all terms matter
    cont::Mat J;
    problem.jacobian(u, J);
    cont::Mat fd(J.rows(), J.cols());
    for (int c = 0; c < J.cols(); ++c) {
      const double h = 1e-5 * std::max(1.0, std::abs(u[c]));
      Vec up = u, um = u, rp, rm;
      up[c] += h;
      um[c] -= h;
      problem.residual(up, rp);
      problem.residual(um, rm);
      fd.col(c) = (rp - rm) / (2 * h);
    }
    EXPECT_LT((J - fd).lpNorm<Eigen::Infinity>(), 1e-6 * std::max(1.0, J.lpNorm<Eigen::Infinity>()))
        << what << "\nJ =\n"
        << J << "\nFD =\n"
        << fd;
  };
  cont::testbed::StuartLandau sl;
  Vec p(2);
  p << 0.5, 1.0;
  check(sl, circle_guess(0.7, 2 * kPi, p, 0.0), {0, 1}, "Stuart-Landau (mu, omega free)");

  cont::testbed::Duffing duffing;
  Vec q = duffing.parameters().defaults();
  q[3] = 0.1;  // gamma
  cont::PeriodicOrbit forced = circle_guess(0.3, 2 * kPi / q[4], q, 0.0);
  forced.values.row(0).array() += 1.0;
  check(duffing, forced, {3, 4}, "Duffing (gamma, omega free; T = 2 pi / omega)");
}

}  // namespace

namespace {

// Non-stiff textbook models: Adams reaches tight tolerances in far fewer steps than BDF.
cont::ShootingSettings adams(int segments, double rtol = 1e-11) {
  cont::ShootingSettings s;
  s.segments = segments;
  s.integrator.method = cont::IntegrationMethod::Adams;
  s.integrator.rtol = rtol;
  s.integrator.atol = 0.1 * rtol;
  return s;
}

TEST(Shooting, PeriodicSchurAndFormedProductAgreeAndSchurKeepsTinyMultipliers) {
  // exp(-2 mu T) for mu = 3, T = 2 pi: 4e-17, below the rounding of the formed product's
  // entries (~1e-16 |M|): eig(product) loses it, the periodic Schur form keeps it.
  cont::testbed::StuartLandau sl;
  for (double mu : {0.4, 3.0}) {
    Vec p(2);
    p << mu, 1.0;
    const double T = 2 * kPi;
    auto s = adams(8, 1e-12);
    const cont::MultipleShootingProblem problem(sl, circle_guess(std::sqrt(mu), T, p, 0.0), {}, 1,
                                                s);
    const Vec u = problem.pack(circle_guess(std::sqrt(mu), T, p, 0.0));
    const auto schur =
        cont::shooting_multipliers(problem, u, cont::ShootingFloquetMethod::PeriodicSchur);
    const auto eig =
        cont::shooting_multipliers(problem, u, cont::ShootingFloquetMethod::MonodromyEigenvalues);
    const double exact = std::exp(-2 * mu * T);
    std::printf("[ shooting ] mu = %.1f: exp(-2 mu T) = %.6e, periodic Schur %.6e, eig %.6e\n", mu,
                exact, std::abs(schur.values[1]), std::abs(eig.values[1]));
    EXPECT_LT(schur.trivial_error, 1e-9);
    EXPECT_LT(eig.trivial_error, 1e-9);
    // The nontrivial multiplier: relative accuracy from periodic Schur at both mu ...
    EXPECT_NEAR(std::abs(schur.values[1]) / exact, 1.0, 1e-6) << "mu = " << mu;
    EXPECT_NEAR(schur.log_modulus[1], -2 * mu * T, 1e-6);
    // ... from the formed product only while it is far above eps |M|.
    if (mu < 1) {
      EXPECT_NEAR(std::abs(eig.values[1]) / exact, 1.0, 1e-6);
    }
  }
}

TEST(Shooting, StuartLandauFamilyAgreesWithTheClosedFormAndWithCollocation) {
  cont::testbed::StuartLandau sl;
  const double omega = 1.3;
  Vec p(2);
  p << 0.1, omega;
  const double T = 2 * kPi / omega;
  cont::OrbitSettings os;
  os.arclength.parameter_max = 1.0;
  os.arclength.max_step = 0.2;
  const auto guess = circle_guess(std::sqrt(0.1), T, p, 0.0);
  const auto shooting = cont::continue_shooting_orbits(sl, guess, 0, os, adams(6));
  const auto collocation = cont::continue_periodic_orbits(sl, guess, 0, os);
  ASSERT_GT(shooting.orbits.size(), 5u);
  EXPECT_NEAR(shooting.orbits.back().parameters[0], 1.0, 1e-12);
  double worst = 0;
  for (const auto& o : shooting.orbits) {
    const double mu = o.parameters[0];
    EXPECT_NEAR(o.period, T, 1e-9);
    for (int k = 0; k < o.mesh.points(); ++k)
      EXPECT_NEAR(o.values.col(k).norm(), std::sqrt(mu), 1e-9);
    EXPECT_NEAR(o.floquet.values[1].real(), std::exp(-2 * mu * T), 1e-9);
    EXPECT_LT(o.floquet.trivial_error, 1e-9);
    // The collocation orbit at the same mu (Newton from the shooting orbit).
    const auto c = cont::correct_periodic_orbit(sl, o.remeshed(cont::CollocationMesh(30, 5)));
    for (int k = 0; k < 2; ++k)
      worst = std::max(worst, std::abs(c.floquet.values[k] - o.floquet.values[k]));
    EXPECT_NEAR(c.period, o.period, 1e-9);
  }
  std::printf(
      "[ shooting ] Stuart-Landau family, %zu orbits (collocation: %zu): max |mu_shoot - "
      "mu_coll| = %.2e\n",
      shooting.orbits.size(), collocation.orbits.size(), worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(shooting.special(cont::PointType::PeriodDoubling).size(), 0u);
  EXPECT_EQ(shooting.special(cont::PointType::Fold).size(), 0u);
}

TEST(Shooting, LorenzOrbitsOfModeratePeriodAgreeWithCollocation) {
  // The family born at the Hopf point rho = 470/19, up to T = 2 (beyond, eig of the monodromy
  // is ill conditioned near the homoclinic limit, see test_periodic.cpp): periods and the two
  // leading multipliers (the unstable one and the trivial one) by both methods.
  cont::testbed::Lorenz lorenz;
  const double sigma = 10.0, beta = 8.0 / 3.0;
  Vec p(3);
  p << sigma, 0.5, beta;
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = 0;
  es.arclength.parameter_max = 30;
  es.arclength.max_step = 0.5;
  const auto origin = cont::continue_equilibria(lorenz, Vec::Zero(3), p, 1, es);
  const auto branch =
      cont::switch_branch(lorenz, origin, origin.special(cont::PointType::BranchPoint)[0], es);
  const auto hopf = branch.special(cont::PointType::Hopf);
  ASSERT_EQ(hopf.size(), 1u);
  cont::OrbitSettings os;
  os.arclength.parameter_min = 10.0;
  os.arclength.max_step = 2.0;
  os.max_period = 2.0;
  const auto family =
      cont::continue_orbits_from_hopf(lorenz, branch, hopf[0], cont::CollocationMesh(60, 4), os);
  int compared = 0;
  double worst_period = 0, worst_multiplier = 0;
  for (std::size_t i = 1; i < family.orbits.size(); i += 2) {
    const auto& c = family.orbits[i];
    // Near the Hopf point the family is nearly vertical in rho (rho - rho_H = O(amplitude^2)):
    // an orbit at fixed rho is ill conditioned there (condition ~1e7 at T = 0.653), and a
    // difference of 1e-10 in rho moves it by 1e-4. Compare where the orbits are determined.
    if (c.period < 0.7) continue;
    const auto s = cont::correct_shooting_orbit(lorenz, c, adams(6, 1e-12));
    worst_period = std::max(worst_period, std::abs(s.period - c.period) / c.period);
    for (int k = 0; k < 2; ++k)
      worst_multiplier =
          std::max(worst_multiplier, std::abs(s.floquet.values[k] - c.floquet.values[k]) /
                                         std::abs(c.floquet.values[k]));
    EXPECT_LT(s.floquet.trivial_error, 1e-8) << "T = " << c.period;
    // Liouville: sum ln|mu| = int_0^T div f = -(sigma + 1 + beta) T.
    EXPECT_NEAR(s.floquet.log_modulus.sum(), -(sigma + 1 + beta) * s.period, 1e-7 * s.period);
    ++compared;
  }
  std::printf(
      "[ shooting ] Lorenz, %d orbits with T <= 2: max relative period difference %.2e, "
      "max relative multiplier difference %.2e\n",
      compared, worst_period, worst_multiplier);
  EXPECT_GE(compared, 5);
  EXPECT_LT(worst_period, 1e-9);
  EXPECT_LT(worst_multiplier, 1e-6);
}

TEST(Shooting, BrusselatorTrivialMultiplierStaysAtOneAlongTheFamily) {
  // A smooth autonomous family (from the Hopf point B = 1 + A^2 = 2 to B = 3): the trivial
  // multiplier is 1 to 1e-9 by collocation (periodic Schur on the collocation Jacobian) and by
  // shooting (periodic Schur on the segment monodromies, whose accuracy is that of the
  // sensitivities: rtol = 1e-12 for 1e-9).
  cont::testbed::Brusselator bru;
  Vec p(2), x0(2);
  p << 1.0, 1.5;
  x0 << 1.0, 1.5;
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = 1.0;
  es.arclength.parameter_max = 3.0;
  const auto eq = cont::continue_equilibria(bru, x0, p, 1, es);
  cont::OrbitSettings os;
  os.arclength.parameter_max = 3.0;
  os.arclength.max_step = 0.2;
  const auto collocation = cont::continue_orbits_from_hopf(
      bru, eq, eq.special(cont::PointType::Hopf)[0], cont::CollocationMesh(40, 4), os);
  ASSERT_NEAR(collocation.orbits.back().parameters[1], 3.0, 1e-12);
  double worst_c = 0;
  for (std::size_t i = 1; i < collocation.orbits.size(); ++i)
    worst_c = std::max(worst_c, collocation.orbits[i].floquet.trivial_error);
  // Shooting from an orbit of the family, continued over the same range.
  const auto& mid = collocation.orbits[collocation.orbits.size() / 3];
  os.arclength.parameter_min = mid.parameters[1] - 0.3;
  const auto shooting = cont::continue_shooting_orbits(bru, mid, 1, os, adams(6, 1e-12));
  double worst_s = 0;
  for (const auto& o : shooting.orbits) worst_s = std::max(worst_s, o.floquet.trivial_error);
  std::printf(
      "[ shooting ] Brusselator, B up to 3: max trivial-multiplier error collocation "
      "%.2e (%zu orbits), shooting %.2e (%zu orbits)\n",
      worst_c, collocation.orbits.size(), worst_s, shooting.orbits.size());
  EXPECT_LT(worst_c, 1e-9);
  EXPECT_LT(worst_s, 1e-9);
  EXPECT_NEAR(shooting.orbits.back().parameters[1], 3.0, 1e-12);
}

}  // namespace
