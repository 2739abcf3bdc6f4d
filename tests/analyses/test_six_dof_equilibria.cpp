// The surf-riding equilibria of SixDof against FourDof's (issue 7, section 3 consistency): at an
// equilibrium of the wave-fixed frame heave and pitch are at their quasi-static values on the
// wave and the memory states vanish, so with the same surge, sway and yaw forces the two models
// share (xi_G, u) exactly in following seas; heave and trim must be the floating equilibrium of
// the hydrostatics on the wave (HullIntegrator, Froude-Krylov pressure: independent code).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "analyses/broaching/surf_riding_points.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/hydrostatics/floating_equilibrium.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"
#include "ship/models/six_dof.hpp"

namespace {

using ship::FourDof;
using ship::kPi;
using ship::SixDof;

struct Case {
  double course_deg, steepness, fn;
};

TEST(SixDofEquilibria, SurfRidingEquilibriaAreFourDofs) {
  const ship::Ship ship = ship::load_ship("a2-purse-seiner");
  const SixDof six(ship);
  const FourDof& four = six.manoeuvring();
  for (const Case c :
       {Case{0.0, 0.05, 0.40}, Case{0.0, 1.0 / 9.2, 0.35}, Case{-10.0, 0.05, 0.40}}) {
    cont::Vec p = four.parameters().defaults();
    p[FourDof::kFn] = c.fn;
    p[FourDof::kCourse] = c.course_deg * kPi / 180.0;
    p[FourDof::kSteepness] = c.steepness;
    const auto pair = analyses::surf_riding_equilibria(four, p);
    ASSERT_TRUE(pair && pair->crest && pair->trough);
    for (const cont::Vec& x4 : {pair->crest->x, pair->trough->x}) {
      // Heave and trim from the hydrostatics on the frozen wave at this position and heading.
      const ship::ShipHydrostatics hs(ship);
      const ship::RegularWave wave =
          ship::RegularWave::from_ratios(ship.length(), four.options().lambda_over_l, c.steepness);
      const ship::WaterSurface surface(wave, x4[FourDof::kPosition] * four.wavelength(),
                                       x4[FourDof::kHeading]);
      cont::Vec guess = six.state_from(x4);
      const cont::Vec x6 = cont::find_equilibrium(six, guess, p);
      const double dxi = x6[SixDof::kPosition] - x4[FourDof::kPosition];
      const double du = x6[SixDof::kSurge] - x4[FourDof::kSurge];
      std::cout << "chi_c " << c.course_deg << " deg, H/lambda " << c.steepness << ", Fn " << c.fn
                << ": xi/lambda " << x4[0] << " (6-DOF - 4-DOF " << dxi << "), u diff " << du
                << ", phi " << x4[FourDof::kRoll] * 180 / kPi << " / "
                << x6[SixDof::kRoll] * 180 / kPi << " deg, z " << x6[SixDof::kHeave] << " m, theta "
                << x6[SixDof::kPitch] * 180 / kPi << " deg\n";
      for (int i = SixDof::kMemory; i < six.dim(); ++i) EXPECT_NEAR(x6[i], 0.0, 1e-12);
      EXPECT_NEAR(x6[SixDof::kHeaveRate], 0.0, 1e-12);
      EXPECT_NEAR(x6[SixDof::kPitchRate], 0.0, 1e-12);
      if (c.course_deg == 0.0) {
        EXPECT_NEAR(dxi, 0.0, 1e-10);
        EXPECT_NEAR(du, 0.0, 1e-9);
        EXPECT_NEAR(x6[SixDof::kRoll], 0.0, 1e-12);
      }
      ship::EquilibriumOptions fk;
      fk.model = ship::RestoringModel::FroudeKrylov;
      ship::Attitude start;
      start.heave = six.calm_heave();
      start.trim = six.calm_trim();
      const ship::FloatingEquilibrium e = ship::floating_equilibrium(
          hs.integrator(), hs.loading(), x6[SixDof::kRoll], surface, start, fk);
      std::cout << "  floating equilibrium on the wave: z " << e.attitude.heave << " m, theta "
                << e.attitude.trim * 180 / kPi << " deg\n";
      // The straight waterline of each section against the reference's curved cut
      // (wetted_hull_pressure.hpp): the wave surface across a section of half-breadth B/2
      // departs from its chord by the sagitta zeta_a (k sin(chi) B/2)^2 / 2 at most, which
      // bounds the heave difference; in following seas both cuts are straight and what remains is
      // the interpolation of the wave pressure over each section (below 1e-4 rho g zeta_a B L in
      // force, wetted_hull_pressure.hpp; in heave, over the waterplane stiffness rho g C_wp B L
      // with C_wp > 0.5, below 2e-4 zeta_a).
      const double zeta = 0.5 * c.steepness * four.wavelength();
      const double across =
          four.wave_number() * std::sin(std::abs(x4[FourDof::kHeading])) * 0.5 * ship.breadth();
      const double sagitta = 0.5 * zeta * across * across;
      const double interpolation = 2e-4 * zeta;
      EXPECT_NEAR(x6[SixDof::kHeave], e.attitude.heave, sagitta + interpolation);
      EXPECT_NEAR(x6[SixDof::kPitch], e.attitude.trim,
                  (sagitta + interpolation) / (0.1 * ship.length()));
    }
  }
}

// The consistency check: with memory off and the reduced model's roll restoring
// (heave and pitch then only follow: at a fixed point p = q = r = 0 and the trim-dependent
// inertia terms vanish), the 6-DOF fixed points are FourDof's in all eight of its states, off
// the symmetry plane too.
TEST(SixDofEquilibria, WithTheReducedRollRestoringTheFixedPointsAreFourDofs) {
  const ship::Ship ship = ship::load_ship("a2-purse-seiner");
  ship::SixDofOptions o;
  o.memory = false;
  o.roll_restoring = ship::RollRestoring::ReducedModel;
  const SixDof six(ship, o);
  EXPECT_EQ(six.dim(), 12);
  const FourDof& four = six.manoeuvring();
  for (const Case c : {Case{-10.0, 0.05, 0.40}, Case{-20.0, 0.04, 0.42}}) {
    cont::Vec p = four.parameters().defaults();
    p[FourDof::kFn] = c.fn;
    p[FourDof::kCourse] = c.course_deg * kPi / 180.0;
    p[FourDof::kSteepness] = c.steepness;
    const auto pair = analyses::surf_riding_equilibria(four, p);
    ASSERT_TRUE(pair && pair->crest && pair->trough);
    for (const cont::Vec& x4 : {pair->crest->x, pair->trough->x}) {
      const cont::Vec x6 = cont::find_equilibrium(six, six.state_from(x4), p);
      const double d = (x6.head(8) - x4).cwiseAbs().maxCoeff();
      std::cout << "chi_c " << c.course_deg << " deg: phi " << x4[FourDof::kRoll] * 180 / kPi
                << " deg, chi " << x4[FourDof::kHeading] * 180 / kPi
                << " deg; max |6-DOF - 4-DOF| over the 8 states " << d << "\n";
      EXPECT_LT(d, 1e-10);
    }
  }
}

}  // namespace
