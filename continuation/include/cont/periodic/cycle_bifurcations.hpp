#pragma once
// Two-parameter continuation of bifurcations of periodic orbits: folds of cycles (LPC) and
// period doublings (PD), by minimally augmented collocation systems (Govaerts, Kuznetsov &
// Dhooge 2005, "Numerical continuation of bifurcations of limit cycles in MATLAB", SIAM J.
// Sci. Comput. 27, 231-252; Doedel, Govaerts & Kuznetsov 2003, SIAM J. Numer. Anal. 41):
//
//   the collocation problem H(u, T, p1, p2) = 0 (two free parameters)
//   g(u, T, p1, p2) = 0,  [ A  b ] [ v ]   [ 0 ]
//                         [ c^T 0 ] [ g ] = [ 1 ],
//
// with A the operator that is singular at the bifurcation:
//   LPC  A = dH/d(u, T): the full periodic-orbit Jacobian without the parameter columns;
//   PD   A = the collocation variational operator with anti-periodic boundary conditions
//        v(1) + v(0) = 0 (the flip eigenfunction is its kernel).
// g_z = -w^T d(A v)/dz, by a central difference of exact collocation Jacobians along (v, 0).

#include <array>
#include <memory>

#include "cont/codim1/codim1_continuation.hpp"
#include "cont/core/zero_problem.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/periodic/periodic_problem.hpp"

namespace cont {

enum class CycleBifurcation { FoldOfCycles, PeriodDoubling };

class CycleBifurcationSystem final : public ZeroProblem {
 public:
  /// At (or near) the bifurcation `orbit`; parameters = {continued before, second}.
  CycleBifurcationSystem(const VectorField& field, const PeriodicOrbit& orbit,
                         std::array<int, 2> parameters, CycleBifurcation kind, int subharmonic = 1);

  int num_unknowns() const override { return orbit_problem_.num_unknowns(); }
  int num_equations() const override { return orbit_problem_.num_equations() + 1; }
  void residual(const Vec& u, Vec& r) const override;
  void jacobian(const Vec& u, Mat& J) const override;
  bool is_sparse() const override { return true; }
  LinearSolverKind sparse_solver() const override { return LinearSolverKind::Umfpack; }
  void sparse_jacobian(const Vec& u, SpMat& J) const override;
  void accept(const Vec& u) override;
  const Vec* metric() const override { return orbit_problem_.metric(); }
  double residual_scale(const Vec& u) const override { return orbit_problem_.residual_scale(u); }

  const PeriodicOrbitProblem& orbit_problem() const { return orbit_problem_; }
  CycleBifurcation kind() const { return kind_; }

  struct Test {
    double g;
    Vec v, w;  // right and left vectors of the bordered operator
  };
  Test test(const Vec& u) const;

 private:
  SpMat singular_operator(const SpMat& J) const;  // A from the two-parameter Jacobian
  void initialise_borders(const Vec& u);

  PeriodicOrbitProblem orbit_problem_;
  CycleBifurcation kind_;
  int operator_size_;
  Vec b_, c_;
};

/// Continue the LPC or PD located on `family` (a one-parameter orbit family) in the family's
/// parameter and `second_parameter`. Bounds/direction as for fold and Hopf curves (CurveSettings:
/// the arclength bounds refer to the second parameter). The mesh is kept fixed along the curve.
OrbitBranch continue_cycle_bifurcation_curve(const VectorField& field, const OrbitBranch& family,
                                             const SpecialPoint& point, int second_parameter,
                                             const CurveSettings& settings = {},
                                             int subharmonic = 1);

}  // namespace cont
