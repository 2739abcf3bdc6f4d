// Broaching analyses of the surge-sway-yaw-roll model (ship::FourDof) on the A-2 purse seiner
// in seed 002's wave (lambda/L = 1.5, H/lambda = 1/9.2): the reduced surge balance against
// Newton; the broaching threshold at chi_c = 0 against the exact surf-riding threshold of
// Surge1Dof (coupling on and off); at chi_c = -10 deg the BVP against the bracket of the
// manifold's fates, and the manifold's fates below and above it; the stability chart's mirror
// symmetry and its threshold against the direct computation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <memory>

#include "analyses/bifurcation/overtaken_bifurcation_diagram.hpp"
#include "analyses/broaching/averaged_overtaken_motion.hpp"
#include "analyses/broaching/broaching_threshold.hpp"
#include "analyses/broaching/overtaken_motion.hpp"
#include "analyses/broaching/stability_chart.hpp"
#include "analyses/broaching/surf_riding_points.hpp"
#include "analyses/broaching/worst_case.hpp"
#include "analyses/simulation/four_dof_run.hpp"
#include "analyses/surf_riding/exact_threshold.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/periodic/from_time_series.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/models/surge_1dof.hpp"

namespace {

using ship::FourDof;
constexpr double kDeg = ship::kPi / 180.0;
constexpr double kLambdaOverL = 1.5;
constexpr double kSteepness = 1.0 / 9.2;

struct Seed002 {
  ship::Ship ship = ship::load_ship("a2-purse-seiner");
  std::unique_ptr<FourDof> coupled, decoupled, frozen;
  Seed002() {
    ship::FourDofOptions o;
    o.lambda_over_l = kLambdaOverL;
    coupled = std::make_unique<FourDof>(ship, o);
    ship::FourDofOptions f = o;
    f.rudder = ship::RudderMode::Frozen;
    frozen = std::make_unique<FourDof>(ship, f);
    o.lateral_coupling = false;
    decoupled = std::make_unique<FourDof>(ship, o);
  }
};

const Seed002& seed002() {
  static const Seed002 s;
  return s;
}

cont::Vec parameters(const FourDof& model, double fn, double course) {
  cont::Vec p = model.parameters().defaults();
  p[FourDof::kFn] = fn;
  p[FourDof::kCourse] = course;
  p[FourDof::kSteepness] = kSteepness;
  return p;
}

// At chi_c = 0 the reduced balance is the whole system (the lateral states vanish): its closed
// form is the equilibrium to rounding, crest a saddle with one unstable eigenvalue.
TEST(Broaching, ReducedSurgeBalanceIsExactInFollowingSeas) {
  const FourDof& model = *seed002().coupled;
  const cont::Vec p = parameters(model, 0.3, 0.0);
  const auto guess = analyses::surf_riding_guess(model, p);
  ASSERT_TRUE(guess.has_value());
  EXPECT_LT(model(0.0, guess->crest, p).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(model(0.0, guess->trough, p).cwiseAbs().maxCoeff(), 1e-12);
  const auto pair = analyses::surf_riding_equilibria(model, p);
  ASSERT_TRUE(pair && pair->crest && pair->trough);
  EXPECT_EQ(pair->crest->unstable, 1);
  EXPECT_EQ(pair->trough->unstable, 0);
  EXPECT_LT((pair->crest->x - guess->crest).cwiseAbs().maxCoeff(), 1e-10);
  // The trough-side point lies between the crest saddle and its copy one wave back.
  EXPECT_LT(guess->trough[0], guess->crest[0]);
  EXPECT_GT(guess->trough[0], guess->crest[0] - 1.0);
}

// In following seas the connection lies in the symmetric subspace: the threshold is the exact
// surf-riding threshold of Surge1Dof (the same surge force at chi = 0), whether the lateral
// coupling is on or off.
TEST(Broaching, FollowingSeaThresholdIsTheExactSurfRidingThreshold) {
  const Seed002& s = seed002();
  const auto wave = ship::RegularWave::from_ratios(s.ship.length(), kLambdaOverL, kSteepness);
  const analyses::ExactThreshold surge = analyses::exact_surf_riding_threshold(s.ship, wave);
  for (const FourDof* model : {s.coupled.get(), s.decoupled.get()}) {
    const analyses::BroachingThreshold t = analyses::broaching_threshold(*model, 0.0, kSteepness);
    std::cout.precision(12);
    std::cout << "[ Broaching ] chi_c = 0, coupling "
              << (model->options().lateral_coupling ? "on" : "off") << ": Fn_cr " << t.fn_cr
              << " (Surge1Dof exact " << surge.fn_cr << ", difference " << t.fn_cr - surge.fn_cr
              << "), bracket [" << t.bracket_lo << ", " << t.bracket_hi << "]\n";
    ASSERT_TRUE(t.bvp) << t.bvp_failure;
    EXPECT_NEAR(t.fn_cr, surge.fn_cr, 1e-8);
    EXPECT_LE(t.bracket_lo, surge.fn_cr + 1e-8);
    EXPECT_GE(t.bracket_hi, surge.fn_cr - 1e-8);
    EXPECT_LT(t.bracket_hi - t.bracket_lo, 1e-8);
  }
}

// Seed 002 sec. 4.4, chi_c = -10 deg: a heteroclinic threshold in Fn; the continued BVP and the
// bracket of the manifold's fates agree to 1e-6. Below it the manifold tends to the periodic
// motion; above it the ship is captured, broaches (heading off by more than 30 deg with the
// rudder saturated) and capsizes (|phi| = 90 deg).
TEST(Broaching, QuarteringSeaThresholdOfSeed002) {
  const FourDof& model = *seed002().coupled;
  const double course = -10.0 * kDeg;
  const analyses::BroachingThreshold t = analyses::broaching_threshold(model, course, kSteepness);
  std::cout.precision(10);
  std::cout << "[ Broaching ] a2-purse-seiner, lambda/L 1.5, H/lambda 1/9.2, chi_c -10 deg: Fn_cr "
            << t.fn_cr << " (BVP), bracket [" << t.bracket_lo << ", " << t.bracket_hi
            << "], BVP - bracket " << t.bvp_bracket_distance
            << "; seed 002 (Umeda, model-test coefficients): 0.3247-0.3248\n";
  ASSERT_TRUE(t.bvp) << t.bvp_failure;
  EXPECT_LE(t.bvp_bracket_distance, 1e-6);
  EXPECT_LT(t.bracket_hi - t.bracket_lo, 1e-8);
  EXPECT_EQ(t.fate_lo.rfind("overtaken", 0), 0u) << t.fate_lo;
  EXPECT_EQ(t.fate_hi.rfind("captured", 0), 0u) << t.fate_hi;
  EXPECT_GT(t.fn_cr, 0.25);
  EXPECT_LT(t.fn_cr, 0.35);

  const analyses::BroachingSettings settings;
  const cont::Manifold below = analyses::broaching_manifold(
      model, parameters(model, t.fn_cr - 1e-3, course), settings, 3000.0);
  const cont::Manifold above = analyses::broaching_manifold(
      model, parameters(model, t.fn_cr + 1e-3, course), settings, 3000.0);
  const cont::ManifoldBranch& b = below.branches.front();
  const cont::ManifoldBranch& a = above.branches.front();
  std::cout << "[ Broaching ] below: " << b.fate_name << " at t = " << b.end.t
            << " s; above: " << a.fate_name << " at t = " << a.end.t << " s, chi "
            << a.end.x[FourDof::kHeading] / kDeg << " deg, phi " << a.end.x[FourDof::kRoll] / kDeg
            << " deg\n";
  EXPECT_EQ(b.fate, cont::ManifoldFate::ApproachedPeriodicOrbit);
  EXPECT_EQ(a.fate_name, "capsize");
  EXPECT_NEAR(std::abs(a.end.x[FourDof::kRoll]), 0.5 * ship::kPi, 1e-6);
  EXPECT_GT(std::abs(a.end.x[FourDof::kHeading] - course), 30.0 * kDeg);
  // The direction: the bow turns to port (further from the course, towards beam seas), the
  // rudder is hard to starboard and the ship capsizes to starboard -- the sequence of seed
  // 002's model experiment at this course (next test), not the mirror image its text gives for
  // the figure-10 calculation (see the closing note of issue 6 and README, Broaching).
  EXPECT_LT(a.end.x[FourDof::kHeading], course - 30.0 * kDeg);
  EXPECT_GT(a.end.x[FourDof::kRudder], 0.0);
  EXPECT_GT(a.end.x[FourDof::kRoll], 0.0);
  bool broached = false;
  for (const cont::FatePassage& passage : a.passages) broached |= passage.name == "broached";
  EXPECT_TRUE(broached);
}

// Seed 002's free-running model experiment (its figs. 7 and 8, section 2): A-2 at lambda/L 1.413,
// H/lambda 1/9.3, nominal Fn 0.43, autopilot course -10 deg. The model "was captured by a wave
// remaining on the downslope ... the yaw angle started to increase to port ... despite the
// hard-starboard, the increase in yaw continued ... forced the model to roll towards starboard
// ... the model capsized in this direction". The time-domain run (exact rudder clamp), started
// on the upslope behind a crest, does the same, in this order.
TEST(Broaching, ModelExperimentOfSeed002IsReproduced) {
  const ship::Ship& a2 = seed002().ship;
  ship::FourDofOptions o;
  o.lambda_over_l = 1.413;
  o.rudder_limit = ship::RudderLimit::Clamp;
  const FourDof model(a2, o);
  const double course = -10.0 * kDeg;
  cont::Vec p = parameters(model, 0.43, course);
  p[FourDof::kSteepness] = 1.0 / 9.3;
  cont::Vec x0 = cont::Vec::Zero(8);
  x0[FourDof::kPosition] = 0.1;
  x0[FourDof::kSurge] = 0.43 * std::sqrt(ship::kGravity * model.length());
  x0[FourDof::kHeading] = course;
  const analyses::FourDofRun run = analyses::simulate_four_dof(model, p, x0, {});
  ASSERT_EQ(run.outcome, analyses::FourDofOutcome::Capsize);
  ASSERT_TRUE(run.broaching_time && run.capsize_time);
  EXPECT_LT(*run.broaching_time, *run.capsize_time);
  const cont::Vec& end = run.series.x.back();
  std::cout << "[ Broaching ] seed-002 experiment (Fn 0.43, chi_c -10 deg, lambda/L 1.413, "
               "H/lambda 1/9.3): broaching at t = "
            << *run.broaching_time << " s, capsize at t = " << *run.capsize_time << " s, chi "
            << end[FourDof::kHeading] / kDeg << " deg, rudder " << end[FourDof::kRudder] / kDeg
            << " deg, phi " << end[FourDof::kRoll] / kDeg << " deg\n";
  // Captured: from the broaching time on, the ship stays on one wave's downslope.
  for (std::size_t i = 0; i < run.series.t.size(); ++i) {
    if (run.series.t[i] < *run.broaching_time) continue;
    const double xi = run.series.x[i][FourDof::kPosition];
    const double local = xi - std::round(xi);
    EXPECT_LT(local, 0.05) << "t = " << run.series.t[i];
    EXPECT_GT(local, -0.5) << "t = " << run.series.t[i];
  }
  EXPECT_LT(end[FourDof::kHeading], course - 30.0 * kDeg);             // yaw to port
  EXPECT_NEAR(end[FourDof::kRudder], model.max_rudder_angle(), 0.05);  // hard starboard
  EXPECT_NEAR(end[FourDof::kRoll], 0.5 * ship::kPi, 1e-6);             // to starboard
}

// The chart is mirror symmetric in chi_c (the hull is), and its continued threshold at
// -6 deg is the directly computed (certified) one.
TEST(Broaching, StabilityChartIsMirrorSymmetric) {
  const FourDof& model = *seed002().coupled;
  std::vector<double> courses, fns;
  for (int i = -6; i <= 6; i += 3) courses.push_back(i * kDeg);
  for (int j = 0; j <= 6; ++j) fns.push_back(0.2 + 0.05 * j);
  analyses::ChartSettings settings;
  settings.frozen = seed002().frozen.get();
  const analyses::StabilityChart chart =
      analyses::stability_chart(model, courses, fns, kSteepness, settings);
  const std::size_t n = courses.size();
  for (std::size_t i = 0; i < n; ++i) {
    const analyses::ChartColumn& c = chart.columns[i];
    const analyses::ChartColumn& m = chart.columns[n - 1 - i];
    std::cout << "[ Broaching ] chart chi_c " << c.course / kDeg << " deg: fold " << c.fn_fold
              << ", threshold " << c.fn_broaching << '\n';
    EXPECT_TRUE(c.failure.empty()) << c.failure;
    ASSERT_TRUE(std::isfinite(c.fn_broaching));
    EXPECT_NEAR(c.fn_broaching, m.fn_broaching, 1e-9);
    EXPECT_EQ(std::isfinite(c.fn_fold), std::isfinite(m.fn_fold));
    if (std::isfinite(c.fn_fold)) {
      EXPECT_NEAR(c.fn_fold, m.fn_fold, 1e-7);
    }
    EXPECT_EQ(chart.regions[i], chart.regions[n - 1 - i]);
    EXPECT_EQ(chart.frozen_unstable[i], chart.frozen_unstable[n - 1 - i]);
    // The equilibrium's heading and rudder (seed 002 fig. 9's coordinates): the autopilot's
    // balance delta = delta_max tanh(-K_P (chi - chi_c) / delta_max) at r = 0, mirrored.
    ASSERT_EQ(c.trough_heading.size(), c.trough_fn.size());
    for (std::size_t k = 0; k < c.trough_fn.size(); ++k) {
      const double command = model.rudder_command(c.trough_heading[k], 0.0, c.course);
      const double dm = model.max_rudder_angle();
      EXPECT_NEAR(c.trough_rudder[k], dm * std::tanh(command / dm), 1e-9);
    }
    for (double fn : fns)
      if (std::isfinite(c.trough_heading_at(fn))) {
        EXPECT_NEAR(c.trough_heading_at(fn), -m.trough_heading_at(fn), 1e-6);
      }
  }
  // With the rudder frozen at chi_c = 0 (delta = 0) the Jacobian is the autopilot one without
  // the steering-gear row and column: the same count of unstable eigenvalues.
  for (double fn : {0.3, 0.4}) {
    const cont::Vec p = parameters(model, fn, 0.0);
    const auto pair = analyses::surf_riding_equilibria(model, p);
    ASSERT_TRUE(pair && pair->trough);
    cont::Mat fx;
    model.jacobian(0.0, pair->trough->x, p, fx, nullptr);
    const Eigen::EigenSolver<cont::Mat> solver(fx.topLeftCorner(7, 7), false);
    int unstable = 0;
    for (const cont::Complex& l : solver.eigenvalues()) unstable += l.real() > 0.0;
    EXPECT_EQ(chart.columns[2].trough_frozen_unstable_at(fn), unstable) << "Fn " << fn;
    std::cout << "[ Broaching ] trough point at Fn " << fn
              << ", chi_c = 0: unstable eigenvalues with the autopilot " << pair->trough->unstable
              << ", with the rudder frozen " << unstable << '\n';
  }
  // Following sea: the trough-side point is stable at every Fn, so no broaching there.
  for (analyses::ChartRegion r : chart.regions[2])
    EXPECT_TRUE(r == analyses::ChartRegion::Coexistence || r == analyses::ChartRegion::SurfRiding);
  const analyses::BroachingThreshold direct =
      analyses::broaching_threshold(model, courses.front(), kSteepness);
  EXPECT_NEAR(chart.columns.front().fn_broaching, direct.fn_cr, 1e-6);
  EXPECT_EQ(chart.threshold_failures, 0u);
}

// The worst course in [-10, 0] deg at lambda/L = 1.5 by NLopt: the threshold rises with |chi_c|
// here (the chart above), so the optimum is the following sea with the symmetric threshold;
// no evaluated condition is lower.
TEST(Broaching, WorstCaseCourseIsTheFollowingSea) {
  analyses::WorstCaseSettings s;
  s.course_min = -10.0 * kDeg;
  s.course_max = 0.0;
  s.lambda_min = s.lambda_max = kLambdaOverL;
  s.max_evaluations = 25;
  const analyses::WorstCase w = analyses::worst_broaching_condition(seed002().ship, kSteepness, s);
  const analyses::BroachingThreshold symmetric =
      analyses::broaching_threshold(*seed002().coupled, 0.0, kSteepness);
  std::cout << "[ Broaching ] worst case in chi_c [-10, 0] deg: chi_c " << w.course / kDeg
            << " deg, Fn_cr " << w.threshold.fn_cr << " (" << w.optimiser << ", "
            << w.history.size() << " evaluations, " << w.stop_reason << ")\n";
  EXPECT_EQ(w.optimiser, "COBYLA");
  EXPECT_LT(std::abs(w.course), 0.1 * kDeg);
  EXPECT_NEAR(w.threshold.fn_cr, symmetric.fn_cr, 1e-6);
  for (const analyses::WorstCaseEvaluation& e : w.history) {
    EXPECT_FALSE(e.failed);
    EXPECT_GE(e.fn_cr, w.threshold.fn_cr - 1e-9);
  }
}

// The overtaken motion at chi_c = 0 lies in the symmetric subspace: its period is that of the
// surge equation's periodic surging (Surge1Dof, an independent orbit from its own simulation).
// Continued in Fn it ends on the heteroclinic cycle: the period grows without bound as Fn
// approaches the broaching threshold.
TEST(Broaching, OvertakenMotionEndsAtTheThreshold) {
  const Seed002& s = seed002();
  const double fn = 0.25;
  analyses::OvertakenMotionSettings settings;
  settings.mesh = cont::CollocationMesh(30, 4);
  settings.max_orbits = 100;
  const analyses::OvertakenMotion motion =
      analyses::overtaken_motion(*s.coupled, fn, 0.0, kSteepness, 0.5, settings);
  const ship::Surge1Dof surge(s.ship);
  cont::Vec ps(3);
  ps << fn, kLambdaOverL, kSteepness;
  cont::Vec xs(2);
  xs << 0.5, fn * std::sqrt(ship::kGravity * s.ship.length());
  const cont::PeriodicOrbit surging = cont::periodic_orbit_from_simulation(surge, ps, xs);
  const cont::OrbitBranch& family = motion.family;
  ASSERT_GE(family.orbits.size(), 2u);
  const double fn_end = family.orbits.back().parameters[FourDof::kFn];
  const double threshold = analyses::broaching_threshold(*s.coupled, 0.0, kSteepness).fn_cr;
  std::cout << "[ Broaching ] overtaken motion at Fn 0.25: period " << motion.start.period
            << " s (Surge1Dof " << surging.period << " s), unstable multipliers "
            << motion.start.floquet.unstable << "; family of " << family.orbits.size()
            << " orbits to Fn " << fn_end << " (threshold " << threshold << "), period "
            << family.orbits.back().period << " s, stop: " << family.stop_reason << '\n';
  EXPECT_NEAR(motion.start.period, surging.period, 1e-7 * surging.period);
  EXPECT_NEAR(motion.start.shift[FourDof::kPosition], -1.0, 1e-12);
  EXPECT_EQ(motion.start.floquet.unstable, 0);
  EXPECT_LT(motion.start.floquet.trivial_error, 1e-6);
  // The family's Fn approaches the threshold exponentially in the period (the passage near the
  // saddle takes ln(1 / distance) / lambda_u): close to it at a moderate period already.
  EXPECT_NEAR(fn_end, threshold, 1e-4);
  EXPECT_GT(family.orbits.back().period, 3.0 * motion.start.period);
  // Where the overtaken motion loses stability: it does so only at located period doublings
  // (a multiplier through -1: the yaw-sway-autopilot mode, excited parametrically by the
  // encounter), and is stable outside the window between them.
  const auto pd = family.special(cont::PointType::PeriodDoubling);
  for (const auto& sp : pd) {
    const cont::Point& q = sp.point(family);
    double closest = 1e9;
    for (const cont::Complex& m : q.eigenvalues) closest = std::min(closest, std::abs(m + 1.0));
    // The mode that doubles: the flip eigenfunction's share of each state (RMS over the orbit,
    // in the scales of broaching_state_scale).
    const cont::Mat v = cont::flip_eigenfunction(*s.coupled, family.orbits[sp.index]);
    const cont::Vec scale = analyses::broaching_state_scale(*s.coupled);
    cont::Vec share(v.rows());
    for (int i = 0; i < v.rows(); ++i) share[i] = v.row(i).norm() / scale[i];
    share /= share.sum();
    std::cout << "[ Broaching ] overtaken motion, chi_c = 0: PD at Fn " << q.p[FourDof::kFn]
              << ", period " << q.extra[0] << " s, |mu + 1| = " << closest
              << "; flip eigenfunction shares (xi, u, v, chi, r, phi, p, delta): "
              << share.transpose() << '\n';
    EXPECT_LT(closest, 1e-5);
    // Antisymmetric (the mirror's odd states only: no surge), mostly heading, yaw rate and
    // rudder: the yaw-autopilot mode, excited parametrically by the encounter.
    EXPECT_LT(share[FourDof::kPosition] + share[FourDof::kSurge], 1e-10);
    EXPECT_GT(share[FourDof::kHeading] + share[FourDof::kYawRate] + share[FourDof::kRudder], 0.6);
  }
  ASSERT_EQ(pd.size() % 2, 0u);  // the family ends stable, as it starts
  for (const cont::Point& q : family.points) {
    if (q.type != cont::PointType::Regular) continue;
    std::size_t below = 0;  // PD points below q
    for (const auto& sp : pd) below += sp.point(family).p[FourDof::kFn] < q.p[FourDof::kFn];
    EXPECT_EQ(q.unstable, below % 2 == 1 ? 1 : 0) << "Fn " << q.p[FourDof::kFn];
  }
}

}  // namespace

// The averaged approximation of the overtaken motion against the exact (collocation) orbit at
// Fn 0.25, chi_c = 0 and -10 deg: the period and the mean surge speed agree better the smaller
// the waves (the neglected harmonics grow with the wave force), and at seed 002's steepness
// within a few per cent; both say the motion is stable there.
TEST(Broaching, AveragedOvertakenMotionApproachesTheOrbit) {
  const Seed002& s = seed002();
  const double fn = 0.25;
  analyses::OvertakenMotionSettings settings;
  settings.mesh = cont::CollocationMesh(30, 4);
  settings.max_orbits = 2;
  for (double course : {0.0, -10.0 * kDeg}) {
    std::vector<double> errors;
    for (double steepness : {kSteepness / 4, kSteepness / 2, kSteepness}) {
      const analyses::OvertakenMotion exact =
          analyses::overtaken_motion(*s.coupled, fn, course, steepness, fn + 0.01, settings);
      const cont::AveragedRotation avg =
          analyses::averaged_overtaken_motion(*s.coupled, fn, course, steepness);
      const cont::PeriodicOrbit& orbit = exact.start;
      double mean_u = 0.0;  // the orbit's time mean of u (uniform mesh points in tau)
      const int m = 400;
      for (int i = 0; i < m; ++i) mean_u += orbit((i + 0.5) / m)[FourDof::kSurge] / m;
      // The exact orbit may span several waves (shift -m): compare per wave passage.
      const double per_wave = orbit.period / std::abs(orbit.shift[FourDof::kPosition]);
      const double error = std::abs(avg.period() / per_wave - 1.0);
      errors.push_back(error);
      std::cout << "[ Broaching ] averaged overtaken motion, chi_c " << course / kDeg
                << " deg, H/lambda " << steepness << ": period " << avg.period()
                << " s (collocation " << orbit.period << " s over "
                << -orbit.shift[FourDof::kPosition] << " waves, rel. error " << error
                << "), mean u " << avg.mean[FourDof::kSurge] << " m/s (" << mean_u
                << "), dominant multiplier " << avg.dominant_multiplier() << " (collocation "
                << std::abs(orbit.floquet.values[orbit.floquet.values.size() > 1 ? 1 : 0]) << ")\n";
      // Per wave passage: the exact orbit over m waves has the m-th powers as multipliers.
      const double exact_dominant = std::pow(std::abs(orbit.floquet.values[1]),
                                             1.0 / std::abs(orbit.shift[FourDof::kPosition]));
      EXPECT_NEAR(avg.dominant_multiplier(), exact_dominant, 0.01);
      EXPECT_LT(avg.dominant_multiplier(), 1.0);
      EXPECT_EQ(orbit.floquet.unstable, 0);
      EXPECT_NEAR(avg.mean[FourDof::kSurge], mean_u, 0.05 * mean_u);
    }
    EXPECT_LT(errors[0], errors[1]);
    EXPECT_LT(errors[1], errors[2]);
    EXPECT_LT(errors[2], 0.05);
  }
}

// The bifurcation diagram against the steepness at chi_c = 0, Fn 0.281 (inside the
// period-doubling window of the Fn family at H/lambda = 1/9.2): the period-1 motion loses
// stability at a PD below 1/9.2, the doubled family switched to there breaks the mirror
// symmetry (roll to port at one wave passage, to starboard at the next) and is stable near its
// PD; the period-1 motion is upright throughout.
TEST(Broaching, BifurcationDiagramInTheSteepness) {
  const FourDof& model = *seed002().coupled;
  analyses::OvertakenBifurcationSettings settings;
  settings.mesh = cont::CollocationMesh(30, 4);
  settings.max_orbits = 80;
  settings.max_branches = 2;
  const analyses::OvertakenBifurcationDiagram d = analyses::overtaken_bifurcation_diagram(
      model, 0.281, 0.0, kSteepness, FourDof::kSteepness, 0.09, kSteepness, settings);
  ASSERT_GE(d.families.size(), 1u);
  const auto pd = d.families[0].special(cont::PointType::PeriodDoubling);
  std::cout << "[ Broaching ] bifurcation diagram in H/lambda at Fn 0.281, chi_c 0: "
            << d.families[0].orbits.size() << " orbits (" << d.families[0].stop_reason << "), "
            << pd.size() << " PD";
  for (const auto& sp : pd)
    std::cout << " at H/lambda " << sp.point(d.families[0]).p[FourDof::kSteepness];
  std::cout << "; " << d.families.size() << " families, " << d.section.size() << " wave passages\n";
  ASSERT_GE(pd.size(), 1u);
  ASSERT_EQ(d.families.size(), 2u);
  for (const analyses::WavePassage& w : d.section) {
    if (w.family == 0) {
      EXPECT_EQ(w.passage, 0);
      EXPECT_NEAR(w.x[FourDof::kRoll], 0.0, 1e-8);
    }
  }
  // The doubled family: two passages per orbit, roll of opposite signs.
  const cont::OrbitBranch& doubled = d.families[1];
  EXPECT_NEAR(doubled.orbits.back().shift[FourDof::kPosition], -2.0, 1e-12);
  double largest = 0.0;
  for (std::size_t k = 0; k < doubled.orbits.size(); ++k) {
    const auto xs = analyses::wave_passages(doubled.orbits[k], FourDof::kPosition);
    ASSERT_EQ(xs.size(), 2u);
    EXPECT_NEAR(xs[0][FourDof::kRoll], -xs[1][FourDof::kRoll], 1e-6);
    largest = std::max(largest, std::abs(xs[0][FourDof::kRoll]));
  }
  std::cout << "[ Broaching ] doubled family: " << doubled.orbits.size()
            << " orbits, largest roll at a wave passage " << largest / kDeg << " deg\n";
  EXPECT_GT(largest, 1e-3);
}

// The threshold curve in (H/lambda, Fn) at chi_c = 0 by pseudo-arclength, from 1/9.2 down to
// 0.08: located at two steepnesses it equals the thresholds computed there directly (bracket
// and BVP), and Fn_cr rises as the waves get smaller.
TEST(Broaching, ThresholdCurveInTheSteepness) {
  const FourDof& model = *seed002().coupled;
  const std::vector<double> at{0.1, 0.09};
  const analyses::BroachingThresholdCurve curve =
      analyses::broaching_threshold_curve(model, 0.0, kSteepness, 0.08, at);
  std::cout.precision(10);
  std::cout << "[ Broaching ] threshold curve at chi_c 0: " << curve.steepness.size()
            << " points to H/lambda " << curve.steepness.back() << " (" << curve.stop_reason
            << ")\n";
  EXPECT_FALSE(curve.failed) << curve.stop_reason;
  ASSERT_EQ(curve.located_steepness.size(), at.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    const analyses::BroachingThreshold direct = analyses::broaching_threshold(model, 0.0, at[k]);
    std::cout << "[ Broaching ]   H/lambda " << curve.located_steepness[k] << ": curve Fn "
              << curve.located_fn[k] << ", direct " << direct.fn_cr << " (bracket ["
              << direct.bracket_lo << ", " << direct.bracket_hi << "])\n";
    EXPECT_NEAR(curve.located_steepness[k], at[k], 1e-10);
    EXPECT_NEAR(curve.located_fn[k], direct.fn_cr, 1e-6);
  }
  for (std::size_t i = 1; i < curve.steepness.size(); ++i)
    EXPECT_GT(curve.fn_cr[i], curve.fn_cr[i - 1] - 1e-9);  // smaller waves, higher threshold
  EXPECT_NEAR(curve.steepness.back(), 0.08, 1e-9);
}
