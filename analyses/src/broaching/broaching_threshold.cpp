#include "analyses/broaching/broaching_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Eigenvalues>

#include "cont/connection/connection_search.hpp"
#include "cont/connection/connection_solver.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/invariant_subspace.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/waves/breaking.hpp"

namespace analyses {

namespace {

using ship::FourDof;
constexpr const char* kBroachingThreshold = "broaching threshold";
using cont::kNaN;
constexpr double kSaddleRadius = 0.02;                   // scaled, as for the surge equation
constexpr double kCourseStep = 5.0 * ship::kPi / 180.0;  // of the continuation in chi_c

void check_case(double course, double steepness) {
  if (!(std::abs(course) < 0.5 * ship::kPi))
    throw cont::InputError(kBroachingThreshold, "chi_c",
                           "must be within (-90, 90) deg (following seas)");
  if (!(steepness > 0.0 && steepness < ship::kBreakingSteepness))
    throw cont::InputError(kBroachingThreshold, "steepness", "must be in (0, 1/7)");
}

// d xi_G / dt [m/s]: the ship's speed relative to the wave along its direction.
double relative_speed(const FourDof& model, const cont::Vec& x) {
  return x[FourDof::kSurge] * std::cos(x[FourDof::kHeading]) -
         x[FourDof::kSway] * std::sin(x[FourDof::kHeading]) - model.celerity();
}

// The crest-side surf-riding point at q (surf_riding_equilibria), or NumericalError.
SurfRidingPoint crest_saddle(const FourDof& model, const cont::Vec& q) {
  const auto pair = surf_riding_equilibria(model, q);
  if (!pair || !pair->crest)
    throw cont::NumericalError(kBroachingThreshold,
                               "no crest-side surf-riding equilibrium at Fn " +
                                   std::to_string(q[FourDof::kFn]) + ", chi_c " +
                                   std::to_string(q[FourDof::kCourse] * 180 / ship::kPi) + " deg");
  return *pair->crest;
}

// The capture fates common to the bracket and the manifold plots (side -1).
void add_capture_fates(const FourDof& model, const cont::Vec& p, const BroachingSettings& settings,
                       const std::optional<SurfRidingPoint>& trough, const cont::Vec& scale,
                       std::vector<cont::FateEvent>& events) {
  const double roll_max = settings.capsize_roll;
  events.push_back(cont::crossed_boundary(
      "capsize", [roll_max](const cont::Vec& x) { return std::abs(x[FourDof::kRoll]) - roll_max; },
      -1));
  const double course = p[FourDof::kCourse], deviation = settings.broaching_heading;
  const double rudder_max = model.max_rudder_angle();
  const FourDof* m = &model;
  events.push_back(cont::crossed_boundary(
      "broached",
      [m, course, deviation, rudder_max](const cont::Vec& x) {
        const double command =
            m->rudder_command(x[FourDof::kHeading], x[FourDof::kYawRate], course);
        return std::min(std::abs(x[FourDof::kHeading] - course) - deviation,
                        std::abs(command) - rudder_max);
      },
      -1));
  if (trough && trough->stable())
    events.push_back(cont::converged_to_equilibrium("captured: surf-riding", trough->x, 1e-3, scale,
                                                    model.periodic_coordinates(), -1));
}

cont::ConnectionSearch threshold_search(const FourDof& model, const cont::Vec& p,
                                        const BroachingSettings& settings, const cont::Vec& scale) {
  cont::ConnectionSearch search;
  search.parameter = FourDof::kFn;
  search.shift = cont::Vec::Zero(model.dim());
  search.shift[FourDof::kPosition] = -1.0;  // the same saddle one wavelength back
  search.source_guess_at = [&model](const cont::Vec& q) { return crest_saddle(model, q).x; };
  search.source_guess = search.source_guess_at(p);
  search.manifold.scale = scale;
  search.manifold.orientation = cont::Vec::Zero(model.dim());
  search.manifold.orientation[FourDof::kPosition] = -1.0;  // the branch the wave overtakes
  search.manifold.max_time = 200.0 * model.wavelength() / model.celerity();
  search.fates = [&model, settings, scale](const cont::Saddle&, const cont::Saddle& target,
                                           const cont::Vec& q) {
    cont::ManifoldFates fates;
    fates.events.push_back(
        cont::reached_saddle("shifted crest saddle", target.x, kSaddleRadius, scale));
    fates.target_event = 0;
    const double behind = target.x[FourDof::kPosition] - 0.25;
    fates.events.push_back(cont::crossed_boundary(
        "overtaken: periodic motion",
        [behind](const cont::Vec& x) { return behind - x[FourDof::kPosition]; }, +1));
    std::optional<SurfRidingPoint> trough;
    if (const auto pair = surf_riding_equilibria(model, q)) trough = pair->trough;
    add_capture_fates(model, q, settings, trough, scale, fates.events);
    const cont::Vec t_x = target.x;
    const FourDof* m = &model;
    fates.events.push_back(cont::crossed_boundary(
        "captured: surf-riding (turned back)",
        [m, t_x, scale](const cont::Vec& x) {
          return std::min(relative_speed(*m, x),
                          cont::scaled_distance(x, t_x, scale) - kSaddleRadius);
        },
        -1));
    // u < 0: thrown back, outside the range of the resistance and thrust fits.
    fates.events.push_back(cont::crossed_boundary(
        "overtaken: thrown back (u < 0)", [](const cont::Vec& x) { return -x[FourDof::kSurge]; },
        +1));
    return fates;
  };
  return search;
}

}  // namespace

cont::Vec four_dof_parameters(const FourDof& model, double fn, double course, double steepness) {
  cont::Vec p = model.parameters().defaults();
  p[FourDof::kFn] = fn;
  p[FourDof::kCourse] = course;
  p[FourDof::kSteepness] = steepness;
  return p;
}

cont::Vec broaching_state_scale(const FourDof& model) {
  const double c = model.celerity(), rate = c / model.length();
  cont::Vec s = cont::Vec::Ones(model.dim());
  s[FourDof::kSurge] = c;
  s[FourDof::kSway] = c;
  s[FourDof::kYawRate] = rate;
  s[FourDof::kRollRate] = rate;
  return s;
}

namespace {

// One case's search: the range, the connection search, the numerical settings.
struct CaseSearch {
  SurfRidingRange range;
  double lo = 0.0, hi = 0.0;  // just inside (existence fold, Fn_c)
  cont::Vec p;
  cont::Vec scale;
  cont::ConnectionSearch search;
  cont::BracketSettings bracket;
  cont::ConnectionSettings bvp;
};

CaseSearch case_search(const FourDof& model, double course, double steepness,
                       const BroachingSettings& settings) {
  CaseSearch c;
  c.p = four_dof_parameters(model, 0.0, course, steepness);
  c.range = surf_riding_range(model, c.p);
  const double fn_start = std::isfinite(c.range.lower) ? c.range.lower : c.range.celerity / 200.0;
  c.p[FourDof::kFn] = c.range.celerity;
  if (!std::isfinite(model.propeller_rate(c.p)))
    throw cont::NumericalError(
        kBroachingThreshold,
        "no propeller rate gives the celerity's Froude number " + std::to_string(c.range.celerity));
  const double width = c.range.celerity - fn_start;
  c.lo = fn_start + 1e-3 * width;
  c.hi = c.range.celerity - 1e-3 * width;
  c.scale = broaching_state_scale(model);
  c.search = threshold_search(model, c.p, settings, c.scale);
  c.bracket.tolerance = settings.bracket_tolerance;
  c.bvp.endpoint_distance = settings.endpoint_distance;
  c.bvp.scale = c.scale;
  c.bvp.adapt_passes = 1;  // a second pass moves Fn_cr by < 1e-13 (a2-purse-seiner)

  return c;
}

void record_bracket(const cont::ThresholdBracket& br, BroachingThreshold& out) {
  out.bracket_lo = br.lo;
  out.bracket_hi = br.hi;
  out.fate_lo = br.at_lo.outcome;
  out.fate_hi = br.at_hi.outcome;
  out.manifolds += br.evaluations;
}

BroachingThreshold case_header(const FourDof& model, const CaseSearch& c, double course,
                               double steepness) {
  BroachingThreshold out;
  out.course = course;
  out.steepness = steepness;
  out.lambda_over_l = model.options().lambda_over_l;
  out.fn_celerity = c.range.celerity;
  out.fn_existence = c.range.lower;
  return out;
}

// The search of `c` on the invariant subspace `sub`: states restricted, each fate evaluated on
// the lifted state.
cont::ConnectionSearch restricted(const cont::ConnectionSearch& whole,
                                  const cont::InvariantSubspace& sub) {
  cont::ConnectionSearch r = whole;
  r.shift = sub.restrict(whole.shift);
  r.source_guess = sub.restrict(whole.source_guess);
  const auto guess_at = whole.source_guess_at;
  r.source_guess_at = [guess_at, &sub](const cont::Vec& q) { return sub.restrict(guess_at(q)); };
  r.manifold.scale = sub.restrict(whole.manifold.scale);
  r.manifold.orientation = sub.restrict(whole.manifold.orientation);
  const auto fates = whole.fates;
  r.fates = [fates, &sub](const cont::Saddle& source, const cont::Saddle& target,
                          const cont::Vec& q) {
    cont::Saddle s = source, t = target;
    s.x = sub.lift(source.x);
    t.x = sub.lift(target.x);
    cont::ManifoldFates f = fates(s, t, q);
    for (cont::FateEvent& e : f.events)
      e.g = [g = e.g, &sub](const cont::Vec& x) { return g(sub.lift(x)); };
    if (f.section)
      f.section->g = [g = f.section->g, &sub](const cont::Vec& x) { return g(sub.lift(x)); };
    return f;
  };
  return r;
}

cont::ConnectingOrbit lifted(const cont::ConnectingOrbit& o, const cont::InvariantSubspace& sub) {
  cont::ConnectingOrbit w = o;
  w.values = sub.lift_columns(o.values);
  w.source = sub.lift(o.source);
  w.target = sub.lift(o.target);
  if (o.shifted()) w.shift = sub.lift_direction(o.shift);
  return w;
}

// Bracket over the whole range, then the BVP from the manifold at the end with the smaller
// |gap| (the closer to the connection, as cont::connection_threshold). The mesh resolves the
// fastest oscillation of the target (the roll mode) with at least 4 intervals per period.
// At chi_c = 0 the whole computation runs in the symmetric subspace (xi_G, u), invariant there
// for a port-starboard symmetric hull (v = chi = r = phi = p = delta = 0; checked at the crest
// saddle), and the orbit is lifted: the same collocation equations without the lateral rows,
// a quarter of the unknowns.
BroachingThreshold bracket_then_bvp(const FourDof& model, double course, double steepness,
                                    const BroachingSettings& settings) {
  CaseSearch c = case_search(model, course, steepness, settings);
  BroachingThreshold out = case_header(model, c, course, steepness);
  std::optional<cont::InvariantSubspace> sym;
  if (course == 0.0) {
    sym.emplace(model, std::vector<int>{FourDof::kPosition, FourDof::kSurge},
                cont::Vec::Zero(model.dim()));
    if (sym->invariance_defect(sym->restrict(c.search.source_guess), c.p) > 1e-12) sym.reset();
  }
  const cont::VectorField& field = sym ? static_cast<const cont::VectorField&>(*sym) : model;
  const cont::ConnectionSearch search = sym ? restricted(c.search, *sym) : c.search;
  if (sym) c.bvp.scale = sym->restrict(c.bvp.scale);
  cont::ConnectionBracket b;
  try {
    b = cont::bracket_connection(field, c.p, search, c.lo, c.hi, c.bracket);
  } catch (const cont::InputError& e) {
    // The same fate at both ends: a threshold outside (lo, hi), not a bad input.
    throw cont::NumericalError(kBroachingThreshold, e.what());
  }
  const cont::ThresholdBracket& br = b.bracket;
  record_bracket(br, out);
  out.fn_cr = br.estimate();
  const cont::ManifoldGap& closer = std::abs(br.at_lo.gap) <= std::abs(br.at_hi.gap) ? b.lo : b.hi;
  try {
    cont::ConnectingOrbit guess = cont::connection_guess(field, closer, c.bvp);
    // The target's eigenvalues in the whole state space (the roll mode included).
    cont::Mat jac;
    model.jacobian(0.0, sym ? sym->lift(closer.target.x) : closer.target.x, closer.parameters, jac,
                   nullptr);
    const cont::CVec eigenvalues = Eigen::EigenSolver<cont::Mat>(jac, false).eigenvalues();
    double omega = 0.0;
    for (const cont::Complex& l : eigenvalues) omega = std::max(omega, std::abs(l.imag()));
    const int needed = static_cast<int>(std::ceil(4.0 * guess.T * omega / (2.0 * ship::kPi)));
    if (needed > c.bvp.intervals) {
      c.bvp.intervals = std::min(needed, 2000);
      guess = cont::connection_guess(field, closer, c.bvp);
    }
    guess.shift = search.shift;
    cont::ConnectingOrbit orbit = cont::solve_connection(field, guess, FourDof::kFn, c.bvp);
    if (sym) orbit = lifted(orbit, *sym);
    const double fn = orbit.parameters[FourDof::kFn];
    const double slack = 0.1 * br.width() + 1e-8 * (1.0 + std::abs(fn));
    if (!(fn >= br.lo - slack && fn <= br.hi + slack))
      throw cont::NumericalError(kBroachingThreshold, "the BVP's Fn " + std::to_string(fn) +
                                                          " lies outside the bracket (T = " +
                                                          std::to_string(orbit.T) + " s)");
    out.fn_cr = fn;
    out.orbit = orbit;
    out.truncation_time = orbit.T;
    out.bvp = true;
  } catch (const cont::NumericalError& e) {
    out.bvp_failure = e.what();
  }
  return out;
}

// Certifies a continued connecting orbit at its course: the bracket of the manifold's fates in
// a window around its Fn (+-bvp_tolerance, or +-certificate_radius; widened tenfold until the
// ends differ), refined to the bracket tolerance (or to the window 2 certificate_radius: two
// manifolds when the orbit is that close); the orbit's Fn must lie in it.
BroachingThreshold certified(const FourDof& model, const cont::ConnectingOrbit& orbit,
                             const BroachingSettings& settings, int manifolds_before) {
  const double course = orbit.parameters[FourDof::kCourse];
  const double steepness = orbit.parameters[FourDof::kSteepness];
  const CaseSearch c = case_search(model, course, steepness, settings);
  BroachingThreshold out = case_header(model, c, course, steepness);
  out.manifolds = manifolds_before;
  const double fn = orbit.parameters[FourDof::kFn];
  const double radius = settings.certificate_radius;
  cont::BracketSettings refine = c.bracket;
  if (radius > 0.0) refine.tolerance = 2.0 * radius * (1.0 + 1e-9);
  for (double w = radius > 0.0 ? radius : settings.bvp_tolerance;; w *= 10.0) {
    const double lo = std::max(c.lo, fn - w), hi = std::min(c.hi, fn + w);
    try {
      const cont::ConnectionBracket b =
          cont::bracket_connection(model, c.p, c.search, lo, hi, refine);
      record_bracket(b.bracket, out);
      break;
    } catch (const cont::InputError&) {
      if (lo == c.lo && hi == c.hi)
        throw cont::NumericalError(kBroachingThreshold,
                                   "the same fate at both ends of the search range");
    }
  }
  // The continued orbit keeps the truncation time of the symmetric one, which off the
  // symmetry plane leaves the weakly damped roll mode at its end: where its Fn misses the
  // bracket by more than bvp_tolerance it is lengthened (twice, doubling T) while that brings
  // it closer (each lengthening costs a BVP on a twice longer interval).
  const auto distance = [&](double q) {
    return std::max({0.0, out.bracket_lo - q, q - out.bracket_hi});
  };
  cont::ConnectingOrbit best = orbit;
  cont::ConnectionSettings bvp = c.bvp;
  for (int i = 0; i < 2 && distance(best.parameters[FourDof::kFn]) > settings.bvp_tolerance; ++i) {
    try {
      cont::ConnectingOrbit longer =
          cont::lengthen_connection(model, best, 2.0 * best.T, FourDof::kFn, bvp);
      if (distance(longer.parameters[FourDof::kFn]) >= distance(best.parameters[FourDof::kFn]))
        break;
      best = std::move(longer);
    } catch (const cont::NumericalError&) {
      break;
    }
  }
  const double q = best.parameters[FourDof::kFn];
  out.fn_cr = q;
  out.bvp_bracket_distance = distance(q);
  if (out.bvp_bracket_distance <= settings.bvp_tolerance) {
    out.orbit = best;
    out.truncation_time = best.T;
    out.bvp = true;
  } else {
    out.fn_cr = 0.5 * (out.bracket_lo + out.bracket_hi);
    out.orbit = best;  // kept (bvp = false): e.g. to continue it further
    out.truncation_time = best.T;
    out.bvp_failure = "the continued connecting orbit's Fn " + std::to_string(q) +
                      " lies farther than " + std::to_string(settings.bvp_tolerance) +
                      " from the bracket of the manifold's fates";
  }
  return out;
}

}  // namespace

BroachingThreshold broaching_threshold(const FourDof& model, double course, double steepness,
                                       const BroachingSettings& settings) {
  check_case(course, steepness);
  if (!(settings.certificate_radius >= 0.0 && settings.certificate_radius < 1e-2))
    throw cont::InputError(kBroachingThreshold, "certificate_radius", "must be in [0, 1e-2)");
  if (model.frozen_rudder())
    throw cont::InputError(kBroachingThreshold, "model", "needs the autopilot variant of FourDof");
  // At chi_c = 0 the connection lies in the symmetric subspace (v = chi = r = phi = p = delta
  // = 0): the lateral modes, the roll mode with its weak damping included, are not excited,
  // and bracket and BVP are quick. Off it, the orbit is continued in chi_c from there
  // (broaching_threshold_from).
  const BroachingThreshold symmetric = bracket_then_bvp(model, 0.0, steepness, settings);
  if (course == 0.0) return symmetric;
  return broaching_threshold_from(model, symmetric, course, settings);
}

BroachingThreshold broaching_threshold_from(const FourDof& model,
                                            const BroachingThreshold& symmetric, double course,
                                            const BroachingSettings& settings) {
  const double steepness = symmetric.steepness;
  check_case(course, steepness);
  if (course == symmetric.course) return symmetric;
  // In steps of at most 1 deg, then certified by a bracket of the manifold's fates around its
  // value: a bracket over the whole range would follow many slowly decaying roll oscillations.
  if (!symmetric.bvp) return bracket_then_bvp(model, course, steepness, settings);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::abs(course - symmetric.course) / (kCourseStep))));
  std::vector<double> path(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i)
    path[static_cast<std::size_t>(i)] = symmetric.course + (course - symmetric.course) * i / steps;
  cont::NewtonSettings newton;
  newton.max_iterations = 30;
  const auto at =
      cont::connection_line(model, symmetric.orbit, FourDof::kCourse, path, FourDof::kFn, newton);
  if (!at.back()) return bracket_then_bvp(model, course, steepness, settings);
  if (!settings.certify) {
    BroachingThreshold out = symmetric;
    out.course = course;
    out.fn_cr = at.back()->parameters[FourDof::kFn];
    out.orbit = *at.back();
    out.bracket_lo = out.bracket_hi = kNaN;
    out.fate_lo.clear();
    out.fate_hi.clear();
    const SurfRidingRange range =
        surf_riding_range(model, four_dof_parameters(model, 0.0, course, steepness));
    out.fn_existence = range.lower;
    out.fn_celerity = range.celerity;
    return out;
  }
  return certified(model, *at.back(), settings, symmetric.manifolds);
}

