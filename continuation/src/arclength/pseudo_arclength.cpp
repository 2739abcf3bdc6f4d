#include "cont/arclength/pseudo_arclength.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "cont/core/errors.hpp"
#include "cont/linalg/linear_solver.hpp"
#include "cont/newton/newton.hpp"

namespace cont {

void tangent_matrix(const ZeroProblem& problem, const Vec& u, const Vec& row, Mat* dense,
                    SpMat* sparse) {
  const int m = problem.num_equations();
  const int n = problem.num_unknowns();
  if (sparse) {
    SpMat J;
    problem.sparse_jacobian(u, J);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(J.nonZeros() + n));
    for (int k = 0; k < J.outerSize(); ++k)
      for (SpMat::InnerIterator it(J, k); it; ++it)
        entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
    for (int j = 0; j < n; ++j)
      if (row[j] != 0.0) entries.emplace_back(m, j, row[j]);
    sparse->resize(n, n);
    sparse->setFromTriplets(entries.begin(), entries.end());
  } else {
    Mat J;
    problem.jacobian(u, J);
    dense->resize(n, n);
    dense->topRows(m) = J;
    dense->row(m) = row.transpose();
  }
}

namespace {

// The corrector: H(u) = 0 and t . (u - u0) = ds.
class Corrector final : public ZeroProblem {
 public:
  // t_ is the weighted tangent W t, so that the constraint is <t, u - u0>_W = ds.
  Corrector(const ZeroProblem& problem, const Vec& u0, const Vec& weighted_tangent, double ds)
      : problem_(problem), u0_(u0), t_(weighted_tangent), ds_(ds) {}
  int num_unknowns() const override { return problem_.num_unknowns(); }
  int num_equations() const override { return problem_.num_unknowns(); }
  void residual(const Vec& u, Vec& r) const override {
    Vec h;
    problem_.residual(u, h);
    r.resize(num_equations());
    r.head(h.size()) = h;
    r[h.size()] = t_.dot(u - u0_) - ds_;
  }
  void jacobian(const Vec& u, Mat& J) const override {
    tangent_matrix(problem_, u, t_, &J, nullptr);
  }
  bool is_sparse() const override { return problem_.is_sparse(); }
  LinearSolverKind sparse_solver() const override { return problem_.sparse_solver(); }
  void sparse_jacobian(const Vec& u, SpMat& J) const override {
    tangent_matrix(problem_, u, t_, nullptr, &J);
  }
  double residual_scale(const Vec& u) const override { return problem_.residual_scale(u); }

 private:
  const ZeroProblem& problem_;
  const Vec& u0_;
  const Vec& t_;
  double ds_;
};

Vec weighted(const ZeroProblem& problem, const Vec& v) {
  const Vec* w = problem.metric();
  return w ? Vec(w->cwiseProduct(v)) : v;
}
double inner(const ZeroProblem& problem, const Vec& a, const Vec& b) {
  return weighted(problem, a).dot(b);
}

}  // namespace

PseudoArclength::PseudoArclength(const ZeroProblem& problem, const ArclengthSettings& settings,
                                 int parameter_index)
    : problem_(problem), settings_(settings), parameter_index_(parameter_index) {
  if (problem.num_unknowns() != problem.num_equations() + 1)
    throw std::invalid_argument(
        "PseudoArclength: the problem must have one more unknown than equations");
}

Vec PseudoArclength::tangent(const Vec& u, const Vec& reference) const {
  // [H_u; (W r)^T] t = e_{N+1}: t spans the kernel of H_u and <r, t>_W = 1 > 0.
  const int n = problem_.num_unknowns();
  auto solver = make_linear_solver(settings_.newton.linear_solver, problem_);
  Vec rhs = Vec::Zero(n);
  rhs[n - 1] = 1.0;
  const Vec row = weighted(problem_, reference);
  if (problem_.is_sparse()) {
    SpMat A;
    tangent_matrix(problem_, u, row, nullptr, &A);
    solver->factorize(A);
  } else {
    Mat A;
    tangent_matrix(problem_, u, row, &A, nullptr);
    solver->factorize(A);
  }
  Vec t = solver->solve(rhs);
  t /= std::sqrt(inner(problem_, t, t));
  return t;
}

ArcPoint PseudoArclength::start(const Vec& u0, int direction, const Vec* fallback) const {
  const int n = problem_.num_unknowns();
  Vec reference = Vec::Zero(n);
  reference[parameter_index_] = direction >= 0 ? 1.0 : -1.0;
  ArcPoint p;
  p.u = u0;
  try {
    p.tangent = tangent(u0, reference);
  } catch (const NumericalError&) {
    // The curve is vertical in the parameter here ([H_u; e_p^T] singular): use the fallback.
    if (!fallback) throw;
    p.tangent = tangent(u0, *fallback);
  }
  return p;
}

ArcPoint PseudoArclength::start_along(const Vec& u0, const Vec& direction) const {
  ArcPoint p;
  p.u = u0;
  p.tangent = tangent(u0, direction / std::sqrt(inner(problem_, direction, direction)));
  return p;
}

std::optional<ArcPoint> PseudoArclength::correct(const ArcPoint& from, double ds,
                                                 std::string* why) const {
  const Vec row = weighted(problem_, from.tangent);
  Corrector corrector(problem_, from.u, row, ds);
  NewtonSettings newton = settings_.newton;
  newton.max_iterations = settings_.corrector_max_iterations;
  newton.damping = false;  // a failing corrector means "step too long": shrink, do not damp
  const Vec predictor = from.u + ds * from.tangent;
  NewtonResult result = newton_solve(corrector, predictor, newton);
  if (!result.converged) {
    if (why) *why = result.diagnostics();
    return std::nullopt;
  }
  ArcPoint p;
  p.u = std::move(result.u);
  try {
    p.tangent = tangent(p.u, from.tangent);
  } catch (const NumericalError&) {
    // Exactly at a branch point the tangent matrix is singular and the tangent undefined; the
    // point itself is a solution. Keep the previous direction.
    p.tangent = from.tangent;
  }
  p.arclength = from.arclength + ds;
  p.iterations = result.iterations;
  p.step = ds;
  return p;
}

std::optional<ArcPoint> PseudoArclength::step(const ArcPoint& from, double& ds,
                                              std::string* why) const {
  const double sign = ds < 0 ? -1.0 : 1.0;
  double h = std::min(std::abs(ds), settings_.max_step);
  while (h >= settings_.min_step) {
    std::string failure;
    auto next = correct(from, sign * h, &failure);
    if (next) {
      const double cosine = std::clamp(inner(problem_, next->tangent, from.tangent), -1.0, 1.0);
      const double angle = std::acos(cosine);
      if (angle <= settings_.max_angle) {
        // AUTO-07p's ADPTDS rule on the number of corrector iterations.
        const int nit = next->iterations;
        double factor = 1.0;
        if (nit <= 1)
          factor = settings_.growth;
        else if (nit == 2)
          factor = std::min(1.5, settings_.growth);
        else if (nit <= settings_.corrector_max_iterations / 2)
          factor = std::min(1.1, settings_.growth);
        ds = sign * std::clamp(h * factor, settings_.min_step, settings_.max_step);
        return next;
      }
      std::ostringstream msg;
      msg << "tangent turned by " << angle << " rad > max_angle " << settings_.max_angle;
      failure = msg.str();
    }
    if (why) {
      std::ostringstream msg;
      msg << "step " << h << ": " << failure;
      *why = msg.str();
    }
    h *= settings_.shrink;
  }
  ds = sign * h;
  return std::nullopt;
}

}  // namespace cont
