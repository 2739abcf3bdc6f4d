#include "cont/connection/connection_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "cont/arclength/pseudo_arclength.hpp"
#include "cont/connection/connection_problem.hpp"
#include "cont/core/errors.hpp"
#include "cont/integrate/integrator.hpp"
#include "cont/manifold/saddle.hpp"
#include "cont/newton/chord_newton.hpp"
#include "cont/newton/newton.hpp"
#include "cont/periodic/orbit_continuation.hpp"

namespace cont {

namespace {

Vec scale_or_ones(const Vec& scale, int n) {
  return scale.size() == n ? scale : Vec::Ones(n);
}

// exp(A t) d on the stable eigenspace of a small dense A, by its eigen-decomposition (A is
// diagonalisable at a hyperbolic saddle with simple eigenvalues, the case of every connection
// here): d = sum c_k v_k, and the coefficients of the eigenvalues with Re >= 0 are dropped, so
// that rounding in d cannot grow along the unstable directions over long times.
class StableLinearFlow {
 public:
  explicit StableLinearFlow(const Mat& A) : eig_(A), lu_(eig_.eigenvectors()) {}
  CVec coefficients(const Vec& d) const {
    CVec c = lu_.solve(d.cast<Complex>());
    for (Eigen::Index k = 0; k < c.size(); ++k)
      if (eig_.eigenvalues()[k].real() >= 0.0) c[k] = 0.0;
    return c;
  }
  Vec operator()(const Vec& d, double t) const {
    const CVec e = (eig_.eigenvalues() * t).array().exp().matrix();
    return (eig_.eigenvectors() * coefficients(d).cwiseProduct(e)).real();
  }
  /// The first t >= 0 at which the bound sum_k |c_k| |v_k|_s exp(Re lambda_k t) of the scaled
  /// norm of exp(A t) d falls to `delta` (0 if it starts below): the modes that d excites
  /// decide, not the slowest stable rate of A.
  double time_to(const Vec& d, const Vec& scale, double delta) const {
    const CVec c = coefficients(d);
    std::vector<std::pair<double, double>> modes;  // (amplitude, rate)
    for (Eigen::Index k = 0; k < c.size(); ++k)
      if (std::abs(c[k]) > 0.0)
        modes.emplace_back(
            std::abs(c[k]) * eig_.eigenvectors().col(k).cwiseQuotient(scale.cast<Complex>()).norm(),
            eig_.eigenvalues()[k].real());
    const auto bound = [&](double t) {
      double b = 0.0;
      for (const auto& [a, rate] : modes) b += a * std::exp(rate * t);
      return b;
    };
    if (bound(0.0) <= delta) return 0.0;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 200 && bound(hi) > delta; ++i) hi *= 2.0;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (bound(mid) > delta ? lo : hi) = mid;
    }
    return hi;
  }

 private:
  Eigen::EigenSolver<Mat> eig_;
  Eigen::PartialPivLU<CMat> lu_;
};

// An orbit on `intervals` x `degree` sampled from a function of the time t in [t0, t0 + T],
// with the mesh equidistributed twice on the sampled function (not on interpolants).
template <class Sample>
ConnectingOrbit sampled_orbit(const Sample& sample, double t0, double T, int intervals, int degree,
                              const ConnectingOrbit& prototype) {
  ConnectingOrbit o = prototype;
  o.T = T;
  o.mesh = CollocationMesh(intervals, degree);
  for (int pass = 0; pass < 3; ++pass) {
    if (pass > 0) o.mesh = equidistributed_mesh(o);
    std::vector<double> times(static_cast<std::size_t>(o.mesh.points()));
    for (int k = 0; k < o.mesh.points(); ++k)
      times[static_cast<std::size_t>(k)] = t0 + T * o.mesh.time(k);
    o.values = sample(times);
  }
  return o;
}

ConnectingOrbit newton_on(const VectorField& field, const ConnectingOrbit& guess,
                          const std::vector<int>& free, const NewtonSettings& newton) {
  // Chord iterations (refactorised when the contraction is poor, chord_newton.hpp): a
  // collocation Jacobian costs one KLU factorisation, the corrections are cheap.
  ConnectionProblem problem(field, guess, free);
  ChordNewton chord(newton);
  const NewtonResult r = chord.solve(problem, problem.pack(guess));
  if (!r.converged)
    throw NumericalError(
        "connecting orbit Newton (collocation, NTST = " + std::to_string(guess.mesh.intervals()) +
            ", NCOL = " + std::to_string(guess.mesh.degree()) + ", T = " + format_number(guess.T) +
            ")",
        r.diagnostics());
  return problem.unpack(r.u);
}

}  // namespace