std::vector<BroachingThreshold> broaching_threshold_line(const FourDof& model,
                                                         std::span<const double> courses,
                                                         std::span<const double> steepness,
                                                         std::size_t* failures,
                                                         const BroachingSettings& settings) {
  if (failures) *failures = 0;
  std::vector<BroachingThreshold> out;
  if (courses.empty() || steepness.empty()) return out;
  if (courses.size() > 1 && steepness.size() > 1)
    throw cont::InputError(kBroachingThreshold, "line", "vary either the course or the steepness");
  for (double c : courses)
    for (double s : steepness) check_case(c, s);
  out.push_back(broaching_threshold(model, courses.front(), steepness.front(), settings));
  const bool along_course = courses.size() > 1;
  const std::span<const double> values = along_course ? courses : steepness;
  if (values.size() == 1) return out;
  if (!out.front().bvp) {  // no orbit to continue: bracket every case
    for (std::size_t j = 1; j < values.size(); ++j) {
      const double course = along_course ? courses[j] : courses.front();
      const double s = along_course ? steepness.front() : steepness[j];
      try {
        out.push_back(broaching_threshold(model, course, s, settings));
      } catch (const cont::NumericalError&) {
        BroachingThreshold t;
        t.course = course;
        t.steepness = s;
        t.lambda_over_l = out.front().lambda_over_l;
        t.fn_cr = t.bracket_lo = t.bracket_hi = kNaN;
        if (failures) ++*failures;
        out.push_back(std::move(t));
      }
    }
    return out;
  }
  cont::NewtonSettings newton;
  newton.max_iterations = 30;
  const auto at = cont::connection_line(model, out.front().orbit,
                                        along_course ? FourDof::kCourse : FourDof::kSteepness,
                                        values, FourDof::kFn, newton);
  for (std::size_t j = 1; j < values.size(); ++j) {
    BroachingThreshold t;
    t.course = along_course ? courses[j] : courses.front();
    t.steepness = along_course ? steepness.front() : steepness[j];
    t.lambda_over_l = out.front().lambda_over_l;
    const SurfRidingRange range =
        surf_riding_range(model, four_dof_parameters(model, 0.0, t.course, t.steepness));
    t.fn_existence = range.lower;
    t.fn_celerity = range.celerity;
    t.bracket_lo = t.bracket_hi = kNaN;
    if (at[j]) {
      t.bvp = true;
      t.fn_cr = at[j]->parameters[FourDof::kFn];
      t.truncation_time = at[j]->T;
      t.orbit = *at[j];
    } else {
      t.fn_cr = kNaN;
      if (failures) ++*failures;
    }
    out.push_back(std::move(t));
  }
  return out;
}

