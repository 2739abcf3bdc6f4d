#pragma once
// Periodic orbits as a boundary-value problem discretised by orthogonal collocation:
//
//   u'(tau) = T f(T tau, u(tau); p)    at the Gauss points of every mesh interval,
//   u(1) - u(0) = shift                (periodicity, or a rotation on periodic coordinates),
//   int_0^1 <u - u_ref, u_ref'> dtau = 0   (integral phase condition; autonomous systems only).
//
// Unknowns: the values at the representation points (n (NTST NCOL + 1)), the period T for
// autonomous systems (for periodically forced ones T = m * forcing period, m the subharmonic
// order), then the free parameters. With no free parameter the problem is square (Newton on one
// orbit); with one it is a family traced by pseudo-arclength. The Jacobian is assembled sparse:
// per interval an (n NCOL) x (n (NCOL + 1)) block, plus the periodicity rows, the phase row and the
// T / parameter columns, so a sparse LU costs O(NTST).

#include <vector>

#include "cont/core/vector_field.hpp"
#include "cont/core/zero_problem.hpp"
#include "cont/periodic/collocation_segment.hpp"
#include "cont/periodic/periodic_orbit.hpp"

namespace cont {

class PeriodicOrbitProblem final : public ZeroProblem {
 public:
  /// `reference` supplies the mesh, the shift, the parameters (free ones are unknowns) and the
  /// phase reference. `subharmonic` is the period in forcing periods (forced systems only).
  PeriodicOrbitProblem(const VectorField& field, const PeriodicOrbit& reference,
                       std::vector<int> free_parameters, int subharmonic = 1);

  int num_unknowns() const override;
  int num_equations() const override;
  void residual(const Vec& u, Vec& r) const override;
  void jacobian(const Vec& u, Mat& J) const override;
  bool is_sparse() const override { return true; }
  LinearSolverKind sparse_solver() const override { return LinearSolverKind::Umfpack; }
  void sparse_jacobian(const Vec& u, SpMat& J) const override;
  void accept(const Vec& u) override;  // the new phase reference
  const Vec* metric() const override { return &metric_; }
  /// max |u'| over the representation points (= max |T f| on a solution).
  double residual_scale(const Vec& u) const override;

  bool autonomous() const { return autonomous_; }
  const CollocationMesh& mesh() const { return reference_.mesh; }
  const std::vector<int>& free_parameters() const { return free_; }
  int state_unknowns() const { return n_ * reference_.mesh.points(); }

  Vec pack(const PeriodicOrbit& orbit) const;
  PeriodicOrbit unpack(const Vec& u) const;
  double period(const Vec& u) const;
  Vec parameters(const Vec& u) const;

  /// The condensed linearisation A_j du_j + B_j du_{j+1} = 0 (interior points eliminated by
  /// orthogonal transformations) for every interval: the input of the Floquet pencil.
  void condensed_blocks(const Vec& u, std::vector<Mat>& A, std::vector<Mat>& B) const;

 private:
  // Collocation residuals and derivative blocks of interval j at the unknowns u
  // (collocation_segment.hpp, with the forced period's dependence on the parameters).
  using IntervalTerms = CollocationIntervalTerms;
  IntervalTerms interval(const Mat& U, double T, const Vec& p, int j, bool derivatives) const;
  double forcing_period(const Vec& p) const;

  const VectorField& field_;
  PeriodicOrbit reference_;
  Mat reference_slope_;  // u_ref' at the Gauss points, n x (NTST NCOL)
  std::vector<int> free_;
  int subharmonic_;
  int n_;
  bool autonomous_;
  Vec metric_;
};

}  // namespace cont