// The mesh of `orbit` re-equidistributed by AUTO's ADAPT monitor (orbit_continuation.hpp). The
// monitor's periodic wrap-around couples the first and last intervals; both lie next to
// equilibria, where every derivative is small, so the wrap-around is harmless.
CollocationMesh equidistributed_mesh(const ConnectingOrbit& orbit) {
  PeriodicOrbit periodic;
  periodic.mesh = orbit.mesh;
  periodic.values = orbit.values;
  periodic.period = orbit.T;
  periodic.parameters = orbit.parameters;
  periodic.shift = orbit.end() - orbit.start();
  return adapt_mesh(periodic).mesh;
}

ConnectionEnds connection_ends(const VectorField& field, const ConnectingOrbit& orbit,
                               const Vec& scale) {
  const Vec s = scale_or_ones(scale, orbit.dim());
  const Saddle source = analyse_saddle(field, orbit.source, orbit.parameters);
  const Saddle target = analyse_saddle(field, orbit.target, orbit.parameters);
  ConnectionEnds e;
  e.start_distance = (orbit.start() - orbit.source).cwiseQuotient(s).norm();
  e.end_distance = (orbit.end() - orbit.target).cwiseQuotient(s).norm();
  e.source_eigenvalue = source.leading_unstable_rate;
  e.target_eigenvalue = target.leading_unstable_rate;
  e.target_leading_stable_rate = target.leading_stable_rate;
  return e;
}

ConnectingOrbit connection_guess(const VectorField& field, const ManifoldGap& gap,
                                 const ConnectionSettings& settings) {
  const char* algorithm = "connection guess";
  const Manifold& w = gap.manifold;
  if (w.kind != ManifoldKind::Unstable || w.branches.empty())
    throw InputError(algorithm, "manifold", "needs one branch of an unstable manifold");
  const ManifoldBranch& b = w.branches.front();
  const int n = field.dim();
  const Vec scale = scale_or_ones(settings.scale, n);
  const Vec& p = gap.parameters;
  const Vec& x0 = gap.source.x;
  const Vec& x1 = gap.target.x;
  const Vec v = b.orientation * w.direction.right;
  const double lambda_u = w.direction.eigenvalue;
  const double e = w.seed_distance;

  // Closest approach to the target (on the lift) in the window of the passage.
  double t_from = 0.0, t_to = b.end.t;
  if (gap.passage) {
    t_from = gap.passage->t_in;
    if (gap.passage->complete()) t_to = gap.passage->t_out;
  }
  const ManifoldPoint* closest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& q : b.points) {
    if (!std::isfinite(q.t) || q.t < t_from || q.t > t_to) continue;
    const double d = (q.x - x1).cwiseQuotient(scale).norm();
    if (d < best) {
      best = d;
      closest = &q;
    }
  }
  if (!closest) throw NumericalError(algorithm, "the branch has no point in the passage window");
  const double t_c = closest->t;

  // After the closest approach: the linearised flow on E^s(x1*): the unstable component
  // w^T d v removed (w^T v = 1).
  if (!gap.target.unstable) throw NumericalError(algorithm, "the target has no unstable direction");
  Mat A1;
  field.jacobian(0.0, x1, p, A1, nullptr);
  const StableLinearFlow flow1(A1);
  const Vec d = closest->x - x1;
  const Vec d_s = d - gap.target.unstable->right * gap.target.unstable->left.dot(d);
  const double d_s_norm = std::max(d_s.cwiseQuotient(scale).norm(), 1e-300);
  const double mu_s = gap.target.leading_stable_rate;  // < 0

  double t_a = 0.0, T = settings.T;
  if (T > 0) {
    // Equal end distances: e exp(lambda_u t_a) = |d_s| exp(mu_s (t_a + T - t_c)).
    t_a = (std::log(d_s_norm) - std::log(e) + mu_s * (T - t_c)) / (lambda_u - mu_s);
  } else {
    const double delta = settings.endpoint_distance;
    t_a = std::log(delta / e) / lambda_u;
    const double t_b = t_c + flow1.time_to(d_s, scale, delta);
    T = t_b - t_a;
  }
  if (!(T > 0))
    throw NumericalError(algorithm, "no positive truncation interval: T = " + format_number(T));

  const Integrator integrator(field, p, ManifoldSettings::default_integrator());
  const Vec seed = x0 + e * v;
  auto sample = [&](const std::vector<double>& times) {
    Mat X(n, static_cast<Eigen::Index>(times.size()));
    IntegrationRequest request;
    std::vector<std::size_t> on_branch;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      if (t < 0)
        X.col(static_cast<Eigen::Index>(k)) = x0 + (e * std::exp(lambda_u * t)) * v;
      else if (t > t_c)
        X.col(static_cast<Eigen::Index>(k)) = x1 + flow1(d_s, t - t_c);
      else if (t == 0.0)
        X.col(static_cast<Eigen::Index>(k)) = seed;
      else {
        request.output_times.push_back(t);
        on_branch.push_back(k);
      }
    }
    if (!on_branch.empty()) {
      const Trajectory run = integrator.run(0.0, seed, request.output_times.back(), request);
      for (std::size_t i = 0; i < on_branch.size(); ++i)
        X.col(static_cast<Eigen::Index>(on_branch[i])) = run.outputs.at(i).x;
    }
    return X;
  };
  ConnectingOrbit prototype;
  prototype.parameters = p;
  prototype.source = x0;
  prototype.target = x1;
  return sampled_orbit(sample, t_a, T, settings.intervals, settings.degree, prototype);
}

