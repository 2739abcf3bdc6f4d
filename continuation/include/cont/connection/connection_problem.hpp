#pragma once
// Connecting orbits between saddles as a boundary-value problem on a truncated interval with
// projection boundary conditions (Beyn 1990; Doedel & Friedman 1989; AUTO's HomCont,
// Champneys, Kuznetsov & Sandstede 1996), discretised by orthogonal collocation:
//
//   x'(tau) = T f(x(tau); p)                  collocation at the Gauss points (sparse blocks)
//   f(x0*; p) = 0   [ f(x1*; p) = 0 ]         the equilibria (x1* = x0* + shift if shifted)
//   Q^T (I - v v^T) (x(0) - x0*) = 0          x(0) in the unstable eigenspace E^u(x0*)  (n - 1)
//   w^T (x(1) - x1*) = 0                      x(1) in the stable eigenspace E^s(x1*)     (1)
//   int_0^1 <x - x_ref, x_ref'> dtau = 0      integral phase condition (HomCont)         (1)
//
// v is the unit unstable eigenvector of f_x(x0*; p), w the unit left eigenvector of the unstable
// eigenvalue of f_x(x1*; p) (w annihilates E^s(x1*)), Q an orthonormal basis of v_ref^perp taken
// at the reference solution. The truncation time T is fixed. With one free parameter the system
// is square: the connection parameter is solved for; with two it is a curve (the threshold
// curve), traced by pseudo-arclength.
//
// Scope and simplification: the source must have a one-dimensional unstable manifold and the
// target a one-dimensional unstable manifold too (a codimension-one connection, e.g. saddles of
// index 1 in any dimension). The eigenspaces in the boundary conditions are then spanned by one
// eigenvector each, which is computed directly from the eigen-decomposition at the current
// (x*, p) inside the residual: the conditions follow the equilibria exactly and no Riccati
// continuation of invariant subspaces (De Witte, Govaerts, Kuznetsov & Friedman 2012) is
// needed. The Jacobian columns of these conditions with respect to x* and p are central
// differences of that exact function (eigen-solves of n x n matrices); everything else is exact.
// The residual is exact, so Newton converges to the exact discrete solution.
//
// Error of the truncation (Beyn 1990, Sandstede 1993): with projection conditions the parameter
// error decays like exp(-2 mu T), mu set by the leading eigenvalues at both ends and the split
// of T between them; tests check it by lengthening T.

#include <vector>

#include "cont/connection/connecting_orbit.hpp"
#include "cont/core/vector_field.hpp"
#include "cont/core/zero_problem.hpp"

namespace cont {

class ConnectionProblem final : public ZeroProblem {
 public:
  /// `reference` gives the mesh, T, the parameters (free ones are unknowns), the equilibria,
  /// the kind (shift) and the phase reference. The field must be autonomous.
  ConnectionProblem(const VectorField& field, const ConnectingOrbit& reference,
                    std::vector<int> free_parameters);

  int num_unknowns() const override;
  int num_equations() const override;
  void residual(const Vec& u, Vec& r) const override;
  void jacobian(const Vec& u, Mat& J) const override;
  bool is_sparse() const override { return true; }
  void sparse_jacobian(const Vec& u, SpMat& J) const override;
  void accept(const Vec& u) override;  // new phase reference and projection bases
  const Vec* metric() const override { return &metric_; }
  /// max |x'| over the representation points (= T max |f| on a solution).
  double residual_scale(const Vec& u) const override;

  Vec pack(const ConnectingOrbit& orbit) const;
  ConnectingOrbit unpack(const Vec& u) const;
  Vec parameters(const Vec& u) const;
  const std::vector<int>& free_parameters() const { return free_; }
  int state_unknowns() const { return n_ * reference_.mesh.points(); }
  /// Index of the first free parameter in u (the last unknowns are the free parameters).
  int parameter_offset() const { return num_unknowns() - static_cast<int>(free_.size()); }

  /// Unstable eigenvalue of the source and of the target at u.
  double source_unstable_eigenvalue(const Vec& u) const;
  double target_unstable_eigenvalue(const Vec& u) const;

 private:
  struct Ends {
    Vec start;  // n - 1 rows
    double end = 0.0;
  };
  // The boundary residuals at x(0), x(1) for equilibria x0*, x1* and parameters p.
  Ends boundary(const Vec& x_start, const Vec& x_end, const Vec& source, const Vec& target,
                const Vec& p) const;
  Vec source_of(const Vec& u) const;
  Vec target_of(const Vec& u) const;

  const VectorField& field_;
  ConnectingOrbit reference_;
  Mat reference_slope_;  // x_ref' at the Gauss points, n x (NTST NCOL)
  std::vector<int> free_;
  int n_;
  bool shifted_;
  Mat basis_;          // Q: n x (n - 1), orthonormal basis of v_ref^perp
  Vec v_ref_, w_ref_;  // orientation of the eigenvectors
  double lambda_source_ = 0.0, lambda_target_ = 0.0;  // eigenvalues tracked from the reference
  Vec metric_;
};

}  // namespace cont
