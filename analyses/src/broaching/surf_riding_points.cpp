#include "analyses/broaching/surf_riding_points.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "ship/models/four_dof.hpp"

namespace analyses {

namespace {

using ship::FourDof;
constexpr double kTwoPi = 2.0 * ship::kPi;

cont::Vec rest_state(const FourDof& model, const cont::Vec& p, double xi, double speed) {
  cont::Vec x = cont::Vec::Zero(model.dim());
  x[FourDof::kPosition] = xi;
  x[FourDof::kSurge] = speed;
  x[FourDof::kHeading] = p[FourDof::kCourse];
  return x;
}

SurfRidingPoint analysed(const FourDof& model, const cont::Vec& x, const cont::Vec& p) {
  SurfRidingPoint e;
  e.x = x;
  cont::Mat fx;
  model.jacobian(0.0, x, p, fx, nullptr);
  Eigen::EigenSolver<cont::Mat> solver(fx, false);
  e.eigenvalues = solver.eigenvalues();
  std::sort(e.eigenvalues.data(), e.eigenvalues.data() + e.eigenvalues.size(),
            [](const cont::Complex& a, const cont::Complex& b) { return a.real() > b.real(); });
  e.unstable =
      static_cast<int>(std::count_if(e.eigenvalues.begin(), e.eigenvalues.end(),
                                     [](const cont::Complex& l) { return l.real() > 0.0; }));
  return e;
}

}  // namespace

SurgeBalanceAlongCourse surge_balance_along_course(const FourDof& model, const cont::Vec& p) {
  const double course = p[FourDof::kCourse];
  if (!(std::abs(course) < 0.5 * ship::kPi))
    throw cont::InputError("surf-riding equilibria", "chi_c",
                           "must be within (-90, 90) deg: surf-riding needs a following component");
  SurgeBalanceAlongCourse b;
  b.speed = model.celerity() / std::cos(course);
  const double mass = model.surge_virtual_mass();
  auto force = [&](double xi) {
    return mass * model(0.0, rest_state(model, p, xi, b.speed), p)[1];
  };
  const double f0 = force(0.0), f_quarter = force(0.25), f_half = force(0.5);
  b.mean = 0.5 * (f0 + f_half);
  const double sine = f_quarter - b.mean, cosine = 0.5 * (f0 - f_half);
  b.amplitude = std::hypot(sine, cosine);
  b.phase = std::atan2(cosine, sine);
  return b;
}

std::optional<SurfRidingGuess> surf_riding_guess(const FourDof& model, const cont::Vec& p) {
  const SurgeBalanceAlongCourse b = surge_balance_along_course(model, p);
  if (!(b.amplitude > 0.0) || std::abs(b.mean) > b.amplitude) return std::nullopt;
  // R sin(2 pi xi + theta) = -F0: the crest side where the cosine is positive (F' > 0).
  const double s = std::asin(-b.mean / b.amplitude);
  auto reduce = [](double xi) { return xi - std::floor(xi + 0.5); };  // into [-1/2, 1/2)
  const double xi_crest = reduce((s - b.phase) / kTwoPi);
  double xi_trough = reduce((ship::kPi - s - b.phase) / kTwoPi);
  // The trough-side point between the crest and the crest one wavelength back.
  if (xi_trough > xi_crest) xi_trough -= 1.0;
  return SurfRidingGuess{rest_state(model, p, xi_crest, b.speed),
                         rest_state(model, p, xi_trough, b.speed)};
}

std::optional<SurfRidingPair> surf_riding_equilibria(const FourDof& model, const cont::Vec& p,
                                                     const SurfRidingGuess* guess) {
  cont::NewtonSettings newton;
  newton.residual_tolerance = 1e-11;
  newton.max_iterations = 30;
  const auto solve = [&](const cont::Vec& x0, const cont::Vec& q) -> std::optional<cont::Vec> {
    try {
      return cont::find_equilibrium(model, x0, q, newton);
    } catch (const cont::NumericalError&) {
      return std::nullopt;
    }
  };
  std::optional<SurfRidingGuess> own;
  if (!guess) {
    own = surf_riding_guess(model, p);
    if (!own) return std::nullopt;
    guess = &*own;
  }
  // In steep quartering waves the lateral states are far from the guess: walk the course out
  // from chi_c = 0 (where the guess is exact) in steps of at most 1 deg, Newton at each from
  // the last solution. A walk that fails has met the fold in chi_c where the point ceases to
  // exist (or is beyond Newton's reach).
  const auto walk = [&](bool crest_side) -> std::optional<cont::Vec> {
    const double course = p[FourDof::kCourse];
    const int steps =
        std::max(1, static_cast<int>(std::ceil(std::abs(course) / (ship::kPi / 180.0))));
    cont::Vec q = p;
    q[FourDof::kCourse] = 0.0;
    const auto start = surf_riding_guess(model, q);
    if (!start) return std::nullopt;
    std::optional<cont::Vec> x = crest_side ? start->crest : start->trough;
    for (int i = 0; i <= steps && x; ++i) {
      q[FourDof::kCourse] = course * i / steps;
      x = solve(*x, q);
    }
    return x;
  };
  SurfRidingPair pair;
  for (bool crest_side : {true, false}) {
    std::optional<cont::Vec> x = solve(crest_side ? guess->crest : guess->trough, p);
    if (!x && own && p[FourDof::kCourse] != 0.0) x = walk(crest_side);  // a caller's guess: no walk
    if (x) (crest_side ? pair.crest : pair.trough) = analysed(model, *x, p);
  }
  return pair;
}

SurfRidingRange surf_riding_range(const FourDof& model, const cont::Vec& p) {
  SurfRidingRange range;
  const double sqrt_gl = std::sqrt(ship::kGravity * model.length());
  range.celerity = model.celerity() / std::cos(p[FourDof::kCourse]) / sqrt_gl;
  cont::Vec q = p;
  auto exist = [&](double fn) {
    q[FourDof::kFn] = fn;
    if (!std::isfinite(model.propeller_rate(q))) return false;
    const SurgeBalanceAlongCourse b = surge_balance_along_course(model, q);
    return std::abs(b.mean) <= b.amplitude;
  };
  // Down from Fn_c (where F0 = 0) to the first Fn without points, then bisection.
  constexpr int kSteps = 200;
  double hi = range.celerity;
  range.lower = std::numeric_limits<double>::quiet_NaN();
  for (int i = kSteps - 1; i >= 1; --i) {
    const double fn = range.celerity * i / kSteps;
    if (!exist(fn)) {
      double lo = fn;
      while (hi - lo > 1e-12 * range.celerity) {
        const double mid = 0.5 * (lo + hi);
        (exist(mid) ? hi : lo) = mid;
      }
      range.lower = hi;
      break;
    }
    hi = fn;
  }
  return range;
}

}  // namespace analyses