ConnectingOrbit solve_connection(const VectorField& field, const ConnectingOrbit& guess,
                                 int free_parameter, const ConnectionSettings& settings) {
  ConnectingOrbit orbit = newton_on(field, guess, {free_parameter}, settings.newton);
  for (int pass = 0; pass < settings.adapt_passes; ++pass)
    orbit = newton_on(field, orbit.remeshed(equidistributed_mesh(orbit)), {free_parameter},
                      settings.newton);
  return orbit;
}

ConnectingOrbit lengthen_connection(const VectorField& field, const ConnectingOrbit& orbit,
                                    double T_new, int free_parameter,
                                    const ConnectionSettings& settings) {
  if (!(T_new >= orbit.T))
    throw InputError("lengthen connection", "T_new",
                     "must be >= the current T = " + format_number(orbit.T));
  const int n = orbit.dim();
  const Vec scale = scale_or_ones(settings.scale, n);
  const Vec& p = orbit.parameters;
  Mat A0, A1;
  field.jacobian(0.0, orbit.source, p, A0, nullptr);
  field.jacobian(0.0, orbit.target, p, A1, nullptr);
  const Saddle source = analyse_saddle(field, orbit.source, p);
  const Saddle target = analyse_saddle(field, orbit.target, p);
  const double lambda_u = source.leading_unstable_rate, mu_s = target.leading_stable_rate;
  // x(T) - x1* lies in E^s(x1*) up to the Newton tolerance; the residual unstable component,
  // amplified by exp(lambda_u t) over the extension, is removed.
  const Vec d0 = orbit.start() - orbit.source;
  Vec d1 = orbit.end() - orbit.target;
  if (target.unstable) d1 -= target.unstable->right * target.unstable->left.dot(d1);
  // Split the extension so that the two new end distances are equal:
  // |d0| exp(-lambda_u a) = |d1| exp(mu_s (dT - a)).
  const double dT = T_new - orbit.T;
  const double n0 = std::max(d0.cwiseQuotient(scale).norm(), 1e-300);
  const double n1 = std::max(d1.cwiseQuotient(scale).norm(), 1e-300);
  const double a =
      std::clamp((std::log(n1) - std::log(n0) + mu_s * dT) / (mu_s - lambda_u), 0.0, dT);
  const StableLinearFlow flow1(A1);
  auto sample = [&](const std::vector<double>& times) {
    Mat X(n, static_cast<Eigen::Index>(times.size()));
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      Vec x;
      if (t < 0)  // x(0) - x0* lies on the unstable eigenvector (boundary condition)
        x = orbit.source + std::exp(lambda_u * t) * d0;
      else if (t > orbit.T)  // x(T) - x1* lies in E^s(x1*)
        x = orbit.target + flow1(d1, t - orbit.T);
      else
        x = orbit(t / orbit.T);
      X.col(static_cast<Eigen::Index>(k)) = x;
    }
    return X;
  };
  const ConnectingOrbit guess =
      sampled_orbit(sample, -a, T_new, orbit.mesh.intervals(), orbit.mesh.degree(), orbit);
  return solve_connection(field, guess, free_parameter, settings);
}

