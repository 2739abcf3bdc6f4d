#include "cont/periodic/orbit_continuation.hpp"

#include <cmath>
#include <sstream>

#include "cont/arclength/pseudo_arclength.hpp"
#include "cont/core/errors.hpp"
#include "cont/linalg/linear_solver.hpp"
#include "cont/newton/newton.hpp"
#include "cont/periodic/periodic_problem.hpp"

namespace cont {

namespace {

const FloquetSolver& solver_or_default(const FloquetSolver* solver) {
  static const PeriodicSchurFloquet schur;  // stateless, immutable
  return solver ? *solver : schur;
}

// Critical multipliers tracked for PD and NS detection.
int count_flip(const CVec& mu) {  // real multipliers beyond -1
  int c = 0;
  for (const Complex& z : mu) c += (z.imag() == 0.0 && z.real() < -1.0);
  return c;
}
int count_torus(const CVec& mu) {  // complex multipliers outside the unit circle
  int c = 0;
  for (const Complex& z : mu) c += (z.imag() != 0.0 && std::abs(z) > 1.0);
  return c;
}
Complex closest(const CVec& mu, Complex target, bool real_only, bool complex_only) {
  Complex best(std::numeric_limits<double>::infinity(), 0.0);
  for (const Complex& z : mu) {
    if (real_only && z.imag() != 0.0) continue;
    if (complex_only && z.imag() <= 0.0) continue;
    if (std::abs(z - target) < std::abs(best - target)) best = z;
  }
  return best;
}

double flip_test(const FloquetMultipliers& f) {
  Complex product(1.0, 0.0);
  for (Eigen::Index i = 0; i < f.values.size(); ++i) {
    const Complex mu = f.values[i];
    product *= f.log_modulus.size() && f.log_modulus[i] > 30.0 ? mu / std::abs(mu)
                                                               : (mu + 1.0) / (1.0 + std::abs(mu));
  }
  return product.real();
}

// One continuation "state": the problem on the current mesh and its stepper.
struct Stage {
  std::unique_ptr<PeriodicOrbitProblem> problem;
  std::unique_ptr<PseudoArclength> stepper;
};

Stage make_stage(const VectorField& field, const PeriodicOrbit& orbit, int free,
                 const OrbitSettings& settings) {
  Stage s;
  s.problem = std::make_unique<PeriodicOrbitProblem>(field, orbit, std::vector<int>{free},
                                                     settings.subharmonic);
  s.stepper = std::make_unique<PseudoArclength>(*s.problem, settings.arclength,
                                                s.problem->num_unknowns() - 1);
  return s;
}

class OrbitTracer {
 public:
  OrbitTracer(const VectorField& field, int free, const OrbitSettings& settings)
      : field_(field), free_(free), settings_(settings) {}

