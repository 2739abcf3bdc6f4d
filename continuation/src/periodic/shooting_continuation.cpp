#include "cont/periodic/shooting_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cont/arclength/pseudo_arclength.hpp"
#include "cont/core/errors.hpp"
#include "cont/newton/newton.hpp"

namespace cont {

namespace {

// Test functions of the multipliers (Kuznetsov 2004, sec. 10.3), normalised to [-1, 1] so that
// huge multipliers do not overflow them:
//   PD: prod_i (1 + mu_i) / (1 + |mu_i|)   (det(M + I) up to a positive factor): its sign
//       changes exactly when a real multiplier crosses -1, and it is smooth through the crossing
//       even where two real multipliers are close (tracking "the multiplier nearest the last
//       one" jumps between them there);
//   NS: prod over Im mu > 0 of (|mu| - 1) / (|mu| + 1): the sign changes when a complex pair
//       crosses the unit circle (continuous while the set of complex pairs does not change).
double flip_test(const CVec& mu) {
  Complex product(1.0, 0.0);
  for (const Complex& z : mu) product *= (1.0 + z) / (1.0 + std::abs(z));
  return product.real();
}
// A multiplier is complex if its imaginary part exceeds the rounding of std::polar(r, pi).
bool is_complex(const Complex& z) {
  return std::abs(z.imag()) > 1e-13 * std::abs(z);
}
int count_torus(const CVec& mu) {  // complex multipliers outside the unit circle
  int c = 0;
  for (const Complex& z : mu) c += (is_complex(z) && std::abs(z) > 1.0);
  return c;
}
double torus_test(const CVec& mu) {
  double product = 1.0;
  for (const Complex& z : mu)
    if (is_complex(z) && z.imag() > 0.0) product *= (std::abs(z) - 1.0) / (std::abs(z) + 1.0);
  return product;
}
Complex closest(const CVec& mu, Complex target, bool real_only, bool complex_only) {
  Complex best(std::numeric_limits<double>::infinity(), 0.0);
  for (const Complex& z : mu) {
    if (real_only && is_complex(z)) continue;
    if (complex_only && !(is_complex(z) && z.imag() > 0.0)) continue;
    if (std::abs(z - target) < std::abs(best - target)) best = z;
  }
  return best;
}

std::string label(PointType type) {
  switch (type) {
    case PointType::Fold:
      return "LPC";
    case PointType::PeriodDoubling:
      return "PD";
    case PointType::NeimarkSacker:
      return "NS";
    default:
      return to_label(type);
  }
}

class ShootingTracer {
 public:
  ShootingTracer(const VectorField& field, const PeriodicOrbit& start, int free,
                 const OrbitSettings& settings, const ShootingSettings& shooting)
      : field_(field),
        free_(free),
        settings_(settings),
        start_parameter_(start.parameters[free]),
        problem_(field, start, {free}, settings.subharmonic, shooting),
        stepper_(problem_, settings.arclength, problem_.num_unknowns() - 1) {}

  /// Unknowns of the problem (states at the nodes, T, free parameter) on the curve.
  Vec pack_solution(const Vec& fixed_solution) const {
    Vec u(problem_.num_unknowns());
    u.head(fixed_solution.size()) = fixed_solution;
    u[u.size() - 1] = start_parameter_;
    return u;
  }