ConnectionThreshold connection_threshold(const VectorField& field, const Vec& p,
                                         const ConnectionSearch& search, double lo, double hi,
                                         const BracketSettings& bracket,
                                         const ConnectionSettings& settings) {
  ConnectionThreshold out;
  out.bracket = bracket_connection(field, p, search, lo, hi, bracket);
  const ThresholdBracket& br = out.bracket.bracket;
  const ManifoldGap& closer =
      std::abs(br.at_lo.gap) <= std::abs(br.at_hi.gap) ? out.bracket.lo : out.bracket.hi;
  ConnectingOrbit guess = connection_guess(field, closer, settings);
  if (search.shift.size()) guess.shift = search.shift;
  out.orbit = solve_connection(field, guess, search.parameter, settings);
  out.parameter = out.orbit.parameters[search.parameter];
  const double slack = 0.1 * br.width() + 1e-8 * (1 + std::abs(out.parameter));
  if (!(out.parameter >= br.lo - slack && out.parameter <= br.hi + slack)) {
    std::ostringstream os;
    os.precision(15);
    os << "the connecting orbit's parameter " << out.parameter << " lies outside the bracket ["
       << br.lo << ", " << br.hi << "] found from the manifold's fates (T = " << out.orbit.T
       << "): lengthen T or refine the mesh";
    throw NumericalError("connection threshold", os.str());
  }
  return out;
}