  /// From `orbit` (a solution). With `direction` the first tangent is the state profile of
  /// `direction` (period and parameter components zero) and the phase reference is
  /// `phase_reference`: the start from a Hopf point.
  OrbitBranch run(const PeriodicOrbit& orbit, const PeriodicOrbit* direction = nullptr,
                  const PeriodicOrbit* phase_reference = nullptr) {
    OrbitBranch branch;
    branch.model = field_.name();
    branch.kind = "periodic orbits";
    branch.state_names = field_.state_names();
    branch.parameter_names = field_.parameters().names();
    branch.free_parameters = {free_};
    branch.extra_names = {"period", "amplitude"};
    const auto& arc = settings_.arclength;
    branch.settings = {{"initial_step", arc.initial_step},
                       {"min_step", arc.min_step},
                       {"max_step", arc.max_step},
                       {"max_points", arc.max_points},
                       {"ntst", orbit.mesh.intervals()},
                       {"ncol", orbit.mesh.degree()},
                       {"residual_tolerance", arc.newton.residual_tolerance}};

    stage_ = make_stage(field_, phase_reference ? *phase_reference : orbit, free_, settings_);
    ArcPoint a;
    if (direction) {
      a.u = stage_.problem->pack(orbit);
      Vec t = Vec::Zero(a.u.size());
      const int ns = stage_.problem->state_unknowns();
      t.head(ns) = Eigen::Map<const Vec>(direction->values.data(), ns);
      const Vec* w = stage_.problem->metric();
      a.tangent = t / std::sqrt(w->cwiseProduct(t).dot(t));
    } else {
      a = stage_.stepper->start(stage_.problem->pack(orbit), arc.direction);
    }
    Monitored ma = monitor(a);
    add(branch, ma, PointType::Start, {});
    double ds = arc.initial_step;
    int steps_since_adapt = 0;
    while (static_cast<int>(branch.points.size()) < arc.max_points) {
      std::string why;
      auto next = stage_.stepper->step(a, ds, &why);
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
            *stage_.stepper, a, next->step, parameter(a) - bound, pb - bound,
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
      if (stage_.problem->period(b.u) > settings_.max_period) {
        branch.stop_reason = "period " + format_number(stage_.problem->period(b.u)) +
                             " above max_period " + format_number(settings_.max_period);
        mark_end(branch);
        return branch;
      }
      // The phase condition now refers to b: the curve through b of the updated problem has a
      // slightly different tangent (in the direction of u'); recompute it so that step angles
      // compare like with like.
      stage_.problem->accept(b.u);
      a = b;
      a.tangent = stage_.stepper->tangent(a.u, a.tangent);
      ma = std::move(mb);
      ma.point.tangent = a.tangent;
      if (settings_.adapt_mesh_every > 0 && ++steps_since_adapt >= settings_.adapt_mesh_every) {
        steps_since_adapt = 0;
        remesh(a);
        ma = monitor(a);
      }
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
    if (settings_.compute_floquet)
      m.floquet = solver_or_default(settings_.floquet.get()).multipliers(*stage_.problem, p.u);
    return m;
  }

  void add(OrbitBranch& branch, const Monitored& m, PointType type,
           std::map<std::string, double> data) const {
    PeriodicOrbit orbit = stage_.problem->unpack(m.point.u);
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

  static std::string label(PointType type) {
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

  void mark_end(OrbitBranch& branch) const {
    if (branch.points.size() < 2 || branch.points.back().type != PointType::Regular) return;
    branch.points.back().type = PointType::End;
    branch.special_points.push_back({PointType::End, branch.points.size() - 1, "EP", {}});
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
      return locate_on_segment(*stage_.stepper, a.point, ds, fa, fb, phi, tol);
    };
    const int n = static_cast<int>(a.point.u.size());
    if (settings_.detect_folds && a.point.tangent[n - 1] * b.point.tangent[n - 1] < 0) {
      auto p = locate(a.point.tangent[n - 1], b.point.tangent[n - 1],
                      [&](const ArcPoint& q) { return q.tangent[n - 1]; });
      if (p) found.push_back({PointType::Fold, monitor(*p), {}});
    }
    if (settings_.compute_floquet && a.floquet.values.size() && b.floquet.values.size() &&
        multipliers_trusted(branch, a) && multipliers_trusted(branch, b)) {
      if (settings_.detect_period_doubling &&
          std::abs(count_flip(a.floquet.values) - count_flip(b.floquet.values)) == 1) {
        // psi = det(M + I) with each factor scaled into the unit disc, (mu + 1)/(1 + |mu|):
        // continuous, real, of the sign of the number of real multipliers beyond -1, and
        // defined whether or not a real multiplier exists on both sides.
        auto phi = [&](const ArcPoint& q) { return flip_test(monitor(q).floquet); };
        auto p = locate(flip_test(a.floquet), flip_test(b.floquet), phi);
        if (p) {
          Monitored m = monitor(*p);
          const Complex mu = closest(m.floquet.values, -1.0, true, false);
          found.push_back({PointType::PeriodDoubling, std::move(m), {{"multiplier", mu.real()}}});
        }
      }
      if (settings_.detect_neimark_sacker &&
          std::abs(count_torus(a.floquet.values) - count_torus(b.floquet.values)) == 2) {
        Complex tracked = closest(a.floquet.values, Complex(0.0, 1.0), false, true);
        const Complex end_value = closest(b.floquet.values, tracked, false, true);
        auto phi = [&](const ArcPoint& q) {
          tracked = closest(monitor(q).floquet.values, tracked, false, true);
          return std::abs(tracked) - 1.0;
        };
        auto p = locate(std::abs(tracked) - 1.0, std::abs(end_value) - 1.0, phi);
        if (p)
          found.push_back(
              {PointType::NeimarkSacker, monitor(*p), {{"rotation_angle", std::arg(tracked)}}});
      }
    }
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
      return std::abs(x.m.point.arclength) < std::abs(y.m.point.arclength);
    });
    for (Found& f : found) add(branch, f.m, f.type, std::move(f.data));
  }

