// Fold and Hopf curves: pseudo-arclength on the minimally augmented systems with codim-2 test
// functions located by the Illinois method along the curve.
#include "cont/codim1/codim1_continuation.hpp"
#include "cont/linalg/eigenvalues.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "cont/arclength/pseudo_arclength.hpp"
#include "cont/bifurcation/fold_system.hpp"
#include "cont/bifurcation/hopf_system.hpp"
#include "cont/bifurcation/second_derivatives.hpp"
#include "cont/core/errors.hpp"
#include "cont/newton/newton.hpp"

namespace cont {

namespace {

struct TestFunction {
  PointType type;
  std::function<double(const ArcPoint&)> value;
};

// Traces the curve of `problem` (unknowns (x, p1, p2, extra...)) and reports codim-2 points.
class CurveTracer {
 public:
  CurveTracer(const VectorField& field, ZeroProblem& problem, const EquilibriumProblem& equilibria,
              const CurveSettings& settings, std::string kind)
      : field_(field),
        problem_(problem),
        equilibria_(equilibria),
        settings_(settings),
        stepper_(problem, settings.arclength, field.dim() + 1),
        n_(field.dim()),
        kind_(std::move(kind)) {}

  std::vector<TestFunction> tests;
  std::vector<std::string> extra_names;

  Branch run(const Vec& u0) {
    Branch branch;
    branch.model = field_.name();
    branch.kind = kind_;
    branch.state_names = field_.state_names();
    branch.parameter_names = field_.parameters().names();
    branch.free_parameters = equilibria_.free_parameters();
    branch.extra_names = extra_names;
    const auto& arc = settings_.arclength;
    branch.settings = {
        {"initial_step", arc.initial_step}, {"min_step", arc.min_step},
        {"max_step", arc.max_step},         {"max_points", arc.max_points},
        {"max_angle", arc.max_angle},       {"residual_tolerance", arc.newton.residual_tolerance}};

    ArcPoint a = stepper_.start(u0, arc.direction);
    std::vector<double> ta = evaluate(a);
    add(branch, a, PointType::Start, {});
    double ds = arc.initial_step;
    while (static_cast<int>(branch.points.size()) < arc.max_points) {
      std::string why;
      auto next = stepper_.step(a, ds, &why);
      if (!next) {
        branch.stop_reason = "step size fell below min_step " + format_number(arc.min_step) +
                             "; last failure: " + why;
        branch.failed = true;
        break;
      }
      // Bounds on both parameters: locate the crossing and end there.
      std::optional<ArcPoint> end;
      for (int k = 0; k < 2 && !end; ++k) {
        const int i = n_ + k;
        const double lo = k == 0 ? settings_.first_parameter_min : arc.parameter_min;
        const double hi = k == 0 ? settings_.first_parameter_max : arc.parameter_max;
        const double v = next->u[i];
        if (v <= hi && v >= lo) continue;
        const double bound = v > hi ? hi : lo;
        end = locate_on_segment(
            stepper_, a, next->step, a.u[i] - bound, v - bound,
            [&](const ArcPoint& q) { return q.u[i] - bound; }, 1e-13 * (1 + std::abs(next->step)));
        if (!end) end = next;
        end->u[i] = bound;
        const int param = equilibria_.free_parameters()[static_cast<std::size_t>(k)];
        branch.stop_reason =
            "parameter bound " + field_.parameters()[param].name + " = " + format_number(bound);
      }
      const ArcPoint& b = end ? *end : *next;
      std::vector<double> tb = evaluate(b);
      if (settings_.detect_codim2) locate(branch, a, b, ta, tb);
      if (end) {
        add(branch, b, PointType::End, {});
        return branch;
      }
      add(branch, b, PointType::Regular, {});
      problem_.accept(b.u);
      a = b;
      ta = evaluate(a);  // with the updated borders
    }
    if (branch.stop_reason.empty())
      branch.stop_reason = "point budget of " + std::to_string(arc.max_points) + " points";
    if (branch.points.size() > 1 && branch.points.back().type == PointType::Regular) {
      branch.points.back().type = PointType::End;
      branch.special_points.push_back({PointType::End, branch.points.size() - 1, "EP", {}});
    }
    return branch;
  }

 private:
  std::vector<double> evaluate(const ArcPoint& p) const {
    std::vector<double> v;
    for (const auto& t : tests) v.push_back(t.value(p));
    return v;
  }

  Point make_point(const ArcPoint& a, PointType type) const {
    Point p;
    const Vec ue = a.u.head(n_ + 2);
    p.x = ue.head(n_);
    p.p = equilibria_.parameters(ue);
    p.extra = a.u.tail(a.u.size() - (n_ + 2));
    p.arclength = a.arclength;
    p.newton_iterations = a.iterations;
    p.step = a.step;
    p.type = type;
    if (settings_.compute_stability) {
      Mat fx;
      field_.jacobian(0.0, p.x, p.p, fx, nullptr);
      p.eigenvalues = eigenvalues_by_real_part(fx);
      p.unstable = 0;
      for (const Complex& l : p.eigenvalues) p.unstable += l.real() > 0;
    }
    return p;
  }

  void add(Branch& branch, const ArcPoint& a, PointType type,
           std::map<std::string, double> data) const {
    branch.points.push_back(make_point(a, type));
    if (type != PointType::Regular)
      branch.special_points.push_back(
          {type, branch.points.size() - 1, to_label(type), std::move(data)});
  }

