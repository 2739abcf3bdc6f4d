// One-dimensional invariant manifolds against closed forms, their fates, and the certified
// threshold bracket on functions with known roots.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cont/connection/threshold_bracket.hpp"
#include "cont/core/errors.hpp"
#include "cont/integrate/integrator.hpp"
#include "cont/manifold/invariant_manifold.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

// x' = l x + c1 y^2, y' = -m y + c2 x^2. With c1 = 0 the unstable manifold of the origin is the
// parabola y = k x^2, k = c2 / (2 l + m) (y' = 2 k x x' gives -m k + c2 = 2 l k); with c2 = 0
// the stable manifold is x = -c1 y^2 / (l + 2 m).
class Parabolic final : public cont::AutoDiffVectorField<Parabolic> {
 public:
  std::string name() const override { return "parabolic saddle"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return parameters_; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = p[0] * x[0] + p[2] * x[1] * x[1];
    f[1] = -p[1] * x[1] + p[3] * x[0] * x[0];
  }

 private:
  cont::Parameters parameters_{{"l", 1.0, "1/s", "unstable rate"},
                               {"m", 2.0, "1/s", "stable rate"},
                               {"c1", 0.0, "-", "quadratic term in x'"},
                               {"c2", 0.0, "-", "quadratic term in y'"}};
};

Vec params(double l, double m, double c1, double c2) {
  Vec p(4);
  p << l, m, c1, c2;
  return p;
}

// Arclength of y = k x^2 from 0 to X.
double parabola_arclength(double k, double X) {
  const double q = 2 * k * X;
  return 0.5 * X * std::sqrt(1 + q * q) + std::asinh(q) / (4 * k);
}

TEST(Manifold, SecondOrderTermAndSeedOfTheUnstableManifold) {
  const Parabolic field;
  const Vec p = params(1.0, 2.0, 0.0, 3.0);
  const double k = 3.0 / (2 * 1.0 + 2.0);
  const cont::Saddle s = cont::analyse_saddle(field, Vec::Zero(2), p);
  ASSERT_TRUE(s.unstable.has_value());
  EXPECT_NEAR(s.unstable->eigenvalue, 1.0, 1e-14);
  const Vec h = cont::manifold_second_order_term(field, s.x, p, *s.unstable);
  EXPECT_NEAR(h[0], 0.0, 1e-9);
  EXPECT_NEAR(h[1], k, 1e-7);  // f_xx by central differences of exact Jacobians
  double err = 0.0;
  const double e = cont::manifold_seed_distance(h, Vec::Ones(2), 1e-10, 1e-9, 1e-3, &err);
  EXPECT_NEAR(e, std::sqrt(1e-10 / k), 1e-12);
  EXPECT_NEAR(err, 1e-10, 1e-16);
}

TEST(Manifold, UnstableBranchLiesOnTheParabolaWithExactArclength) {
  const Parabolic field;
  const Vec p = params(1.0, 2.0, 0.0, 3.0);
  const double k = 0.75;
  const cont::Saddle s = cont::analyse_saddle(field, Vec::Zero(2), p);
  cont::ManifoldSettings settings;
  settings.max_arclength = 3.0;
  settings.output_spacing = 0.1;
  const cont::Manifold w = cont::grow_manifold(field, s, settings);
  ASSERT_EQ(w.branches.size(), 2u);
  for (const auto& b : w.branches) {
    EXPECT_EQ(b.fate, cont::ManifoldFate::ArclengthLimit);
    EXPECT_NEAR(b.end.arclength, 3.0, 1e-12);
    double worst_shape = 0.0, worst_length = 0.0;
    for (std::size_t i = 1; i < b.points.size(); ++i) {
      const auto& q = b.points[i];
      // points: the saddle, the seed (s = e), then s = 0.1, 0.2, ..., then the end (s = 3).
      if (i >= 2 && i + 1 < b.points.size()) {
        EXPECT_NEAR(q.arclength, 0.1 * static_cast<double>(i - 1), 1e-12);
      }
      worst_shape = std::max(worst_shape, std::abs(q.x[1] - k * q.x[0] * q.x[0]));
      worst_length =
          std::max(worst_length, std::abs(q.arclength - parabola_arclength(k, std::abs(q.x[0]))));
      EXPECT_GT(q.x[0] * b.orientation, 0.0);
    }
    std::printf("branch %+d: %zu points, max |y - k x^2| = %.2e, max arclength error = %.2e\n",
                b.orientation, b.points.size(), worst_shape, worst_length);
    EXPECT_LT(worst_shape, 1e-8);  // seed tolerance 1e-10, integrator tolerance 1e-11
    EXPECT_LT(worst_length, 1e-8);
  }
}

