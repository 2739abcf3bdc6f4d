// One-parameter continuation of equilibria with stability and special points.
//
// At every accepted point: eigenvalues of f_x (stability), the fold test function (the
// parameter component of the unit tangent), the branch-point test function (BranchPointTest)
// and the user events. A sign change between two points is located on the segment by the
// Illinois method with every trial point corrected onto the branch; folds and Hopf points are
// then refined by Newton on their minimally augmented systems.
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/linalg/eigenvalues.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "cont/arclength/pseudo_arclength.hpp"
#include "cont/bifurcation/branch_point_test.hpp"
#include "cont/bifurcation/fold_system.hpp"
#include "cont/bifurcation/hopf_system.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_problem.hpp"
#include "cont/newton/newton.hpp"

namespace cont {

namespace {

struct Stability {
  CVec eigenvalues;
  int unstable = -1;
  int unstable_complex = -1;  // eigenvalues with Re > 0 and Im != 0
};

Stability stability_of(const Mat& fx) {
  Stability s;
  s.eigenvalues = eigenvalues_by_real_part(fx);
  if (s.eigenvalues.size() == 0) return s;
  s.unstable = 0;
  s.unstable_complex = 0;
  for (const Complex& l : s.eigenvalues)
    if (l.real() > 0) {
      ++s.unstable;
      if (l.imag() != 0.0) ++s.unstable_complex;
    }
  return s;
}

// The complex eigenvalue (Im > 0) of `eigenvalues` closest to `target`.
std::optional<Complex> closest_complex(const CVec& eigenvalues, Complex target) {
  std::optional<Complex> best;
  for (const Complex& l : eigenvalues)
    if (l.imag() > 0 && (!best || std::abs(l - target) < std::abs(*best - target))) best = l;
  return best;
}
std::optional<Complex> critical_complex(const CVec& eigenvalues) {
  std::optional<Complex> best;
  for (const Complex& l : eigenvalues)
    if (l.imag() > 0 && (!best || std::abs(l.real()) < std::abs(best->real()))) best = l;
  return best;
}

class Tracer {
 public:
  Tracer(const VectorField& field, const EquilibriumProblem& problem,
         const EquilibriumSettings& settings)
      : field_(field),
        problem_(problem),
        settings_(settings),
        stepper_(problem, settings.arclength, field.dim()),
        n_(field.dim()) {}

  Branch run(ArcPoint start) {
    Branch branch = empty_branch();
    // Unused (and never factorised) when branch points are not detected.
    std::optional<BranchPointTest> bp_storage;
    if (settings_.detect_branch_points)
      bp_storage.emplace(problem_, start, settings_.arclength.newton.linear_solver);
    BranchPointTest* bp_test = bp_storage ? &*bp_storage : nullptr;
    Monitored a = monitor(start, bp_test);
    add_point(branch, a, PointType::Start);
    double ds = settings_.arclength.initial_step;
    const auto& arc = settings_.arclength;
    while (static_cast<int>(branch.points.size()) < arc.max_points) {
      std::string why;
      auto next = stepper_.step(a.point, ds, &why);
      if (!next) {
        branch.stop_reason = "step size fell below min_step " + num(arc.min_step) + " at " +
                             parameter_name() + " = " + num(parameter(a.point)) +
                             "; last failure: " + why;
        branch.failed = true;
        break;
      }
      // Parameter bounds: locate the exact boundary point and stop there.
      const double pb = parameter(*next);
      const double bound = pb > arc.parameter_max   ? arc.parameter_max
                           : pb < arc.parameter_min ? arc.parameter_min
                                                    : std::numeric_limits<double>::quiet_NaN();
      Monitored b;
      std::optional<ArcPoint> end;
      if (!std::isnan(bound)) {
        end = locate_on_segment(
            stepper_, a.point, next->step, parameter(a.point) - bound, pb - bound,
            [&](const ArcPoint& p) { return parameter(p) - bound; },
            1e-14 * (1 + std::abs(next->step)));
        if (end) {
          end->u[n_] =
              bound;  // exact to rounding: the located point is at the bound within tolerance
          b = monitor(*end, bp_test);
        }
      } else {
        b = monitor(*next, bp_test);
      }
      if (!std::isnan(bound) && !end) {
        branch.stop_reason = "could not locate the parameter bound " + num(bound);
        branch.failed = true;
        break;
      }
      detect_and_locate(branch, a, b, bp_test);
      if (end) {
        add_point(branch, b, PointType::End);
        branch.stop_reason = "parameter bound " + parameter_name() + " = " + num(bound);
        return branch;
      }
      add_point(branch, b, PointType::Regular);
      if (settings_.detect_branch_points) {
        try {
          bp_test->update(b.point);
        } catch (const NumericalError&) {
          bp_test->reset(b.point);
        }
        b.bp = bp_value(b.point, bp_test);
      }
      a = std::move(b);
    }
    if (branch.stop_reason.empty())
      branch.stop_reason = "point budget of " + std::to_string(arc.max_points) + " points";
    mark_end(branch);
    return branch;
  }

