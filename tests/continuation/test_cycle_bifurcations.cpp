// Two-parameter continuation of folds of cycles and period doublings against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/periodic/cycle_bifurcations.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

TEST(FoldOfCycles, BautinNormalFormOnMuEqualsMinusEllSquaredOverFour) {
  cont::testbed::Bautin bautin;
  Vec p(3);
  p << -0.5, 1.0, 1.0;
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = -0.5;
  es.arclength.parameter_max = 0.5;
  const auto eq = cont::continue_equilibria(bautin, Vec::Zero(2), p, 0, es);
  const auto hopf = eq.special(cont::PointType::Hopf);
  ASSERT_EQ(hopf.size(), 1u);
  cont::OrbitSettings os;
  os.arclength.parameter_min = -0.5;
  os.arclength.parameter_max = 0.2;
  os.arclength.max_step = 0.1;
  // Subcritical: the small orbits exist for mu < 0.
  const auto family =
      cont::continue_orbits_from_hopf(bautin, eq, hopf[0], cont::CollocationMesh(20, 4), os);
  const auto lpc = family.special(cont::PointType::Fold);
  ASSERT_EQ(lpc.size(), 1u);
  const auto& at_fold = family.orbits[lpc[0].index];
  EXPECT_NEAR(at_fold.parameters[0], -0.25, 1e-9);
  EXPECT_NEAR(at_fold.values.col(0).squaredNorm(), 0.5, 1e-8);
  // Through the fold: the unstable small orbits turn into the stable large ones.
  EXPECT_GE(family.orbits.front().floquet.unstable + family.orbits[1].floquet.unstable, 1);
  EXPECT_EQ(family.orbits.back().floquet.unstable, 0);

  cont::CurveSettings cs;
  cs.arclength.parameter_min = 0.5;  // ell
  cs.arclength.parameter_max = 2.0;
  cs.arclength.max_step = 0.1;
  const auto curve = cont::continue_cycle_bifurcation_curve(bautin, family, lpc[0], 1, cs);
  ASSERT_GT(curve.orbits.size(), 5u);
  for (const auto& o : curve.orbits) {
    const double mu = o.parameters[0], ell = o.parameters[1];
    EXPECT_NEAR(mu, -ell * ell / 4, 1e-9);
    EXPECT_NEAR(o.values.col(0).squaredNorm(), ell / 2, 1e-8);
    EXPECT_NEAR(o.period, 2 * kPi, 1e-9);
  }
  EXPECT_NEAR(curve.orbits.back().parameters[1], 2.0, 1e-12);
}

// First Ince-Strutt tongue of y'' + (a - 2 q cos 2t) y = 0: boundaries (McLachlan 1947)
//   b1: a = 1 - q - q^2/8 + q^3/64 - q^4/1536,   a1: a = 1 + q - q^2/8 - q^3/64 - q^4/1536,
// with remainders +-11 q^5/36864.
double b1(double q) {
  return 1 - q - q * q / 8 + q * q * q / 64 - std::pow(q, 4) / 1536;
}
double a1(double q) {
  return 1 + q - q * q / 8 - q * q * q / 64 - std::pow(q, 4) / 1536;
}

