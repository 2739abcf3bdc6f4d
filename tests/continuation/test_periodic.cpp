// Periodic orbits by collocation: closed-form orbits and multipliers, convergence order,
// families from Hopf points.
#include <gtest/gtest.h>

#include <cmath>

#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/integrate/integrator.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

cont::PeriodicOrbit circle_guess(double radius, double period, const Vec& p, int ntst, int ncol,
                                 double distortion) {
  cont::PeriodicOrbit o;
  o.mesh = cont::CollocationMesh(ntst, ncol);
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

TEST(GaussLegendre, IntegratesPolynomialsOfDegree2mMinus1Exactly) {
  for (int m = 1; m <= 7; ++m) {
    cont::GaussLegendre g(m);
    for (int d = 0; d < 2 * m; ++d) {
      double q = 0;
      for (int k = 0; k < m; ++k) q += g.weights[k] * std::pow(g.nodes[k], d);
      EXPECT_NEAR(q, 1.0 / (d + 1), 1e-14) << "m = " << m << ", degree " << d;
    }
  }
}

TEST(StuartLandau, OrbitPeriodAndMultipliersToTenDigits) {
  const double mu = 0.7, omega = 1.3;
  cont::testbed::StuartLandau sl;
  Vec p(2);
  p << mu, omega;
  const double T = 2 * kPi / omega;
  const auto orbit = cont::correct_periodic_orbit(sl, circle_guess(0.9, T, p, 40, 6, 0.05), {});
  EXPECT_NEAR(orbit.period, T, 1e-10);
  for (int k = 0; k < orbit.mesh.points(); ++k)
    EXPECT_NEAR(orbit.values.col(k).norm(), std::sqrt(mu), 1e-10);
  const auto& f = orbit.floquet;
  ASSERT_EQ(f.values.size(), 2);
  EXPECT_NEAR(std::abs(f.values[0] - 1.0), 0.0, 1e-10);  // trivial
  EXPECT_LT(f.trivial_error, 1e-10);
  EXPECT_NEAR(f.values[1].real(), std::exp(-2 * mu * T), 1e-10);
  EXPECT_NEAR(f.values[1].imag(), 0.0, 1e-10);
  EXPECT_EQ(f.unstable, 0);
}

TEST(StuartLandau, StronglyDampedMultiplierStaysAccurate) {
  // exp(-2 mu T) = exp(-2 * 6 * 2 pi) ~ 1e-33: a product of monodromy factors loses it; the
  // condensed pencil keeps its relative accuracy.
  const double mu = 6.0, omega = 1.0;
  cont::testbed::StuartLandau sl;
  Vec p(2);
  p << mu, omega;
  const double T = 2 * kPi / omega;
  const auto orbit = cont::correct_periodic_orbit(sl, circle_guess(2.4, T, p, 80, 6, 0.02), {});
  const double exact = std::exp(-2 * mu * T);
  EXPECT_NEAR(std::abs(orbit.floquet.values[1]) / exact, 1.0, 1e-4);
  EXPECT_LT(orbit.floquet.trivial_error, 1e-9);
}

TEST(Collocation, ConvergesAtTheExpectedOrder) {
  // Period error of the Stuart-Landau orbit is zero by symmetry; use the amplitude of a
  // non-circular orbit instead: the Brusselator limit cycle at A = 1, B = 2.5. Errors against
  // NTST = 160 fall by 2^(NCOL+1) or better per doubling (superconvergent at mesh points).
  cont::testbed::Brusselator bru;
  Vec p(2);
  p << 1.0, 2.5;
  auto solve = [&](int ntst, int ncol, const cont::PeriodicOrbit& guess) {
    return cont::correct_periodic_orbit(bru, guess.remeshed(cont::CollocationMesh(ntst, ncol)), {});
  };
  // A converged orbit to start from: continue from the Hopf point at B = 2.
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = 1.0;
  es.arclength.parameter_max = 3.0;
  Vec x0(2);
  x0 << 1.0, 1.5;
  p[1] = 1.5;
  const auto eq = cont::continue_equilibria(bru, x0, p, 1, es);
  cont::OrbitSettings os;
  os.arclength.parameter_max = 2.5;
  os.arclength.max_step = 0.2;
  const auto family = cont::continue_orbits_from_hopf(bru, eq, eq.special(cont::PointType::Hopf)[0],
                                                      cont::CollocationMesh(40, 4), os);
  ASSERT_NEAR(family.orbits.back().parameters[1], 2.5, 1e-12);
  const auto& start = family.orbits.back();
  const int ncol = 3;
  const double T_ref = solve(320, ncol, start).period;
  std::vector<double> errors;
  for (int ntst : {10, 20, 40}) errors.push_back(std::abs(solve(ntst, ncol, start).period - T_ref));
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_GT(order, ncol + 1 - 0.3) << "NTST doubled to " << (10 << k);
  }
}