  // The multipliers of an autonomous orbit are trusted while the trivial one is at 1 to
  // floquet_tolerance; the first orbit where that fails is reported once in the warnings.
  bool multipliers_trusted(OrbitBranch& branch, const Monitored& m) {
    if (!m.floquet.autonomous || m.floquet.trivial_error <= settings_.floquet_tolerance)
      return true;
    if (!warned_inaccurate_) {
      warned_inaccurate_ = true;
      branch.warnings.push_back(
          "Floquet multipliers inaccurate from " + parameter_name() + " = " +
          format_number(parameter(m.point)) + ", period " +
          format_number(stage_.problem->period(m.point.u)) +
          " on (|mu_trivial - 1| = " + format_number(m.floquet.trivial_error) +
          " > floquet_tolerance " + format_number(settings_.floquet_tolerance) +
          "): period doublings and Neimark-Sacker points not detected there");
    }
    return false;
  }

  // Re-equidistribute the mesh at the current point; the tangent is interpolated too.
  void remesh(ArcPoint& a) {
    PeriodicOrbit orbit = stage_.problem->unpack(a.u);
    PeriodicOrbit adapted = adapt_mesh(orbit);
    PeriodicOrbit tangent_profile = orbit;
    const int n = orbit.dim();
    tangent_profile.values = Eigen::Map<const Mat>(a.tangent.data(), n, orbit.mesh.points());
    tangent_profile.shift = Vec::Zero(n);
    const PeriodicOrbit tangent_adapted = tangent_profile.remeshed(adapted.mesh);
    const Vec tail = a.tangent.tail(a.tangent.size() - stage_.problem->state_unknowns());
    stage_ = make_stage(field_, adapted, free_, settings_);
    a.u = stage_.problem->pack(adapted);
    a.tangent.resize(a.u.size());
    a.tangent.head(stage_.problem->state_unknowns()) =
        Eigen::Map<const Vec>(tangent_adapted.values.data(), stage_.problem->state_unknowns());
    a.tangent.tail(tail.size()) = tail;
    // Back onto the discrete solution set of the new mesh, with a fresh tangent.
    auto corrected = stage_.stepper->correct(a, 0.0);
    if (corrected) {
      corrected->arclength = a.arclength;
      a = *corrected;
      stage_.problem->accept(a.u);
    }
    a.tangent = stage_.stepper->tangent(a.u, a.tangent);
  }

  const VectorField& field_;
  int free_;
  const OrbitSettings& settings_;
  Stage stage_;
  bool warned_inaccurate_ = false;
};

}  // namespace

PeriodicOrbit correct_periodic_orbit(const VectorField& field, const PeriodicOrbit& guess,
                                     const NewtonSettings& newton, int subharmonic) {
  PeriodicOrbitProblem problem(field, guess, {}, subharmonic);
  NewtonResult r = newton_solve(problem, problem.pack(guess), newton);
  if (!r.converged)
    throw NumericalError(
        "periodic orbit Newton (collocation, NTST = " + std::to_string(guess.mesh.intervals()) +
            ", NCOL = " + std::to_string(guess.mesh.degree()) + ")",
        r.diagnostics());
  PeriodicOrbit orbit = problem.unpack(r.u);
  orbit.floquet = solver_or_default(nullptr).multipliers(problem, r.u);
  return orbit;
}

FloquetMultipliers floquet_multipliers(const VectorField& field, const PeriodicOrbit& orbit,
                                       int subharmonic, const FloquetSolver* solver) {
  PeriodicOrbitProblem problem(field, orbit, {}, subharmonic);
  return solver_or_default(solver).multipliers(problem, problem.pack(orbit));
}

OrbitBranch continue_periodic_orbits(const VectorField& field, const PeriodicOrbit& start,
                                     int free_parameter, const OrbitSettings& settings) {
  if (free_parameter < 0 || free_parameter >= field.parameters().size())
    throw std::out_of_range("continue_periodic_orbits: free parameter index");
  const PeriodicOrbit orbit =
      correct_periodic_orbit(field, start, settings.arclength.newton, settings.subharmonic);
  OrbitTracer tracer(field, free_parameter, settings);
  return tracer.run(orbit);
}

OrbitBranch continue_orbits_from_hopf(const VectorField& field, const Branch& equilibria,
                                      const SpecialPoint& hopf, const CollocationMesh& mesh,
                                      const OrbitSettings& settings) {
  if (hopf.type != PointType::Hopf || equilibria.free_parameters.size() != 1)
    throw std::invalid_argument(
        "continue_orbits_from_hopf: needs a Hopf point on an equilibrium branch");
  const Point& h = hopf.point(equilibria);
  const double omega = hopf.data.at("frequency");
  const int n = field.dim();
  Mat fx;
  field.jacobian(0.0, h.x, h.p, fx, nullptr);
  Eigen::ComplexEigenSolver<CMat> eig(fx.cast<Complex>());
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < eig.eigenvalues().size(); ++i)
    if (std::abs(eig.eigenvalues()[i] - Complex(0, omega)) <
        std::abs(eig.eigenvalues()[best] - Complex(0, omega)))
      best = i;
  const CVec q = eig.eigenvectors().col(best).normalized();