BroachingThresholdCurve broaching_threshold_curve(const FourDof& model, double course,
                                                  double steepness_from, double steepness_to,
                                                  std::span<const double> at,
                                                  const BroachingSettings& settings) {
  check_case(course, steepness_from);
  check_case(course, steepness_to);
  if (steepness_from == steepness_to)
    throw cont::InputError(kBroachingThreshold, "steepness", "the curve needs two different ends");
  BroachingThresholdCurve out;
  out.start = broaching_threshold(model, course, steepness_from, settings);
  // A continued orbit farther than bvp_tolerance from its bracket is still a connecting orbit
  // (its truncation error is larger): the curve starts from it, and says so (start.bvp false).
  if (out.start.orbit.values.size() == 0)
    throw cont::NumericalError(kBroachingThreshold,
                               "no connecting orbit to continue: " + out.start.bvp_failure);
  cont::ConnectionCurveSettings cs;
  cs.arclength.parameter_min = std::min(steepness_from, steepness_to);
  cs.arclength.parameter_max = std::max(steepness_from, steepness_to);
  cs.arclength.direction = steepness_to > steepness_from ? +1 : -1;
  cs.arclength.initial_step = 1e-3;
  cs.arclength.max_step = 0.05;
  cs.arclength.max_points = 400;
  // The target's leading stable rate is the weakly damped roll's (about 0.003 1/s for the A-2),
  // which no practical T resolves; the guard of continue_connection is off and the curve's
  // accuracy is that of the start's BVP against its bracket (tested against direct thresholds).
  cs.min_rate_times_T = 0.0;
  for (double s : at)
    cs.events.push_back(
        {"steepness " + std::to_string(s),
         [s](const cont::ConnectingOrbit& o) { return o.parameters[FourDof::kSteepness] - s; },
         false});
  const cont::ConnectionCurve curve =
      cont::continue_connection(model, out.start.orbit, FourDof::kSteepness, FourDof::kFn, cs);
  for (const cont::ConnectingOrbit& o : curve.orbits) {
    out.steepness.push_back(o.parameters[FourDof::kSteepness]);
    out.fn_cr.push_back(o.parameters[FourDof::kFn]);
  }
  for (std::size_t e : curve.events) {
    out.located_steepness.push_back(curve.orbits[e].parameters[FourDof::kSteepness]);
    out.located_fn.push_back(curve.orbits[e].parameters[FourDof::kFn]);
  }
  out.stop_reason = curve.stop_reason;
  out.failed = curve.failed;
  return out;
}