  OrbitBranch run(const Vec& u0) {
    OrbitBranch branch;
    branch.model = field_.name();
    branch.kind = "periodic orbits (multiple shooting)";
    branch.state_names = field_.state_names();
    branch.parameter_names = field_.parameters().names();
    branch.free_parameters = {free_};
    branch.extra_names = {"period", "amplitude"};
    const auto& arc = settings_.arclength;
    const auto& integ = problem_.settings().integrator;
    branch.settings = {{"initial_step", arc.initial_step},
                       {"min_step", arc.min_step},
                       {"max_step", arc.max_step},
                       {"max_points", arc.max_points},
                       {"segments", problem_.segments()},
                       {"rtol", integ.rtol},
                       {"atol", integ.atol},
                       {"residual_tolerance", arc.newton.residual_tolerance}};

    problem_.accept(u0);  // phase reference on the orbit itself
    ArcPoint a = stepper_.start(u0, arc.direction);
    Monitored ma = monitor(a);
    add(branch, ma, PointType::Start, {});
    double ds = arc.initial_step;
    while (static_cast<int>(branch.points.size()) < arc.max_points) {
      std::string why;
      auto next = stepper_.step(a, ds, &why);
      if (!next) {
        branch.stop_reason = "step size fell below min_step " + format_number(arc.min_step) +
                             " at " + parameter_name() + " = " + format_number(parameter(a)) +
                             "; last failure: " + why;
        branch.failed = true;
        break;
      }
      const double pb = parameter(*next);
      const bool out = pb > arc.parameter_max || pb < arc.parameter_min;
      std::optional<ArcPoint> end;
      if (out) {
        const double bound = pb > arc.parameter_max ? arc.parameter_max : arc.parameter_min;
        end = locate_on_segment(
            stepper_, a, next->step, parameter(a) - bound, pb - bound,
            [&](const ArcPoint& q) { return parameter(q) - bound; },
            1e-12 * (1 + std::abs(next->step)));
        if (!end) end = next;
        branch.stop_reason = "parameter bound " + parameter_name() + " = " + format_number(bound);
      }
      const ArcPoint& b = end ? *end : *next;
      Monitored mb = monitor(b);
      detect_and_locate(branch, ma, mb);
      if (end) {
        add(branch, mb, PointType::End, {});
        return branch;
      }
      add(branch, mb, PointType::Regular, {});
      if (problem_.period(b.u) > settings_.max_period) {
        branch.stop_reason = "period " + format_number(problem_.period(b.u)) +
                             " above max_period " + format_number(settings_.max_period);
        mark_end(branch);
        return branch;
      }
      // New phase reference; the tangent of the updated problem at b (see orbit_continuation).
      problem_.accept(b.u);
      a = b;
      a.tangent = stepper_.tangent(a.u, a.tangent);
      ma = std::move(mb);
      ma.point.tangent = a.tangent;
    }
    if (branch.stop_reason.empty())
      branch.stop_reason = "point budget of " + std::to_string(arc.max_points) + " points";
    mark_end(branch);
    return branch;
  }

 private:
  struct Monitored {
    ArcPoint point;
    FloquetMultipliers floquet;
  };

  double parameter(const ArcPoint& p) const { return p.u[p.u.size() - 1]; }
  std::string parameter_name() const { return field_.parameters()[free_].name; }

  Monitored monitor(const ArcPoint& p) const {
    Monitored m{p, {}};
    if (settings_.compute_floquet) m.floquet = shooting_multipliers(problem_, p.u);
    return m;
  }

  void add(OrbitBranch& branch, const Monitored& m, PointType type,
           std::map<std::string, double> data) const {
    PeriodicOrbit orbit = problem_.unpack(m.point.u);
    orbit.floquet = m.floquet;
    Point p;
    p.x = orbit.values.col(0);
    p.p = orbit.parameters;
    p.arclength = m.point.arclength;
    p.eigenvalues = m.floquet.values;
    p.unstable = m.floquet.unstable;
    p.newton_iterations = m.point.iterations;
    p.step = m.point.step;
    p.extra = Vec(2);
    p.extra << orbit.period, orbit.amplitude().maxCoeff();
    p.type = type;
    branch.points.push_back(std::move(p));
    branch.orbits.push_back(std::move(orbit));
    if (type != PointType::Regular) {
      if (m.floquet.autonomous && std::isfinite(m.floquet.trivial_error))
        data["trivial_multiplier_error"] = m.floquet.trivial_error;
      branch.special_points.push_back(
          {type, branch.points.size() - 1, label(type), std::move(data)});
    }
  }

  void mark_end(OrbitBranch& branch) const {
    if (branch.points.size() < 2 || branch.points.back().type != PointType::Regular) return;
    branch.points.back().type = PointType::End;
    branch.special_points.push_back({PointType::End, branch.points.size() - 1, "EP", {}});
  }

  // As for collocation (OrbitSettings::floquet_tolerance): PD and NS only where the trivial
  // multiplier is at 1; the first orbit where it is not is reported once in the warnings.
  bool multipliers_trusted(OrbitBranch& branch, const Monitored& m) {
    if (!m.floquet.autonomous || m.floquet.trivial_error <= settings_.floquet_tolerance)
      return true;
    if (!warned_inaccurate_) {
      warned_inaccurate_ = true;
      branch.warnings.push_back(
          "Floquet multipliers inaccurate from " + parameter_name() + " = " +
          format_number(parameter(m.point)) + ", period " +
          format_number(problem_.period(m.point.u)) +
          " on (|mu_trivial - 1| = " + format_number(m.floquet.trivial_error) +
          " > floquet_tolerance " + format_number(settings_.floquet_tolerance) +
          "): period doublings and Neimark-Sacker points not detected there");
    }
    return false;
  }