  // The trivial orbit x(tau) = x_H with T = 2 pi / omega is a branch point of the collocation
  // problem; the family of small orbits leaves it along v(tau) = Re(q exp(2 pi i tau)).
  PeriodicOrbit trivial;
  trivial.mesh = mesh;
  trivial.values = h.x.replicate(1, mesh.points());
  trivial.period = 2 * kPi / omega;
  trivial.parameters = h.p;
  trivial.shift = Vec::Zero(n);
  PeriodicOrbit direction = trivial;
  for (int k = 0; k < mesh.points(); ++k) {
    const double tau = mesh.time(k);
    direction.values.col(k) = (q * std::exp(Complex(0, 2 * kPi * tau))).real();
  }
  // The phase reference must not be the constant orbit (its phase row vanishes): use the
  // small orbit along the direction.
  PeriodicOrbit reference = trivial;
  reference.values += settings.arclength.initial_step * direction.values;
  OrbitTracer tracer(field, equilibria.free_parameters[0], settings);
  OrbitBranch branch = tracer.run(trivial, &direction, &reference);
  branch.special_points.insert(
      branch.special_points.begin() + 1,
      {PointType::Hopf, 0, to_label(PointType::Hopf), {{"frequency", omega}}});
  return branch;
}

Mat flip_eigenfunction(const VectorField& field, const PeriodicOrbit& orbit, int subharmonic) {
  PeriodicOrbitProblem problem(field, orbit, {}, subharmonic);
  const Vec u = problem.pack(orbit);
  SpMat J;
  problem.sparse_jacobian(u, J);
  const int n = orbit.dim(), P = orbit.mesh.points(), rows = n * (P - 1);
  // [collocation rows, state columns; v_N + v_0 = 0]: square n P, singular at a flip.
  std::vector<Eigen::Triplet<double>> entries;
  for (int k = 0; k < J.outerSize(); ++k)
    for (SpMat::InnerIterator it(J, k); it; ++it)
      if (it.row() < rows && it.col() < n * P)
        entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  for (int c = 0; c < n; ++c) {
    entries.emplace_back(rows + c, c, 1.0);
    entries.emplace_back(rows + c, (P - 1) * n + c, 1.0);
  }
  SpMat A(n * P, n * P);
  A.setFromTriplets(entries.begin(), entries.end());
  auto lu = make_linear_solver(problem.sparse_solver(), true);
  try {
    lu->factorize(A);
  } catch (const NumericalError&) {
    // Exactly singular: shift by a tiny multiple of the identity (inverse iteration does not
    // need the exact operator).
    SpMat I(n * P, n * P);
    I.setIdentity();
    lu->factorize(SpMat(A + 1e-12 * I));
  }
  Vec y(n * P);
  for (int i = 0; i < n * P; ++i) y[i] = 1.0 + 0.5 * std::sin(1.0 + 3.0 * i);
  y.normalize();
  for (int it = 0; it < 4; ++it) y = lu->solve(y).normalized();
  Mat v = Eigen::Map<const Mat>(y.data(), n, P);
  const Vec* w = problem.metric();
  const double norm = std::sqrt(w->head(n * P).cwiseProduct(y).dot(y));
  return v / norm;
}

