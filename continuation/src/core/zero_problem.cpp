#include "cont/core/zero_problem.hpp"

namespace cont {

void ZeroProblem::sparse_jacobian(const Vec& u, SpMat& J) const {
  Mat dense;
  jacobian(u, dense);
  J = dense.sparseView();
}

std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind,
                                                 const ZeroProblem& problem) {
  if (kind == LinearSolverKind::Automatic && problem.is_sparse()) kind = problem.sparse_solver();
  return make_linear_solver(kind, problem.is_sparse());
}

}  // namespace cont