  void detect_and_locate(OrbitBranch& branch, const Monitored& a, const Monitored& b) {
    struct Found {
      PointType type;
      Monitored m;
      std::map<std::string, double> data;
    };
    std::vector<Found> found;
    const double ds = b.point.step;
    const double tol = 1e-11 * (1.0 + std::abs(ds));
    auto locate = [&](double fa, double fb, auto&& phi) {
      return locate_on_segment(stepper_, a.point, ds, fa, fb, phi, tol);
    };
    const int n = static_cast<int>(a.point.u.size());
    if (settings_.detect_folds && a.point.tangent[n - 1] * b.point.tangent[n - 1] < 0) {
      auto p = locate(a.point.tangent[n - 1], b.point.tangent[n - 1],
                      [&](const ArcPoint& q) { return q.tangent[n - 1]; });
      if (p) found.push_back({PointType::Fold, monitor(*p), {}});
    }
    if (settings_.compute_floquet && a.floquet.values.size() && b.floquet.values.size() &&
        multipliers_trusted(branch, a) && multipliers_trusted(branch, b)) {
      const CVec& ma = a.floquet.values;
      const CVec& mb = b.floquet.values;
      if (settings_.detect_period_doubling) {
        const double fa = flip_test(ma), fb = flip_test(mb);
        if (fa * fb < 0) {
          auto phi = [&](const ArcPoint& q) { return flip_test(monitor(q).floquet.values); };
          auto p = locate(fa, fb, phi);
          if (p) {
            Monitored m = monitor(*p);
            const Complex mu = closest(m.floquet.values, -1.0, true, false);
            found.push_back({PointType::PeriodDoubling, std::move(m), {{"multiplier", mu.real()}}});
          }
        }
      }
      if (settings_.detect_neimark_sacker && std::abs(count_torus(ma) - count_torus(mb)) == 2) {
        const double fa = torus_test(ma), fb = torus_test(mb);
        auto phi = [&](const ArcPoint& q) { return torus_test(monitor(q).floquet.values); };
        auto p = fa * fb < 0 ? locate(fa, fb, phi) : std::nullopt;
        if (p) {
          Monitored m = monitor(*p);
          const Complex mu = closest(m.floquet.values, Complex(0.0, 1.0), false, true);
          found.push_back(
              {PointType::NeimarkSacker, std::move(m), {{"rotation_angle", std::arg(mu)}}});
        }
      }
    }
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
      return std::abs(x.m.point.arclength) < std::abs(y.m.point.arclength);
    });
    for (Found& f : found) add(branch, f.m, f.type, std::move(f.data));
  }

  const VectorField& field_;
  int free_;
  const OrbitSettings& settings_;
  double start_parameter_;
  MultipleShootingProblem problem_;
  PseudoArclength stepper_;
  bool warned_inaccurate_ = false;
};

}  // namespace

PeriodicOrbit correct_shooting_orbit(const VectorField& field, const PeriodicOrbit& guess,
                                     const ShootingSettings& shooting, const NewtonSettings& newton,
                                     int subharmonic) {
  MultipleShootingProblem problem(field, guess, {}, subharmonic, shooting);
  NewtonResult r = newton_solve(problem, problem.pack(guess), newton);
  if (!r.converged)
    throw NumericalError(
        "periodic orbit Newton (multiple shooting, K = " + std::to_string(problem.segments()) +
            " segments, rtol = " + format_number(shooting.integrator.rtol) + ")",
        r.diagnostics());
  PeriodicOrbit orbit = problem.unpack(r.u);
  orbit.floquet = shooting_multipliers(problem, r.u);
  return orbit;
}

FloquetMultipliers shooting_floquet_multipliers(const VectorField& field,
                                                const PeriodicOrbit& orbit,
                                                const ShootingSettings& shooting, int subharmonic) {
  MultipleShootingProblem problem(field, orbit, {}, subharmonic, shooting);
  return shooting_multipliers(problem, problem.pack(orbit));
}

OrbitBranch continue_shooting_orbits(const VectorField& field, const PeriodicOrbit& start,
                                     int free_parameter, const OrbitSettings& settings,
                                     const ShootingSettings& shooting) {
  if (free_parameter < 0 || free_parameter >= field.parameters().size())
    throw InputError("continue_shooting_orbits", "free_parameter",
                     "index " + std::to_string(free_parameter) + " is not a parameter of '" +
                         field.name() + "'");
  MultipleShootingProblem fixed(field, start, {}, settings.subharmonic, shooting);
  NewtonResult r = newton_solve(fixed, fixed.pack(start), settings.arclength.newton);
  if (!r.converged)
    throw NumericalError("periodic orbit Newton (multiple shooting, K = " +
                             std::to_string(fixed.segments()) + " segments)",
                         r.diagnostics());
  // The free-parameter problem has the same nodes: its start is Newton's solution itself (not a
  // re-sampling of it), so the first tangent is taken on the curve.
  ShootingTracer tracer(field, start, free_parameter, settings, shooting);
  return tracer.run(tracer.pack_solution(r.u));
}

}  // namespace cont
