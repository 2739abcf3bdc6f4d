#include "cont/bifurcation/branch_point_test.hpp"

#include <cmath>
#include <limits>

#include "cont/core/errors.hpp"
#include "cont/linalg/bordered.hpp"

namespace cont {

namespace {

// Factorises [M b; c^T 0] for M = [H_u; t^T] (dense or sparse).
void factorize_bordered(const ZeroProblem& problem, const ArcPoint& point, const Vec& b,
                        const Vec& c, BorderedSolver& solver) {
  if (problem.is_sparse()) {
    SpMat M;
    tangent_matrix(problem, point.u, point.tangent, nullptr, &M);
    solver.factorize(M, b, c, Mat::Zero(1, 1));
  } else {
    Mat M;
    tangent_matrix(problem, point.u, point.tangent, &M, nullptr);
    solver.factorize(M, b, c, Mat::Zero(1, 1));
  }
}

// H_u(u) y, dense or sparse.
Vec jacobian_times(const ZeroProblem& problem, const Vec& u, const Vec& y) {
  if (problem.is_sparse()) {
    SpMat J;
    problem.sparse_jacobian(u, J);
    return J * y;
  }
  Mat J;
  problem.jacobian(u, J);
  return J * y;
}

}  // namespace

BranchPointTest::BranchPointTest(const ZeroProblem& problem, const ArcPoint& start,
                                 LinearSolverKind solver)
    : problem_(problem), kind_(solver) {
  reset(start);
}

void BranchPointTest::reset(const ArcPoint& start) {
  const ZeroProblem& problem = problem_;
  const int n = problem.num_unknowns();
  // Inverse iteration on M^T M converges to the right singular vector of the smallest singular
  // value; M c is then along the left one. A deterministic start vector.
  auto lu = make_linear_solver(kind_, problem);
  auto lut = make_linear_solver(kind_, problem);
  if (problem.is_sparse()) {
    SpMat M;
    tangent_matrix(problem, start.u, start.tangent, nullptr, &M);
    lu->factorize(M);
    lut->factorize(SpMat(M.transpose()));
  } else {
    Mat M;
    tangent_matrix(problem, start.u, start.tangent, &M, nullptr);
    lu->factorize(M);
    lut->factorize(Mat(M.transpose()));
  }
  Vec y(n);
  for (int i = 0; i < n; ++i) y[i] = 1.0 + 0.5 * std::sin(1.0 + 3.0 * i);
  y.normalize();
  for (int it = 0; it < 4; ++it) y = lu->solve(lut->solve(y)).normalized();
  c_ = y;
  b_ = lut->solve(c_).normalized();  // M^{-T} c is along the left singular vector
}

BranchPointTest::Value BranchPointTest::evaluate(const ArcPoint& point) const {
  const int n = problem_.num_unknowns();
  BorderedSolver solver(kind_);
  factorize_bordered(problem_, point, b_, c_, solver);
  Vec rhs = Vec::Zero(n + 1);
  rhs[n] = 1.0;
  const Vec vg = solver.solve(rhs);
  const Vec wg = solver.solve_transposed(rhs);
  return {vg[n], vg.head(n), wg.head(n)};
}

void BranchPointTest::update(const ArcPoint& point) {
  const Value value = evaluate(point);
  c_ = value.v.normalized();
  b_ = value.w.normalized();
}

BranchDirections branch_directions(const ZeroProblem& problem, const Vec& u,
                                   const Vec& tangent_guess, const Vec& kernel_guess,
                                   const Vec& left_guess) {
  const int m = problem.num_equations();
  const int n = problem.num_unknowns();
  // Kernel and left kernel of H_u at u by the doubly bordered system
  //   [ H_u  psi0 ] [ phi ]   [ 0 ]
  //   [ Phi0^T  0 ] [ mu  ] = [ e_j ],   Phi0 = [t, v] (n x 2), psi0 the left guess (m x 1),
  // square of size n + 1 = m + 2; its transpose gives psi.
  Mat Phi0(n, 2);
  Phi0.col(0) = tangent_guess.normalized();
  Phi0.col(1) = (kernel_guess - kernel_guess.dot(Phi0.col(0)) * Phi0.col(0)).normalized();
  const Vec psi0 = left_guess.head(m).normalized();
  auto solver = make_linear_solver(LinearSolverKind::Automatic, problem);
  auto solver_t = make_linear_solver(LinearSolverKind::Automatic, problem);
  if (problem.is_sparse()) {
    SpMat J;
    problem.sparse_jacobian(u, J);
    std::vector<Eigen::Triplet<double>> entries;
    for (int k = 0; k < J.outerSize(); ++k)
      for (SpMat::InnerIterator it(J, k); it; ++it)
        entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
    for (int i = 0; i < m; ++i) entries.emplace_back(i, n, psi0[i]);
    for (int j = 0; j < n; ++j) {
      entries.emplace_back(m, j, Phi0(j, 0));
      entries.emplace_back(m + 1, j, Phi0(j, 1));
    }
    SpMat A(n + 1, n + 1);
    A.setFromTriplets(entries.begin(), entries.end());
    solver->factorize(A);
    solver_t->factorize(SpMat(A.transpose()));
  } else {
    Mat J;
    problem.jacobian(u, J);
    Mat A = Mat::Zero(n + 1, n + 1);
    A.topLeftCorner(m, n) = J;
    A.block(0, n, m, 1) = psi0;
    A.bottomLeftCorner(2, n) = Phi0.transpose();
    solver->factorize(A);
    solver_t->factorize(Mat(A.transpose()));
  }
  Mat Phi(n, 2);
  for (int j = 0; j < 2; ++j) {
    Vec rhs = Vec::Zero(n + 1);
    rhs[m + j] = 1.0;
    Phi.col(j) = solver->solve(rhs).head(n);
  }
  Vec rhs = Vec::Zero(n + 1);
  rhs[n] = 1.0;
  const Vec psi = solver_t->solve(rhs).head(m);
  // Orthonormal kernel basis with phi1 along the old branch.
  Vec phi1 = Phi.col(0).normalized();
  Vec phi2 = Phi.col(1) - Phi.col(1).dot(phi1) * phi1;
  phi2.normalize();

  // a_ij = psi^T H_uu[phi_i, phi_j] by central differences of exact Jacobians along phi_j.
  static const double h0 = std::cbrt(std::numeric_limits<double>::epsilon());
  const double h = h0 * std::max(1.0, u.lpNorm<Eigen::Infinity>());
  auto second = [&](const Vec& a, const Vec& b) {
    return psi.dot(jacobian_times(problem, u + h * b, a) - jacobian_times(problem, u - h * b, a)) /
           (2 * h);
  };
  const double a11 = second(phi1, phi1);
  const double a12 = 0.5 * (second(phi1, phi2) + second(phi2, phi1));
  const double a22 = second(phi2, phi2);
  const double disc = a12 * a12 - a11 * a22;
  if (!(disc > 0))
    throw NumericalError("branch switching",
                         "the algebraic branching equation has no two real roots (a11 = " +
                             std::to_string(a11) + ", a12 = " + std::to_string(a12) +
                             ", a22 = " + std::to_string(a22) + "): not a simple branch point");
  // Roots of a11 c^2 + 2 a12 c s + a22 s^2 = 0 as directions (c, s). With t = s/c the roots of
  // a22 t^2 + 2 a12 t + a11 are t1 = q / a22 and t2 = a11 / q, q = -(a12 + sign(a12) sqrt(disc))
  // (no cancellation); as directions (a22, q) and (q, a11), valid also when a22 or a11 is 0.
  const double q = -(a12 + std::copysign(std::sqrt(disc), a12));
  const Vec d1 = a22 * phi1 + q * phi2;
  const Vec d2 = q * phi1 + a11 * phi2;
  return {d1.normalized(), d2.normalized(), disc};
}

}  // namespace cont