 private:
  struct Monitored {
    ArcPoint point;
    Stability stability;
    double fold = 0.0;  // parameter component of the tangent
    double bp = 0.0;    // branch-point test function
    std::vector<double> events;
  };

  static std::string num(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
  }
  double parameter(const ArcPoint& p) const { return p.u[n_]; }
  std::string parameter_name() const {
    return field_.parameters()[problem_.free_parameters()[0]].name;
  }
  bool stability_enabled() const {
    return settings_.compute_stability && n_ <= settings_.max_stability_dimension;
  }

  Stability stability_at(const ArcPoint& p) const {
    if (!stability_enabled()) return {};
    Mat fx;
    field_.jacobian(0.0, p.u.head(n_), problem_.parameters(p.u), fx, nullptr);
    return stability_of(fx);
  }

  // The branch-point test function, NaN if its bordered matrix is singular (a pole of g).
  static double bp_value(const ArcPoint& p, const BranchPointTest* bp_test) {
    if (!bp_test) return 0.0;
    try {
      return bp_test->evaluate(p).g;
    } catch (const NumericalError&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  }

  Monitored monitor(const ArcPoint& p, const BranchPointTest* bp_test) const {
    Monitored m;
    m.point = p;
    m.stability = stability_at(p);
    m.fold = p.tangent[n_];
    if (settings_.detect_branch_points) m.bp = bp_value(p, bp_test);
    const Vec x = p.u.head(n_), par = problem_.parameters(p.u);
    for (const Event& e : settings_.events) m.events.push_back(e.function(x, par));
    return m;
  }

  Branch empty_branch() const {
    Branch b;
    b.model = field_.name();
    b.kind = "equilibria";
    b.state_names = field_.state_names();
    b.parameter_names = field_.parameters().names();
    b.free_parameters = problem_.free_parameters();
    const auto& arc = settings_.arclength;
    b.settings = {{"initial_step", arc.initial_step},
                  {"min_step", arc.min_step},
                  {"max_step", arc.max_step},
                  {"max_points", arc.max_points},
                  {"max_angle", arc.max_angle},
                  {"residual_tolerance", arc.newton.residual_tolerance},
                  {"step_tolerance", arc.newton.step_tolerance},
                  {"corrector_max_iterations", arc.corrector_max_iterations}};
    return b;
  }

  Point make_point(const ArcPoint& a, const Stability& s, PointType type) const {
    Point p;
    p.x = a.u.head(n_);
    p.p = problem_.parameters(a.u);
    p.arclength = a.arclength;
    p.eigenvalues = s.eigenvalues;
    p.unstable = s.unstable;
    p.newton_iterations = a.iterations;
    p.step = a.step;
    p.type = type;
    return p;
  }

  void add_point(Branch& branch, const Monitored& m, PointType type) const {
    branch.points.push_back(make_point(m.point, m.stability, type));
    if (type == PointType::Start || type == PointType::End) {
      SpecialPoint sp;
      sp.type = type;
      sp.index = branch.points.size() - 1;
      sp.label = to_label(type);
      branch.special_points.push_back(sp);
    }
  }

  void mark_end(Branch& branch) const {
    if (branch.points.size() < 2) return;
    Point& last = branch.points.back();
    if (last.type != PointType::Regular) return;
    last.type = PointType::End;
    SpecialPoint sp;
    sp.type = PointType::End;
    sp.index = branch.points.size() - 1;
    sp.label = to_label(PointType::End);
    branch.special_points.push_back(sp);
  }

  struct Located {
    PointType type;
    std::string label;
    ArcPoint point;
    Stability stability;
    std::map<std::string, double> data;
  };

  void detect_and_locate(Branch& branch, const Monitored& a, const Monitored& b,
                         const BranchPointTest* bp_test) {
    std::vector<Located> found;
    const double ds = b.point.step;
    // Arclength resolution of the located points; folds and Hopf points are then refined by
    // Newton on their defining systems to the corrector tolerance.
    const double tol = 1e-11 * (1.0 + std::abs(ds));
    auto locate = [&](double fa, double fb, auto&& phi) {
      return locate_on_segment(stepper_, a.point, ds, fa, fb, phi, tol);
    };
    std::vector<std::string> warnings;

    if (settings_.detect_folds && a.fold * b.fold < 0) {
      auto p = locate(a.fold, b.fold, [&](const ArcPoint& q) { return q.tangent[n_]; });
      if (p) found.push_back(refine_fold(*p));
    }
    if (settings_.detect_branch_points && a.bp * b.bp < 0) {
      auto p = locate(a.bp, b.bp, [&](const ArcPoint& q) { return bp_value(q, bp_test); });
      // g = -1 / (c^T M^-1 b) changes sign at zeros (M singular: a branch point) and at poles
      // (c^T adj(M) b = 0, an artefact of the borders). Only a zero makes |g| small.
      const double g = p ? bp_value(*p, bp_test) : std::numeric_limits<double>::quiet_NaN();
      if (p && std::abs(g) < 1e-3 * std::min(std::abs(a.bp), std::abs(b.bp))) {
        Located l{
            PointType::BranchPoint, to_label(PointType::BranchPoint), *p, stability_at(*p), {}};
        l.data["test_function"] = g;
        found.push_back(std::move(l));
      }
    }
    if (settings_.detect_hopf && stability_enabled() && a.stability.unstable_complex >= 0 &&
        b.stability.unstable_complex >= 0 &&
        std::abs(a.stability.unstable_complex - b.stability.unstable_complex) == 2) {
      auto la = critical_complex(a.stability.eigenvalues);
      auto lb = critical_complex(b.stability.eigenvalues);
      if (la && lb && la->real() * lb->real() < 0) {
        Complex tracked = *la;
        auto p = locate(la->real(), lb->real(), [&](const ArcPoint& q) {
          const auto l = closest_complex(stability_at(q).eigenvalues, tracked);
          if (l) tracked = *l;
          return tracked.real();
        });
        if (p) found.push_back(refine_hopf(*p, tracked));
      }
    }
    for (std::size_t k = 0; k < settings_.events.size(); ++k) {
      const double fa = a.events[k], fb = b.events[k];
      if (!(fa * fb < 0)) continue;
      const Event& e = settings_.events[k];
      auto p = locate(fa, fb, [&](const ArcPoint& q) {
        return e.function(q.u.head(n_), problem_.parameters(q.u));
      });
      if (p) {
        Located l{PointType::UserEvent, e.name, *p, stability_at(*p), {}};
        l.data["event_value"] = e.function(p->u.head(n_), problem_.parameters(p->u));
        found.push_back(std::move(l));
      }
    }
    std::sort(found.begin(), found.end(), [](const Located& x, const Located& y) {
      return std::abs(x.point.arclength) < std::abs(y.point.arclength);
    });
    for (Located& l : found) {
      Vec f;
      problem_.residual(l.point.u, f);
      l.data["location_residual"] = f.lpNorm<Eigen::Infinity>();
      branch.points.push_back(make_point(l.point, l.stability, l.type));
      SpecialPoint sp;
      sp.type = l.type;
      sp.index = branch.points.size() - 1;
      sp.label = l.label;
      sp.data = std::move(l.data);
      branch.special_points.push_back(std::move(sp));
    }
  }

  // Newton on the minimally augmented fold system from the secant-located point.
  Located refine_fold(const ArcPoint& located) {
    Located l{PointType::Fold, to_label(PointType::Fold), located, {}, {}};
    const Vec p = problem_.parameters(located.u);
    FoldSystem fold(field_, p, problem_.free_parameters(), located.u.head(n_));
    NewtonSettings newton = settings_.arclength.newton;
    newton.max_iterations = 12;
    NewtonResult r = newton_solve(fold, located.u, newton);
    const double moved = (r.u - located.u).norm();
    if (r.converged && moved < 1e-4 * (1.0 + located.u.norm())) {
      l.point.u = r.u;
      l.point.tangent = stepper_.tangent(r.u, located.tangent);
      l.data["refined_by_minimally_augmented_newton"] = 1;
      l.data["refinement_shift"] = moved;
    } else {
      l.data["refined_by_minimally_augmented_newton"] = 0;
    }
    l.stability = stability_at(l.point);
    // Quadratic coefficient of the fold normal form, a = w^T f_xx[v, v] / 2 (w^T v = 1 scaling
    // left to the reader: reported with unit v and w normalised so that w^T v = 1).
    return l;
  }

  // Newton on the minimally augmented Hopf system, kappa0 = omega^2 from the eigenvalue.
  Located refine_hopf(const ArcPoint& located, Complex eigenvalue) {
    Located l{PointType::Hopf, to_label(PointType::Hopf), located, {}, {}};
    const Vec p = problem_.parameters(located.u);
    double kappa = eigenvalue.imag() * eigenvalue.imag();
    try {
      HopfSystem hopf(field_, p, problem_.free_parameters(), located.u.head(n_), kappa);
      const Vec u0 = hopf.pack(located.u.head(n_), p, kappa);
      NewtonSettings newton = settings_.arclength.newton;
      newton.max_iterations = 12;
      NewtonResult r = newton_solve(hopf, u0, newton);
      const double moved = (r.u.head(n_ + 1) - located.u).norm();
      if (r.converged && moved < 1e-4 * (1.0 + located.u.norm()) && HopfSystem::kappa(r.u) > 0) {
        l.point.u = r.u.head(n_ + 1);
        l.point.tangent = stepper_.tangent(l.point.u, located.tangent);
        kappa = HopfSystem::kappa(r.u);
        l.data["refined_by_minimally_augmented_newton"] = 1;
        l.data["refinement_shift"] = moved;
      } else {
        l.data["refined_by_minimally_augmented_newton"] = 0;
      }
    } catch (const NumericalError&) {
      l.data["refined_by_minimally_augmented_newton"] = 0;
    }
    l.stability = stability_at(l.point);
    const double omega = std::sqrt(kappa);
    l.data["frequency"] = omega;
    l.data["period"] = 2 * kPi / omega;
    return l;
  }

  const VectorField& field_;
  const EquilibriumProblem& problem_;
  const EquilibriumSettings& settings_;
  PseudoArclength stepper_;
  int n_;
};

void check_free_parameter(const VectorField& field, const Vec& p, int free_parameter) {
  if (p.size() != field.parameters().size())
    throw std::invalid_argument("parameter vector of size " + std::to_string(p.size()) +
                                " for a model with " + std::to_string(field.parameters().size()) +
                                " parameters");
  if (free_parameter < 0 || free_parameter >= p.size())
    throw std::out_of_range("free parameter index " + std::to_string(free_parameter));
}

}  // namespace

Vec find_equilibrium(const VectorField& field, const Vec& x0, const Vec& p,
                     const NewtonSettings& newton) {
  EquilibriumProblem problem(field, p, {});
  NewtonResult r = newton_solve(problem, x0, newton);
  if (!r.converged)
    throw NumericalError("equilibrium Newton (" + field.name() + ")", r.diagnostics());
  return r.u;
}

Branch continue_equilibria(const VectorField& field, const Vec& x0, const Vec& p0,
                           int free_parameter, const EquilibriumSettings& settings) {
  check_free_parameter(field, p0, free_parameter);
  const Vec x = find_equilibrium(field, x0, p0, settings.arclength.newton);
  EquilibriumProblem problem(field, p0, {free_parameter});
  Tracer tracer(field, problem, settings);
  PseudoArclength stepper(problem, settings.arclength, field.dim());
  Vec fallback = Vec::Zero(problem.num_unknowns());
  fallback[0] = 1.0;
  return tracer.run(stepper.start(problem.pack(x, p0), settings.arclength.direction, &fallback));
}

Branch switch_branch(const VectorField& field, const Branch& branch, const SpecialPoint& point,
                     const EquilibriumSettings& settings) {
  if (point.type != PointType::BranchPoint)
    throw std::invalid_argument("switch_branch: the special point is not a branch point");
  if (branch.free_parameters.size() != 1 || point.index == 0 ||
      point.index + 1 >= branch.points.size())
    throw std::invalid_argument(
        "switch_branch: needs a branch point inside a one-parameter branch");
  const int free = branch.free_parameters[0];
  const Point& bp = branch.points[point.index];
  const Point& before = branch.points[point.index - 1];
  const Point& after = branch.points[point.index + 1];
  EquilibriumProblem problem(field, bp.p, {free});
  const Vec u = problem.pack(bp.x, bp.p);
  const Vec secant = problem.pack(after.x, after.p) - problem.pack(before.x, before.p);

  // Guesses of the second kernel direction and of the left null vector from the branch-point
  // test at the regular point before it (at the branch point itself the tangent matrix is
  // singular); branch_directions refines both at the branch point.
  PseudoArclength stepper(problem, settings.arclength, field.dim());
  const Vec u_before = problem.pack(before.x, before.p);
  ArcPoint previous{u_before, stepper.tangent(u_before, secant), 0.0, 0, 0.0};
  BranchPointTest test(problem, previous, settings.arclength.newton.linear_solver);
  test.update(previous);
  const BranchPointTest::Value value = test.evaluate(previous);
  const BranchDirections dirs = branch_directions(problem, u, secant, value.v, value.w);
  // The new branch is the direction less aligned with the old one.
  const Vec old = secant.normalized();
  Vec direction =
      std::abs(dirs.first.dot(old)) < std::abs(dirs.second.dot(old)) ? dirs.first : dirs.second;
  if (settings.arclength.direction < 0) direction = -direction;

  // The tangent matrix is singular at the branch point itself: take the first step off it
  // along the new direction, trace from there, and put the branch point first.
  ArcPoint start{u, direction, 0.0, 0, 0.0};
  std::string why;
  double ds = settings.arclength.initial_step;
  auto first = stepper.step(start, ds, &why);
  if (!first)
    throw NumericalError("branch switching", "no first step off the branch point: " + why);
  Tracer tracer(field, problem, settings);
  Branch result = tracer.run(*first);
  // result.points[0] is `first`, marked Start: demote it and put the branch point first.
  result.points.front().type = PointType::Regular;
  result.special_points.erase(result.special_points.begin());
  for (auto& sp : result.special_points) ++sp.index;
  Point origin = bp;
  origin.arclength = 0.0;
  origin.type = PointType::Start;
  result.points.insert(result.points.begin(), origin);
  SpecialPoint start_marker;
  start_marker.type = PointType::Start;
  start_marker.label = to_label(PointType::Start);
  SpecialPoint bp_marker;
  bp_marker.type = PointType::BranchPoint;
  bp_marker.label = to_label(PointType::BranchPoint);
  bp_marker.data["discriminant"] = dirs.discriminant;
  result.special_points.insert(result.special_points.begin(), {start_marker, bp_marker});
  return result;
}

}  // namespace cont