OrbitBranch switch_at_period_doubling(const VectorField& field, const OrbitBranch& family,
                                      const SpecialPoint& period_doubling,
                                      const OrbitSettings& settings) {
  if (period_doubling.type != PointType::PeriodDoubling)
    throw std::invalid_argument("switch_at_period_doubling: not a period-doubling point");
  const PeriodicOrbit& orbit = family.orbits.at(period_doubling.index);
  const int n = orbit.dim(), N = orbit.mesh.intervals(), m = orbit.mesh.degree();
  const Mat v = flip_eigenfunction(field, orbit, settings.subharmonic);
  // Twice around: mesh [tau/2, 1/2 + tau/2], values [u, u + shift], direction [v, -v].
  Vec mesh(2 * N + 1);
  for (int j = 0; j <= N; ++j) {
    mesh[j] = 0.5 * orbit.mesh.mesh()[j];
    mesh[N + j] = 0.5 + 0.5 * orbit.mesh.mesh()[j];
  }
  mesh[2 * N] = 1.0;
  PeriodicOrbit doubled;
  doubled.mesh = CollocationMesh(mesh, m);
  const int P = orbit.mesh.points();
  doubled.values.resize(n, 2 * P - 1);
  doubled.values.leftCols(P) = orbit.values;
  doubled.values.rightCols(P - 1) = orbit.values.rightCols(P - 1).colwise() + orbit.shift;
  doubled.period = 2 * orbit.period;
  doubled.parameters = orbit.parameters;
  doubled.shift = 2 * orbit.shift;
  PeriodicOrbit direction = doubled;
  direction.values.leftCols(P) = v;
  direction.values.rightCols(P - 1) = -v.rightCols(P - 1);
  direction.shift = Vec::Zero(n);
  OrbitSettings doubled_settings = settings;
  doubled_settings.subharmonic = 2 * settings.subharmonic;
  OrbitTracer tracer(field, family.free_parameters.at(0), doubled_settings);
  OrbitBranch branch = tracer.run(doubled, &direction, &doubled);
  branch.special_points.insert(branch.special_points.begin() + 1,
                               {PointType::PeriodDoubling, 0, "PD", {}});
  return branch;
}

PeriodicOrbit adapt_mesh(const PeriodicOrbit& orbit) {
  const CollocationMesh& mesh = orbit.mesh;
  const int m = mesh.degree(), N = mesh.intervals(), n = orbit.dim();
  // NCOL-th derivative on each interval: the m-th forward difference of the equally spaced
  // representation values over (h/m)^m.
  Vec binom(m + 1);
  binom[0] = 1;
  for (int i = 1; i <= m; ++i) binom[i] = binom[i - 1] * (m - i + 1) / i;
  Mat deriv(n, N);
  for (int j = 0; j < N; ++j) {
    Vec d = Vec::Zero(n);
    for (int i = 0; i <= m; ++i)
      d += ((m - i) % 2 ? -1.0 : 1.0) * binom[i] * orbit.values.col(j * m + i);
    deriv.col(j) = d / std::pow(mesh.width(j) / m, m);
  }
  // (m+1)-th derivative at the mesh points from the jumps (periodic wrap-around), and the
  // monitor |u^(m+1)|^(1/(m+1)) per interval.
  Vec monitor(N);
  for (int j = 0; j < N; ++j) {
    const int left = (j + N - 1) % N, right = (j + 1) % N;
    const double jl = (deriv.col(j) - deriv.col(left)).lpNorm<Eigen::Infinity>() /
                      (0.5 * (mesh.width(j) + mesh.width(left)));
    const double jr = (deriv.col(right) - deriv.col(j)).lpNorm<Eigen::Infinity>() /
                      (0.5 * (mesh.width(j) + mesh.width(right)));
    monitor[j] = std::pow(0.5 * (jl + jr), 1.0 / (m + 1));
  }
  const double floor = 1e-6 * std::max(monitor.maxCoeff(), 1e-300);
  Vec cumulative(N + 1);
  cumulative[0] = 0;
  for (int j = 0; j < N; ++j)
    cumulative[j + 1] = cumulative[j] + mesh.width(j) * std::max(monitor[j], floor);
  if (!(cumulative[N] > 0)) return orbit;
  Vec new_mesh(N + 1);
  new_mesh[0] = 0.0;
  new_mesh[N] = 1.0;
  int j = 0;
  for (int k = 1; k < N; ++k) {
    const double target = cumulative[N] * k / N;
    while (cumulative[j + 1] < target) ++j;
    const double frac = (target - cumulative[j]) / (cumulative[j + 1] - cumulative[j]);
    new_mesh[k] = mesh.mesh()[j] + frac * mesh.width(j);
  }
  return orbit.remeshed(CollocationMesh(new_mesh, m));
}

}  // namespace cont