TEST(Manifold, StableManifoldByTimeReversal) {
  const Parabolic field;
  const Vec p = params(1.0, 2.0, 2.0, 0.0);
  const double k = -2.0 / (1.0 + 2 * 2.0);  // x = k y^2
  const cont::Saddle s = cont::analyse_saddle(field, Vec::Zero(2), p);
  cont::ManifoldSettings settings;
  settings.kind = cont::ManifoldKind::Stable;
  settings.branches = +1;
  settings.events = {cont::crossed_boundary(
      "|y| > 2", [](const Vec& x) { return std::abs(x[1]) - 2; }, 0)};
  const cont::Manifold w = cont::grow_manifold(field, s, settings);
  const auto& b = w.branches.front();
  EXPECT_EQ(b.fate, cont::ManifoldFate::CrossedBoundary);
  EXPECT_NEAR(std::abs(b.end.x[1]), 2.0, 1e-9);
  EXPECT_LT(b.end.t, 0.0);  // reached backward in time
  double worst = 0.0;
  for (const auto& q : b.points) worst = std::max(worst, std::abs(q.x[0] - k * q.x[1] * q.x[1]));
  EXPECT_LT(worst, 1e-8);
  // On W^s the forward flow returns to the saddle: y(t) = y(0) exp(-m t), exactly.
  const auto back = cont::integrate(field, p, 0.0, b.end.x, -b.end.t,
                                    cont::ManifoldSettings::default_integrator());
  const auto& seed = b.points[1];  // the seed, at t = 0
  EXPECT_NEAR(back.final_point.x[1], seed.x[1], 1e-9);
}

TEST(Manifold, PendulumFates) {
  // Below the rotation threshold both branches of the pendulum saddle are captured by the
  // stable equilibrium; above it the v > 0 branch approaches the stable rotation.
  const cont::testbed::Pendulum pendulum;
  Vec p(2);
  p << 0.3, 0.2;  // g_c(0.3) = 0.3735
  const double xs = kPi - std::asin(0.2);
  Vec guess(2);
  guess << xs + 0.01, 0.0;
  const cont::Saddle s = cont::locate_saddle(pendulum, guess, p);
  EXPECT_NEAR(s.x[0], xs, 1e-12);
  Vec stable(2);
  stable << std::asin(0.2), 0.0;
  cont::ManifoldSettings settings;
  settings.orientation = Vec::Unit(2, 0);
  settings.events = {cont::converged_to_equilibrium("captured", stable, 1e-3, Vec::Ones(2),
                                                    pendulum.periodic_coordinates(), -1)};
  const cont::Manifold w = cont::grow_manifold(pendulum, s, settings);
  // The saddle x_s = pi - asin g is the top between the wells at asin g and asin g + 2 pi: the
  // +v branch falls into the right one, the -v branch into the left one (distance 1e-3).
  ASSERT_EQ(w.branches.size(), 2u);
  for (const auto& b : w.branches) {
    EXPECT_EQ(b.fate, cont::ManifoldFate::ConvergedToEquilibrium);
    EXPECT_EQ(b.side, -1);
    const double well = std::asin(0.2) + (b.orientation > 0 ? 2 * kPi : 0.0);
    EXPECT_NEAR((b.end.x - Vec::Unit(2, 0) * well).norm(), 1e-3, 1e-9);
  }
  EXPECT_EQ(w.branches[0].orientation, +1);

  // Time limit.
  settings.max_time = 1.0;
  const cont::Manifold w1 = cont::grow_manifold(pendulum, s, settings);
  EXPECT_EQ(w1.branches[0].fate, cont::ManifoldFate::TimeLimit);
  EXPECT_NEAR(w1.branches[0].end.t, 1.0, 1e-12);

  // Above the threshold: the return map on the section x = 0 (mod 2 pi) converges.
  p[1] = 0.6;
  const cont::Saddle s2 = cont::locate_saddle(pendulum, guess, p);
  cont::ManifoldSettings rot;
  rot.orientation = Vec::Unit(2, 0);
  rot.branches = +1;
  rot.section = cont::coordinate_section(0, 0.0, cont::EventDirection::Rising,
                                         pendulum.periodic_coordinates(), 1e-9, +1);
  const cont::Manifold w2 = cont::grow_manifold(pendulum, s2, rot);
  const auto& b = w2.branches.front();
  ASSERT_EQ(b.fate, cont::ManifoldFate::ApproachedPeriodicOrbit);
  EXPECT_EQ(b.side, +1);
  EXPECT_NEAR(std::remainder(b.end.x[0], 2 * kPi), 0.0, 1e-9);
  // The end point lies on the rotation: one more revolution returns to it (x + 2 pi).
  cont::IntegrationRequest request;
  request.events = {{"section", [](double, const Vec& x) { return std::sin(x[0]); },
                     cont::EventDirection::Rising, true}};
  const Vec start = b.end.x;
  const auto run = cont::integrate(pendulum, p, 0.0, start, 100.0,
                                   cont::ManifoldSettings::default_integrator(), request);
  ASSERT_TRUE(run.stopped_by_event());
  EXPECT_NEAR(run.final_point.x[0] - start[0], 2 * kPi, 1e-8);
  EXPECT_NEAR(run.final_point.x[1], start[1], 1e-7);
}