TEST(PeriodDoublingCurve, MathieuTongueBoundaries) {
  cont::testbed::Mathieu mathieu;
  Vec p(4);
  p << 0.7, 0.1, 0.0, 1.0;
  // The upright solution x = 0 as a pi-periodic orbit, continued in a across the tongue.
  cont::PeriodicOrbit upright;
  upright.mesh = cont::CollocationMesh(20, 5);
  upright.values = cont::Mat::Zero(2, upright.mesh.points());
  upright.period = kPi;
  upright.parameters = p;
  upright.shift = Vec::Zero(2);
  cont::OrbitSettings os;
  os.arclength.parameter_max = 1.3;
  os.arclength.max_step = 0.05;
  // Undamped: outside the tongues the multipliers lie on the unit circle exactly (a
  // Hamiltonian system), so torus detection would only see rounding.
  os.detect_neimark_sacker = false;
  os.adapt_mesh_every = 0;
  const auto family = cont::continue_periodic_orbits(mathieu, upright, 0, os);
  const auto pds = family.special(cont::PointType::PeriodDoubling);
  ASSERT_EQ(pds.size(), 2u);
  const double q0 = 0.1, series_error = 2 * 11 * std::pow(q0, 5) / 36864;
  EXPECT_NEAR(family.orbits[pds[0].index].parameters[0], b1(q0), series_error + 1e-9);
  EXPECT_NEAR(family.orbits[pds[1].index].parameters[0], a1(q0), series_error + 1e-9);

  for (int k = 0; k < 2; ++k) {
    cont::CurveSettings cs;
    cs.arclength.parameter_min = 0.05;  // q
    cs.arclength.parameter_max = 0.2;
    cs.arclength.max_step = 0.02;
    cs.compute_stability = false;
    const auto curve = cont::continue_cycle_bifurcation_curve(
        mathieu, family, pds[static_cast<std::size_t>(k)], 1, cs);
    ASSERT_GT(curve.orbits.size(), 5u);
    for (const auto& o : curve.orbits) {
      const double a = o.parameters[0], q = o.parameters[1];
      const double remainder = 11 * std::pow(q, 5) / 36864;
      EXPECT_NEAR(a, k == 0 ? b1(q) : a1(q), 2 * remainder + 1e-9) << "q = " << q;
    }
  }
}

}  // namespace

namespace {

TEST(FloquetAccuracy, NoMultiplierBifurcationsWhereTheTrivialMultiplierIsLost) {
  // The ab family (AUTO demo ab, B = 14) from its Hopf point ends in a homoclinic orbit of a
  // saddle. Near it u(0) leaves the saddle along the unstable direction, f(u(0)) and the
  // unstable eigenvector become nearly parallel and the 2 x 2 monodromy's eigenvalues lose
  // their digits (the trivial one drifts from 1). Period doublings reported there would be
  // artefacts: none may be reported beyond the accuracy limit, and the branch says why.
  cont::testbed::ExothermicReaction ab;
  cont::Vec p = ab.parameters().defaults();
  p[1] = 14.0;
  cont::EquilibriumSettings es;
  es.arclength.parameter_max = 0.3;
  const auto equilibria = cont::continue_equilibria(ab, cont::Vec::Zero(2), p, 0, es);
  const auto hopf = equilibria.special(cont::PointType::Hopf);
  ASSERT_FALSE(hopf.empty());
  cont::OrbitSettings os;
  os.arclength.parameter_min = 0.0;
  os.arclength.parameter_max = 0.3;
  os.arclength.initial_step = 0.01;
  os.arclength.max_step = 0.5;
  os.max_period = 100.0;  // without the guard, a spurious PD at T = 95.7
  const auto family =
      cont::continue_orbits_from_hopf(ab, equilibria, hopf[0], cont::CollocationMesh(40, 4), os);
  ASSERT_GT(family.orbits.back().period, 100.0) << family.stop_reason;
  bool lost = false;
  for (const auto& o : family.orbits) lost = lost || o.floquet.trivial_error > os.floquet_tolerance;
  ASSERT_TRUE(lost) << "the family no longer reaches the ill-conditioned orbits";
  ASSERT_EQ(family.warnings.size(), 1u);
  EXPECT_NE(family.warnings[0].find("Floquet multipliers inaccurate"), std::string::npos);
  for (const auto& sp : family.special_points) {
    if (sp.type != cont::PointType::PeriodDoubling && sp.type != cont::PointType::NeimarkSacker)
      continue;
    EXPECT_LE(family.orbits[sp.index].floquet.trivial_error, os.floquet_tolerance)
        << "period doubling at T = " << family.orbits[sp.index].period;
  }
}

}  // namespace