cont::Manifold broaching_manifold(const FourDof& model, const cont::Vec& p,
                                  const BroachingSettings& settings, double max_time,
                                  double output_spacing) {
  const auto pair = surf_riding_equilibria(model, p);
  const cont::Saddle saddle = cont::analyse_saddle(model, crest_saddle(model, p).x, p);
  const cont::Vec scale = broaching_state_scale(model);
  cont::ManifoldSettings ms;
  ms.scale = scale;
  ms.branches = +1;
  ms.orientation = cont::Vec::Zero(model.dim());
  ms.orientation[FourDof::kPosition] = -1.0;
  ms.max_time = max_time;
  ms.output_spacing = output_spacing;
  add_capture_fates(model, p, settings, pair->trough, scale, ms.events);
  for (cont::FateEvent& e : ms.events)
    if (e.name == "broached") e.terminal = false;  // followed on: to capsize or capture
  ms.events.push_back(cont::crossed_boundary(
      "thrown back (u < 0)", [](const cont::Vec& x) { return -x[FourDof::kSurge]; }, +1));
  // Periodic motion: the return map on the section half a wavelength behind the saddle.
  ms.section = cont::coordinate_section(FourDof::kPosition, saddle.x[FourDof::kPosition] - 0.5,
                                        cont::EventDirection::Falling, model.periodic_coordinates(),
                                        1e-6, +1);
  ms.section->name = "overtaken: periodic motion";
  return cont::grow_manifold(model, saddle, ms);
}

}  // namespace analyses
