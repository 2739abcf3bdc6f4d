#include "cont/periodic/cycle_bifurcations.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "cont/arclength/pseudo_arclength.hpp"
#include "cont/core/errors.hpp"
#include "cont/linalg/bordered.hpp"
#include "cont/newton/newton.hpp"

namespace cont {

namespace {

std::vector<Eigen::Triplet<double>> triplets(const SpMat& J) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(J.nonZeros()));
  for (int k = 0; k < J.outerSize(); ++k)
    for (SpMat::InnerIterator it(J, k); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  return t;
}

}  // namespace

CycleBifurcationSystem::CycleBifurcationSystem(const VectorField& field, const PeriodicOrbit& orbit,
                                               std::array<int, 2> parameters, CycleBifurcation kind,
                                               int subharmonic)
    : orbit_problem_(field, orbit, {parameters[0], parameters[1]}, subharmonic), kind_(kind) {
  const int ns = orbit_problem_.state_unknowns();
  operator_size_ = kind_ == CycleBifurcation::FoldOfCycles
                       ? orbit_problem_.num_equations()  // = ns + (autonomous ? 1 : 0)
                       : ns;
  initialise_borders(orbit_problem_.pack(orbit));
}

SpMat CycleBifurcationSystem::singular_operator(const SpMat& J) const {
  const int ns = orbit_problem_.state_unknowns();
  const int size = operator_size_;
  std::vector<Eigen::Triplet<double>> entries;
  if (kind_ == CycleBifurcation::FoldOfCycles) {
    // All equations, the columns of (u, T): drop the two parameter columns.
    for (const auto& t : triplets(J))
      if (t.col() < size) entries.push_back(t);
  } else {
    // Collocation rows and state columns, then v(1) + v(0) = 0.
    const int n = orbit_problem_.mesh().points() > 0 ? ns / orbit_problem_.mesh().points() : 0;
    const int rows = ns - n;
    for (const auto& t : triplets(J))
      if (t.row() < rows && t.col() < ns) entries.push_back(t);
    for (int c = 0; c < n; ++c) {
      entries.emplace_back(rows + c, c, 1.0);
      entries.emplace_back(rows + c, ns - n + c, 1.0);
    }
  }
  SpMat A(size, size);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

void CycleBifurcationSystem::initialise_borders(const Vec& u) {
  SpMat J;
  orbit_problem_.sparse_jacobian(u, J);
  const SpMat A = singular_operator(J);
  auto lu = make_linear_solver(LinearSolverKind::Umfpack, true);
  auto lut = make_linear_solver(LinearSolverKind::Umfpack, true);
  SpMat I(operator_size_, operator_size_);
  I.setIdentity();
  try {
    lu->factorize(A);
    lut->factorize(SpMat(A.transpose()));
  } catch (const NumericalError&) {  // exactly singular: a tiny shift for inverse iteration
    lu->factorize(SpMat(A + 1e-12 * I));
    lut->factorize(SpMat(SpMat(A.transpose()) + 1e-12 * I));
  }
  Vec y(operator_size_), z(operator_size_);
  for (int i = 0; i < operator_size_; ++i) {
    y[i] = 1.0 + 0.5 * std::sin(1.0 + 3.0 * i);
    z[i] = 1.0 + 0.5 * std::cos(2.0 + 5.0 * i);
  }
  for (int it = 0; it < 4; ++it) {
    y = lu->solve(y).normalized();
    z = lut->solve(z).normalized();
  }
  c_ = y;
  b_ = z;
}

CycleBifurcationSystem::Test CycleBifurcationSystem::test(const Vec& u) const {
  SpMat J;
  orbit_problem_.sparse_jacobian(u, J);
  BorderedSolver solver(LinearSolverKind::Umfpack);  // collocation structure
  solver.factorize(singular_operator(J), b_, c_, Mat::Zero(1, 1));
  Vec rhs = Vec::Zero(operator_size_ + 1);
  rhs[operator_size_] = 1.0;
  const Vec vg = solver.solve(rhs);
  const Vec wg = solver.solve_transposed(rhs);
  return {vg[operator_size_], vg.head(operator_size_), wg.head(operator_size_)};
}

void CycleBifurcationSystem::residual(const Vec& u, Vec& r) const {
  Vec h;
  orbit_problem_.residual(u, h);
  r.resize(num_equations());
  r.head(h.size()) = h;
  r[h.size()] = test(u).g;
}

void CycleBifurcationSystem::sparse_jacobian(const Vec& u, SpMat& J) const {
  SpMat H;
  orbit_problem_.sparse_jacobian(u, H);
  const Test t = test(u);
  // v embedded in the unknowns (u, T, p1, p2) with zero parameter components.
  Vec direction = Vec::Zero(num_unknowns());
  direction.head(operator_size_) = t.v;  // (u, T) for LPC, u for PD
  const double scale = std::max(1.0, u.lpNorm<Eigen::Infinity>());
  const double h = std::cbrt(std::numeric_limits<double>::epsilon()) * scale /
                   std::max(direction.lpNorm<Eigen::Infinity>(), 1e-300);
  SpMat Jp, Jm;
  orbit_problem_.sparse_jacobian(u + h * direction, Jp);
  orbit_problem_.sparse_jacobian(u - h * direction, Jm);
  const SpMat D = (Jp - Jm) / (2 * h);
  // g_z = -w^T (rows of D that belong to A); the boundary rows of the PD operator are constant.
  Vec w_rows = Vec::Zero(D.rows());
  if (kind_ == CycleBifurcation::FoldOfCycles) {
    w_rows = t.w;
  } else {
    const int n = orbit_problem_.state_unknowns() / orbit_problem_.mesh().points();
    const int rows = orbit_problem_.state_unknowns() - n;
    w_rows.head(rows) = t.w.head(rows);
  }
  const Vec gradient = -(D.transpose() * w_rows);
  auto entries = triplets(H);
  const int last = static_cast<int>(H.rows());
  for (int k = 0; k < gradient.size(); ++k)
    if (gradient[k] != 0.0) entries.emplace_back(last, k, gradient[k]);
  J.resize(num_equations(), num_unknowns());
  J.setFromTriplets(entries.begin(), entries.end());
}

void CycleBifurcationSystem::jacobian(const Vec& u, Mat& J) const {
  SpMat S;
  sparse_jacobian(u, S);
  J = Mat(S);
}

void CycleBifurcationSystem::accept(const Vec& u) {
  orbit_problem_.accept(u);
  const Test t = test(u);
  c_ = t.v.normalized();
  b_ = t.w.normalized();
}

OrbitBranch continue_cycle_bifurcation_curve(const VectorField& field, const OrbitBranch& family,
                                             const SpecialPoint& point, int second_parameter,
                                             const CurveSettings& settings, int subharmonic) {
  CycleBifurcation kind;
  if (point.type == PointType::Fold)
    kind = CycleBifurcation::FoldOfCycles;
  else if (point.type == PointType::PeriodDoubling)
    kind = CycleBifurcation::PeriodDoubling;
  else
    throw std::invalid_argument("continue_cycle_bifurcation_curve: needs an LPC or a PD point");
  const int first = family.free_parameters.at(0);
  const PeriodicOrbit& orbit = family.orbits.at(point.index);
  CycleBifurcationSystem system(field, orbit, {first, second_parameter}, kind, subharmonic);
  const PeriodicOrbitProblem& op = system.orbit_problem();
  const int n_unknowns = system.num_unknowns();
  const int i1 = n_unknowns - 2, i2 = n_unknowns - 1;

  // Make the start an exact bifurcation point in the first parameter: Newton with p2 fixed
  // (the extra equation replaces the parameter's freedom: square system in (u, T, p1)).
  struct FixedSecond final : ZeroProblem {
    const CycleBifurcationSystem& s;
    Vec full;
    FixedSecond(const CycleBifurcationSystem& sys, Vec u) : s(sys), full(std::move(u)) {}
    int num_unknowns() const override { return s.num_unknowns() - 1; }
    int num_equations() const override { return s.num_equations(); }
    Vec embed(const Vec& y) const {
      Vec u = full;
      u.head(y.size()) = y;
      return u;
    }
    void residual(const Vec& y, Vec& r) const override { s.residual(embed(y), r); }
    bool is_sparse() const override { return true; }
    LinearSolverKind sparse_solver() const override { return LinearSolverKind::Umfpack; }
    void sparse_jacobian(const Vec& y, SpMat& J) const override {
      SpMat F;
      s.sparse_jacobian(embed(y), F);
      J = F.leftCols(num_unknowns());
    }
    void jacobian(const Vec& y, Mat& J) const override {
      SpMat S;
      sparse_jacobian(y, S);
      J = Mat(S);
    }
    double residual_scale(const Vec& y) const override { return s.residual_scale(embed(y)); }
  };
  Vec u0 = op.pack(orbit);
  {
    FixedSecond square(system, u0);
    NewtonResult r = newton_solve(square, u0.head(n_unknowns - 1), settings.arclength.newton);
    if (!r.converged)
      throw NumericalError(
          "cycle bifurcation curve start (Newton on the minimally augmented system)",
          r.diagnostics());
    u0.head(n_unknowns - 1) = r.u;
  }
  system.accept(u0);

  OrbitBranch branch;
  branch.model = field.name();
  branch.kind =
      kind == CycleBifurcation::FoldOfCycles ? "fold of cycles curve" : "period-doubling curve";
  branch.state_names = field.state_names();
  branch.parameter_names = field.parameters().names();
  branch.free_parameters = {first, second_parameter};
  branch.extra_names = {"period", "amplitude"};
  const auto& arc = settings.arclength;
  PseudoArclength stepper(system, arc, i2);
  const PeriodicSchurFloquet floquet;
  auto add = [&](const ArcPoint& a, PointType type) {
    PeriodicOrbit o = op.unpack(a.u);
    if (settings.compute_stability) {
      PeriodicOrbitProblem single(field, o, {}, subharmonic);
      o.floquet = floquet.multipliers(single, single.pack(o));
    }
    Point p;
    p.x = o.values.col(0);
    p.p = o.parameters;
    p.arclength = a.arclength;
    p.eigenvalues = o.floquet.values;
    p.unstable = o.floquet.unstable;
    p.newton_iterations = a.iterations;
    p.step = a.step;
    p.extra = Vec(2);
    p.extra << o.period, o.amplitude().maxCoeff();
    p.type = type;
    branch.points.push_back(std::move(p));
    branch.orbits.push_back(std::move(o));
    if (type != PointType::Regular)
      branch.special_points.push_back({type, branch.points.size() - 1, to_label(type), {}});
  };
  ArcPoint a = stepper.start(u0, arc.direction);
  add(a, PointType::Start);
  double ds = arc.initial_step;
  while (static_cast<int>(branch.points.size()) < arc.max_points) {
    std::string why;
    auto next = stepper.step(a, ds, &why);
    if (!next) {
      branch.stop_reason = "step size fell below min_step; last failure: " + why;
      branch.failed = true;
      break;
    }
    std::optional<ArcPoint> end;
    for (int k = 0; k < 2 && !end; ++k) {
      const int i = k == 0 ? i1 : i2;
      const double lo = k == 0 ? settings.first_parameter_min : arc.parameter_min;
      const double hi = k == 0 ? settings.first_parameter_max : arc.parameter_max;
      const double v = next->u[i];
      if (v <= hi && v >= lo) continue;
      const double bound = v > hi ? hi : lo;
      end = locate_on_segment(
          stepper, a, next->step, a.u[i] - bound, v - bound,
          [&](const ArcPoint& q) { return q.u[i] - bound; }, 1e-12 * (1 + std::abs(next->step)));
      if (!end) end = next;
      std::ostringstream msg;
      msg << "parameter bound " << field.parameters()[k == 0 ? first : second_parameter].name
          << " = " << bound;
      branch.stop_reason = msg.str();
    }
    if (end) {
      add(*end, PointType::End);
      return branch;
    }
    add(*next, PointType::Regular);
    system.accept(next->u);
    a = *next;
    a.tangent = stepper.tangent(a.u, a.tangent);  // the phase reference moved to a
  }
  if (branch.stop_reason.empty())
    branch.stop_reason = "point budget of " + std::to_string(arc.max_points) + " points";
  if (branch.points.size() > 1 && branch.points.back().type == PointType::Regular) {
    branch.points.back().type = PointType::End;
    branch.special_points.push_back({PointType::End, branch.points.size() - 1, "EP", {}});
  }
  return branch;
}

}  // namespace cont