TEST(StuartLandau, FamilyFromTheHopfPoint) {
  cont::testbed::StuartLandau sl;
  const double omega = 1.0;
  Vec p(2);
  p << -0.5, omega;
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = -0.5;
  es.arclength.parameter_max = 0.5;
  const auto eq = cont::continue_equilibria(sl, Vec::Zero(2), p, 0, es);
  const auto hopfs = eq.special(cont::PointType::Hopf);
  ASSERT_EQ(hopfs.size(), 1u);
  EXPECT_NEAR(hopfs[0].point(eq).p[0], 0.0, 1e-10);
  cont::OrbitSettings os;
  os.arclength.parameter_max = 1.0;
  os.arclength.max_step = 0.1;
  const auto family =
      cont::continue_orbits_from_hopf(sl, eq, hopfs[0], cont::CollocationMesh(30, 5), os);
  ASSERT_GT(family.orbits.size(), 10u);
  EXPECT_NEAR(family.orbits.back().parameters[0], 1.0, 1e-12);
  for (std::size_t i = 1; i < family.orbits.size(); ++i) {
    const auto& o = family.orbits[i];
    const double mu = o.parameters[0];
    EXPECT_NEAR(o.period, 2 * kPi / omega, 1e-9);
    EXPECT_NEAR(o.values.col(0).norm(), std::sqrt(mu), 1e-8);
    EXPECT_NEAR(std::abs(o.floquet.values[1]), std::exp(-2 * mu * o.period), 1e-8);
    EXPECT_EQ(o.floquet.unstable, 0);
  }
}

