#pragma once
// A zero problem H(u) = 0, H: R^M -> R^K, with its exact Jacobian (COCO's "zero function").
// Square problems (K = M) are solved by Newton; problems with one more unknown than equations
// (K = M - 1) define a curve, traced by pseudo-arclength continuation. Every extended system of
// the engine (equilibria in one parameter, minimally augmented fold and Hopf systems in one or
// two parameters) is a ZeroProblem wrapping a VectorField.

#include <memory>
#include <string>
#include <vector>

#include "cont/core/types.hpp"
#include "cont/linalg/linear_solver.hpp"

namespace cont {

class ZeroProblem {
 public:
  virtual ~ZeroProblem() = default;
  virtual int num_unknowns() const = 0;
  virtual int num_equations() const = 0;
  virtual void residual(const Vec& u, Vec& r) const = 0;
  /// J = dH/du, num_equations x num_unknowns.
  virtual void jacobian(const Vec& u, Mat& J) const = 0;
  /// Large sparse problems override both: solvers then factorise with a sparse LU.
  virtual bool is_sparse() const { return false; }
  virtual void sparse_jacobian(const Vec& u, SpMat& J) const;
  /// The sparse LU that suits the Jacobian's structure; LinearSolverKind::Automatic resolves to
  /// it. KLU for the low-fill Jacobians of discretised fields (bench/bench_continuation);
  /// collocation problems of periodic orbits choose UMFPACK, whose fill stays linear in NTST
  /// where KLU's grows quadratically (bench/bench_periodic).
  virtual LinearSolverKind sparse_solver() const { return LinearSolverKind::Klu; }
  /// Called with each accepted solution: extended systems update their borders here.
  virtual void accept(const Vec& /*u*/) {}
  /// Diagonal weights W of the inner product <a, b> = sum W_i a_i b_i that pseudo-arclength
  /// uses for its tangent, step and angle; nullptr = Euclidean. Discretised problems give
  /// quadrature weights so that the arclength measures the L2 norm of the function.
  virtual const Vec* metric() const { return nullptr; }
  /// Size of the terms that the equations balance at u (e.g. |T f| of a collocation problem):
  /// Newton's residual tolerance is relative to max(1, residual_scale). Default 1.
  virtual double residual_scale(const Vec& /*u*/) const { return 1.0; }
};

/// A linear solver for systems with the problem's Jacobian: `kind`, or for Automatic dense LU
/// (dense problems) or problem.sparse_solver() (sparse ones).
std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind, const ZeroProblem& problem);

}  // namespace cont