TEST(ThresholdBracket, SmoothRootFasterThanBisection) {
  const double root = std::sqrt(2.0);
  auto gap = [&](double q) {
    const double g = (q - root) * (1 + q * q);
    return cont::GapSample{q, g, g > 0 ? +1 : -1, ""};
  };
  cont::BracketSettings s;
  s.tolerance = 1e-12;
  const auto b = cont::bracket_threshold(gap, 0.0, 3.0, s);
  std::printf("smooth root: %d evaluations (bisection: %d)\n", b.evaluations,
              2 + static_cast<int>(std::ceil(std::log2(3.0 / 1e-12))));
  EXPECT_LE(b.width(), 1e-12);
  EXPECT_LE(b.lo, root);
  EXPECT_GE(b.hi, root);
  EXPECT_EQ(b.at_lo.side, -1);
  EXPECT_EQ(b.at_hi.side, +1);
  EXPECT_LT(b.evaluations, 20);
}

TEST(ThresholdBracket, SignOnlyGapIsBisectedAndErrorsAreTyped) {
  // A gap that carries only the side: the bracket still closes (bisection steps).
  const double root = 0.123456789;
  auto side = [&](double q) {
    return cont::GapSample{q, q > root ? 1.0 : -1.0, q > root ? 1 : -1, ""};
  };
  cont::BracketSettings s;
  s.tolerance = 1e-9;
  const auto b = cont::bracket_threshold(side, -1.0, 1.0, s);
  EXPECT_LE(b.lo, root);
  EXPECT_GE(b.hi, root);
  EXPECT_LE(b.width(), 1e-9);
  EXPECT_LE(b.evaluations, 2 + 2 * 31);
  EXPECT_THROW(cont::bracket_threshold(side, 0.5, 1.0, s), cont::InputError);
  EXPECT_THROW(cont::bracket_threshold(side, 1.0, 0.5, s), cont::InputError);
  auto undecided = [&](double q) {
    return cont::GapSample{q, 0.3, q > 0.9 ? 0 : (q > root ? 1 : -1), ""};
  };
  EXPECT_THROW(cont::bracket_threshold(undecided, -1.0, 1.0, s), cont::NumericalError);
  s.max_evaluations = 5;
  EXPECT_THROW(cont::bracket_threshold(side, -1.0, 1.0, s), cont::NumericalError);
}

}  // namespace