ConnectionCurve continue_connection(const VectorField& field, const ConnectingOrbit& start,
                                    int continued_parameter, int connection_parameter,
                                    const ConnectionCurveSettings& settings) {
  const auto& arc = settings.arclength;
  ConnectionCurve curve;
  const std::vector<int> free{continued_parameter, connection_parameter};
  auto rates_ok = [&](const ConnectingOrbit& o, std::string* why) {
    const Saddle s0 = analyse_saddle(field, o.source, o.parameters);
    const Saddle s1 = analyse_saddle(field, o.target, o.parameters);
    const double rate = std::min(s0.leading_unstable_rate, -s1.leading_stable_rate);
    if (rate * o.T >= settings.min_rate_times_T) return true;
    if (why)
      *why = "the saddles' rate " + format_number(rate) + " times T = " + format_number(o.T) +
             " fell below " + format_number(settings.min_rate_times_T) +
             ": the truncation no longer suffices";
    return false;
  };
  ConnectingOrbit current = start;
  curve.orbits.push_back(current);
  int direction = arc.direction;
  double ds = arc.initial_step;
  const int steps_per_mesh =
      settings.adapt_mesh_every > 0 ? settings.adapt_mesh_every : arc.max_points;
  std::vector<double> g_prev;
  for (const auto& ev : settings.events) g_prev.push_back(ev.g(current));

  while (static_cast<int>(curve.orbits.size()) < arc.max_points) {
    ConnectionProblem problem(field, current, free);
    const PseudoArclength tracer(problem, arc, problem.parameter_offset());
    ArcPoint a;
    try {
      a = tracer.start(problem.pack(current), direction);
    } catch (const std::exception& e) {
      curve.stop_reason = std::string("tangent failed: ") + e.what();
      curve.failed = true;
      return curve;
    }
    for (int k = 0; k < steps_per_mesh; ++k) {
      std::string why;
      auto next = tracer.step(a, ds, &why);
      if (!next) {
        curve.stop_reason = "step size fell below min_step " + format_number(arc.min_step) +
                            "; last failure: " + why;
        curve.failed = true;
        return curve;
      }
      const int i = problem.parameter_offset();
      const double q = next->u[i];
      const bool out_of_bounds = q > arc.parameter_max || q < arc.parameter_min;
      ConnectingOrbit orbit = problem.unpack(next->u);
      // Located events (zeros of g along the segment a -> next).
      for (std::size_t e = 0; e < settings.events.size(); ++e) {
        const double g_b = settings.events[e].g(orbit);
        if (g_prev[e] == 0.0 || (g_b > 0) == (g_prev[e] > 0)) {
          g_prev[e] = g_b;
          continue;
        }
        auto at = locate_on_segment(
            tracer, a, next->step, g_prev[e], g_b,
            [&](const ArcPoint& pt) { return settings.events[e].g(problem.unpack(pt.u)); },
            1e-12 * (1 + std::abs(next->step)));
        if (at) {
          curve.orbits.push_back(problem.unpack(at->u));
          curve.events.push_back(curve.orbits.size() - 1);
          curve.event_names.push_back(settings.events[e].name);
          if (settings.events[e].terminal) {
            curve.stop_reason = "event " + settings.events[e].name;
            return curve;
          }
        }
        g_prev[e] = g_b;
      }
      if (out_of_bounds) {
        const double bound = q > arc.parameter_max ? arc.parameter_max : arc.parameter_min;
        auto at = locate_on_segment(
            tracer, a, next->step, a.u[i] - bound, q - bound,
            [&](const ArcPoint& pt) { return pt.u[i] - bound; },
            1e-13 * (1 + std::abs(next->step)));
        if (at) curve.orbits.push_back(problem.unpack(at->u));
        curve.stop_reason = "parameter bound " + field.parameters()[continued_parameter].name +
                            " = " + format_number(bound);
        return curve;
      }
      std::string why_rate;
      if (!rates_ok(orbit, &why_rate)) {
        curve.orbits.push_back(orbit);
        curve.stop_reason = why_rate;
        return curve;
      }
      curve.orbits.push_back(orbit);
      problem.accept(next->u);
      direction = next->tangent[i] >= 0 ? +1 : -1;
      a = *next;
      if (static_cast<int>(curve.orbits.size()) >= arc.max_points) break;
    }
    // Remesh and return to the discrete curve at the continued parameter's current value.
    try {
      NewtonSettings newton = arc.newton;
      current =
          newton_on(field, curve.orbits.back().remeshed(equidistributed_mesh(curve.orbits.back())),
                    {connection_parameter}, newton);
    } catch (const NumericalError& e) {
      curve.stop_reason = std::string("re-solution on the adapted mesh failed: ") + e.what();
      curve.failed = true;
      return curve;
    }
  }
  if (curve.stop_reason.empty())
    curve.stop_reason = "point budget of " + std::to_string(arc.max_points) + " points";
  return curve;
}

std::vector<std::optional<ConnectingOrbit>> connection_line(
    const VectorField& field, const ConnectingOrbit& start, int line_parameter,
    std::span<const double> values, int connection_parameter, const NewtonSettings& newton,
    int remesh_every) {
  std::vector<std::optional<ConnectingOrbit>> at(values.size());
  if (values.empty()) return at;
  at[0] = start;
  ChordNewton chord(newton);
  std::optional<ConnectingOrbit> previous;
  for (std::size_t j = 1; j < values.size() && at[j - 1]; ++j) {
    const ConnectingOrbit& last = *at[j - 1];
    ConnectingOrbit guess = last;
    if (previous && previous->mesh.mesh() == last.mesh.mesh()) {
      const double w =
          (values[j] - values[j - 1]) / (values[j - 1] - previous->parameters[line_parameter]);
      guess.values = last.values + w * (last.values - previous->values);
      guess.source = last.source + w * (last.source - previous->source);
      guess.parameters = last.parameters + w * (last.parameters - previous->parameters);
    }
    guess.parameters[line_parameter] = values[j];
    if (guess.shifted()) guess.target = guess.source + guess.shift;
    try {
      if (remesh_every > 0 && j % static_cast<std::size_t>(remesh_every) == 0) {
        // A new mesh: the kept factorisation is of another discretisation.
        guess = guess.remeshed(equidistributed_mesh(guess));
        chord.reset();
      }
      ConnectionProblem problem(field, guess, {connection_parameter});
      const NewtonResult r = chord.solve(problem, problem.pack(guess));
      if (!r.converged) break;
      previous = last;
      at[j] = problem.unpack(r.u);
    } catch (const std::exception&) {
      break;  // the rest of the line stays empty
    }
  }
  return at;
}

}  // namespace cont