TEST(Lorenz, FamilyFromHopfGrowsPeriodTowardsTheHomoclinicExplosion) {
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
  os.arclength.max_points = 600;
  os.max_period = 100.0;
  const auto family =
      cont::continue_orbits_from_hopf(lorenz, branch, hopf[0], cont::CollocationMesh(60, 4), os);
  EXPECT_GT(family.orbits.back().period, 100.0) << family.stop_reason;
  // The period grows monotonically as rho decreases to the homoclinic explosion (Sparrow 1982:
  // rho_hom = 13.926...); near it rho is constant to the corrector tolerance.
  for (std::size_t i = 2; i < family.orbits.size(); ++i) {
    EXPECT_GT(family.orbits[i].period, family.orbits[i - 1].period - 1e-9);
    EXPECT_LT(family.orbits[i].parameters[1], family.orbits[i - 1].parameters[1] + 1e-8);
  }
  EXPECT_NEAR(family.orbits.back().parameters[1], 13.9266, 1e-3);

  // Where both methods are well conditioned (T <= 2): the trivial multiplier is 1 to 1e-8,
  // Liouville's formula sum ln|mu| = -(sigma + 1 + beta) T holds, and the two leading
  // multipliers agree with shooting (CVODES sensitivities). Beyond, the orbit leaves the saddle
  // along its unstable manifold, u'(0) and the unstable eigenvector become nearly parallel and
  // eig() of the shooting monodromy loses digits (4 % at T = 2.8), while the collocation mesh of
  // 60 intervals stops resolving the decay e^(-23 t) near the origin (Liouville off by 2e-6).
  cont::IntegratorSettings tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-12;
  tight.method = cont::IntegrationMethod::Adams;  // non-stiff: BDF (order <= 5) loses digits
  int compared = 0;
  for (const auto& o : family.orbits) {
    if (o.period > 2.0) continue;
    const auto& f = o.floquet;
    EXPECT_LT(f.trivial_error, 1e-8) << "T = " << o.period;
    const double liouville = -(sigma + 1 + beta) * o.period;
    EXPECT_NEAR(f.log_modulus.sum(), liouville, 1e-7 * std::abs(liouville));
    const cont::Integrator integrator(lorenz, o.parameters, tight);
    const auto flow = integrator.flow(0.0, o.values.col(0), o.period);
    Eigen::EigenSolver<cont::Mat> eig(flow.dx_dx0, false);
    cont::CVec shooting = eig.eigenvalues();
    std::sort(shooting.data(), shooting.data() + 3,
              [](auto a, auto b) { return std::abs(a) > std::abs(b); });
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(std::abs(shooting[k] - f.values[k]) / std::abs(f.values[k]), 0.0, 1e-6)
          << "T = " << o.period << ", multiplier " << k;
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

}  // namespace

namespace {

TEST(Floquet, PencilAndPeriodicSchurAgreeOnAModerateOrbit) {
  cont::testbed::StuartLandau sl;
  Vec p(2);
  p << 0.3, 2.0;
  const double T = 2 * kPi / 2.0;
  const auto orbit = cont::correct_periodic_orbit(sl, circle_guess(0.5, T, p, 30, 4, 0.05), {});
  const cont::CollocationPencilFloquet pencil;
  const cont::PeriodicSchurFloquet schur;
  const auto a = cont::floquet_multipliers(sl, orbit, 1, &pencil);
  const auto b = cont::floquet_multipliers(sl, orbit, 1, &schur);
  ASSERT_EQ(a.values.size(), b.values.size());
  for (Eigen::Index i = 0; i < a.values.size(); ++i)
    EXPECT_NEAR(std::abs(a.values[i] - b.values[i]), 0.0, 1e-10);
  EXPECT_NEAR(b.values[1].real(), std::exp(-2 * 0.3 * T), 1e-10);
}

TEST(Floquet, PeriodicSchurKeepsHugeAndTinyMultipliersInAProduct) {
  // Product of N rotations-with-stretch diag(e^a, e^-a) conjugated by a fixed rotation: the
  // multipliers are e^(+-N a) exactly, far beyond what a formed product can represent.
  const int N = 400;
  const double a = 2.0;
  Eigen::Matrix2d R;
  R << std::cos(0.3), -std::sin(0.3), std::sin(0.3), std::cos(0.3);
  std::vector<cont::Mat> factors;
  for (int j = 0; j < N; ++j) {
    Eigen::Matrix2d D = Eigen::Vector2d(std::exp(a), std::exp(-a)).asDiagonal();
    factors.push_back(R * D * R.transpose());
  }
  cont::CVec values;
  Vec log_modulus;
  cont::periodic_schur_multipliers(factors, values, log_modulus);
  std::vector<double> logs{log_modulus[0], log_modulus[1]};
  std::sort(logs.begin(), logs.end());
  EXPECT_NEAR(logs[1], N * a, 1e-9 * N * a);   // ln mu = +800
  EXPECT_NEAR(logs[0], -N * a, 1e-9 * N * a);  // ln mu = -800
}

}  // namespace

namespace {

TEST(Roessler, PeriodDoublingLocatedAndSwitched) {
  // Roessler with b = 2, c = 4, continued in a: Hopf of the inner equilibrium, then the
  // period-doubling cascade of its orbit.
  cont::testbed::Roessler roessler;
  Vec p(3);
  p << 0.05, 2.0, 4.0;
  const double z = (4.0 - std::sqrt(16.0 - 4 * 0.05 * 2.0)) / (2 * 0.05);
  Vec x0(3);
  x0 << 0.05 * z, -z, z;
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = 0.0;
  es.arclength.parameter_max = 0.5;
  const auto eq = cont::continue_equilibria(roessler, x0, p, 0, es);
  const auto hopf = eq.special(cont::PointType::Hopf);
  ASSERT_EQ(hopf.size(), 1u);
  cont::OrbitSettings os;
  os.arclength.parameter_max = 0.4;
  os.arclength.max_step = 0.5;
  const auto family =
      cont::continue_orbits_from_hopf(roessler, eq, hopf[0], cont::CollocationMesh(40, 4), os);
  const auto pds = family.special(cont::PointType::PeriodDoubling);
  ASSERT_EQ(pds.size(), 1u);
  const auto& at_pd = family.orbits[pds[0].index];
  // At the located point one multiplier is -1 (to the location tolerance).
  double closest = 1e9;
  for (const auto& mu : at_pd.floquet.values) closest = std::min(closest, std::abs(mu + 1.0));
  EXPECT_LT(closest, 1e-8);
  // Mesh independence of the location: twice the intervals move it by less than 1e-7.
  const auto fine =
      cont::continue_orbits_from_hopf(roessler, eq, hopf[0], cont::CollocationMesh(80, 4), os);
  const auto fine_pds = fine.special(cont::PointType::PeriodDoubling);
  ASSERT_EQ(fine_pds.size(), 1u);
  EXPECT_NEAR(fine.orbits[fine_pds[0].index].parameters[0], at_pd.parameters[0], 1e-7);

  const auto doubled = cont::switch_at_period_doubling(roessler, family, pds[0], os);
  ASSERT_GT(doubled.orbits.size(), 5u);
  EXPECT_NEAR(doubled.orbits.front().period, 2 * at_pd.period, 1e-9);
  // Off the flip point the new orbits are genuinely of period 2T: u(tau) != u(tau + 1/2),
  // the difference growing like sqrt(a - a_PD) (a pitchfork of the doubled problem).
  const auto& o = doubled.orbits[doubled.orbits.size() / 2];
  double gap = 0.0;
  for (double tau = 0.0; tau < 0.5; tau += 0.01)
    gap = std::max(gap, (o(tau) - o(tau + 0.5)).norm());
  EXPECT_GT(gap, 0.1);
  EXPECT_GT(o.parameters[0], at_pd.parameters[0]);
  // The second flip of the cascade on the doubled branch.
  const auto second = doubled.special(cont::PointType::PeriodDoubling);
  ASSERT_GE(second.size(), 2u);  // the start marker and the next flip
  const double a2 = second.back().point(doubled).p[0];
  EXPECT_GT(a2, at_pd.parameters[0] + 0.01);
  EXPECT_LT(a2, 0.4);
}

}  // namespace