  void locate(Branch& branch, const ArcPoint& a, const ArcPoint& b, const std::vector<double>& ta,
              const std::vector<double>& tb) {
    struct Found {
      PointType type;
      ArcPoint point;
      double value;
    };
    std::vector<Found> found;
    for (std::size_t k = 0; k < tests.size(); ++k) {
      if (!(ta[k] * tb[k] < 0)) continue;
      auto p = locate_on_segment(stepper_, a, b.step, ta[k], tb[k], tests[k].value,
                                 1e-12 * (1 + std::abs(b.step)));
      if (!p) continue;
      const double v = tests[k].value(*p);
      // A sign change through a pole (of a bordered test function) leaves |psi| large.
      if (std::abs(v) < 1e-3 * std::min(std::abs(ta[k]), std::abs(tb[k])))
        found.push_back({tests[k].type, *p, v});
    }
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
      return std::abs(x.point.arclength) < std::abs(y.point.arclength);
    });
    for (const Found& f : found) add(branch, f.point, f.type, {{"test_function", f.value}});
  }

  const VectorField& field_;
  ZeroProblem& problem_;
  const EquilibriumProblem& equilibria_;
  const CurveSettings& settings_;
  PseudoArclength stepper_;
  int n_;
  std::string kind_;
};

}  // namespace

Branch continue_fold_curve(const VectorField& field, const Vec& x, const Vec& p,
                           std::array<int, 2> parameters, const CurveSettings& settings) {
  const int n = field.dim();
  // Make (x, p) an exact fold in the first parameter before freeing the second.
  FoldSystem located(field, p, {parameters[0]}, x);
  NewtonResult r =
      newton_solve(located, located.equilibria().pack(x, p), settings.arclength.newton);
  if (!r.converged)
    throw NumericalError("fold curve start (Newton on the fold system)", r.diagnostics());
  const Vec p0 = located.equilibria().parameters(r.u);
  const Vec x0 = r.u.head(n);

  FoldSystem fold(field, p0, {parameters[0], parameters[1]}, x0);
  CurveTracer tracer(field, fold, fold.equilibria(), settings, "fold curve");
  tracer.tests.push_back({PointType::Cusp, [&field, &fold, n](const ArcPoint& q) {
                            const auto nv = fold.null_vectors(q.u);
                            const Vec xq = q.u.head(n);
                            const Vec pq = fold.equilibria().parameters(q.u);
                            return nv.w.dot(second_derivative(field, xq, pq, nv.v, nv.v));
                          }});
  tracer.tests.push_back({PointType::BogdanovTakens, [&fold](const ArcPoint& q) {
                            const auto nv = fold.null_vectors(q.u);
                            return nv.w.dot(nv.v);
                          }});
  // Zero-Hopf: besides the zero eigenvalue a complex pair crosses the imaginary axis; psi is
  // the product of the real parts of the complex pairs (one factor per pair).
  tracer.tests.push_back({PointType::ZeroHopf, [&field, &fold, n](const ArcPoint& q) {
                            Mat fx;
                            field.jacobian(0.0, q.u.head(n), fold.equilibria().parameters(q.u), fx,
                                           nullptr);
                            double product = 1.0;
                            for (const Complex& l : eigenvalues_by_real_part(fx))
                              if (l.imag() > 0) product *= l.real();
                            return product;
                          }});
  return tracer.run(fold.equilibria().pack(x0, p0));
}

Branch continue_fold_curve(const VectorField& field, const Branch& branch,
                           const SpecialPoint& point, int second_parameter,
                           const CurveSettings& settings) {
  if (point.type != PointType::Fold || branch.free_parameters.size() != 1)
    throw std::invalid_argument("continue_fold_curve: needs a fold on a one-parameter branch");
  const Point& f = point.point(branch);
  return continue_fold_curve(field, f.x, f.p, {branch.free_parameters[0], second_parameter},
                             settings);
}

Branch continue_hopf_curve(const VectorField& field, const Vec& x, const Vec& p, double omega,
                           std::array<int, 2> parameters, const CurveSettings& settings) {
  const int n = field.dim();
  HopfSystem located(field, p, {parameters[0]}, x, omega * omega);
  NewtonResult r =
      newton_solve(located, located.pack(x, p, omega * omega), settings.arclength.newton);
  if (!r.converged)
    throw NumericalError("Hopf curve start (Newton on the Hopf system)", r.diagnostics());
  const Vec ue = r.u.head(n + 1);
  const Vec p0 = located.equilibria().parameters(ue);
  const Vec x0 = ue.head(n);
  const double kappa0 = HopfSystem::kappa(r.u);

  HopfSystem hopf(field, p0, {parameters[0], parameters[1]}, x0, kappa0);
  CurveTracer tracer(field, hopf, hopf.equilibria(), settings, "hopf curve");
  tracer.extra_names = {"kappa"};
  tracer.tests.push_back(
      {PointType::BogdanovTakens, [](const ArcPoint& q) { return HopfSystem::kappa(q.u); }});
  tracer.tests.push_back({PointType::ZeroHopf, [&field, &hopf, n](const ArcPoint& q) {
                            const Vec uq = q.u.head(n + 2);
                            Mat fx;
                            field.jacobian(0.0, uq.head(n), hopf.equilibria().parameters(uq), fx,
                                           nullptr);
                            // det f_x = kappa * (product of the other eigenvalues)
                            return fx.determinant() / HopfSystem::kappa(q.u);
                          }});
  return tracer.run(hopf.pack(x0, p0, kappa0));
}

Branch continue_hopf_curve(const VectorField& field, const Branch& branch,
                           const SpecialPoint& point, int second_parameter,
                           const CurveSettings& settings) {
  if (point.type != PointType::Hopf || branch.free_parameters.size() != 1)
    throw std::invalid_argument(
        "continue_hopf_curve: needs a Hopf point on a one-parameter branch");
  const Point& h = point.point(branch);
  return continue_hopf_curve(field, h.x, h.p, point.data.at("frequency"),
                             {branch.free_parameters[0], second_parameter}, settings);
}

}  // namespace cont
