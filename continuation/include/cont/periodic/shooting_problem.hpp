#pragma once
// Periodic orbits by multiple shooting: the second, independent method beside collocation
// (Keller 1968; Deuflhard 1974; Ascher, Mattheij & Russell 1995, ch. 4).
//
// The period interval tau in [0, 1] (t = T tau) is cut at nodes 0 = tau_0 < ... < tau_K = 1.
// Unknowns: the states x_k at the K segment starts, the period T for autonomous systems (for
// periodically forced ones T = m * forcing period, m the subharmonic order, so T follows the
// parameters), then the free parameters. With phi_k(x) the flow of x' = f(t, x; p) from
// t = T tau_k over T (tau_{k+1} - tau_k), the equations are
//
//   phi_k(x_k) - x_{k+1} = 0,          k = 0 .. K-2      (segment matching)
//   phi_{K-1}(x_{K-1}) - x_0 = shift                      (periodicity, or a rotation)
//   <x_0 - x_ref, f(0, x_ref; p)> / |f| = 0               (Poincare phase condition; autonomous)
//
// The Jacobian is exact: the segment monodromies M_k = d phi_k / d x_k and d phi_k / d p come
// from the forward variational equations integrated by CVODES (Integrator::flow), and
//   d phi_k / d T = tau_{k+1} f(t_{k+1}, phi_k) - tau_k M_k f(t_k, x_k)
// (end time and start time both move with T; for autonomous fields this is
// (tau_{k+1} - tau_k) f(phi_k)). For forced systems dT/dp (an explicit formula in every model,
// VectorField::forcing_period) is taken by central differences, as in PeriodicOrbitProblem. The
// Jacobian is block cyclic (M_k and -I on each block row, plus the T, parameter and phase
// borders) and is assembled sparse.
//
// The Floquet multipliers are those of the product M_{K-1} ... M_0 (shooting_floquet.hpp), which
// is never formed: each factor spans only T / K, so strongly unstable orbits stay representable.
//
// Accuracy: the residual is computed by an adaptive integrator, so it is a smooth function of
// the unknowns only up to the integration error; Newton's tolerances must sit above it (about
// 10 rtol; ShootingSettings::integrator defaults to rtol = 1e-11, atol = 1e-12 for Newton's
// default 1e-10), and the orbit converges with the integrator tolerance, not with a mesh. BDF
// (the default) suits stiff models; for non-stiff ones Adams needs far fewer steps at these
// tolerances.
//
// Rotations: the states are the continuous lift (the integrator does not wrap periodic
// coordinates); only the closing condition carries the shift.
//
// Thread safety: the problem caches the segment flows of the last point at which sensitivities
// were computed (the Jacobian, the tangent and the multipliers of one continuation point share
// them) behind a mutex, so its const member functions may be called concurrently; accept() may
// not.

#include <memory>
#include <mutex>
#include <vector>

#include "cont/core/vector_field.hpp"
#include "cont/core/zero_problem.hpp"
#include "cont/integrate/settings.hpp"
#include "cont/periodic/periodic_orbit.hpp"

namespace cont {

/// How the multipliers are computed from the segment monodromies.
enum class ShootingFloquetMethod {
  PeriodicSchur,        // orthogonal iteration over the factors M_k (periodic_schur_multipliers)
  MonodromyEigenvalues  // eig(M_{K-1} ... M_0): the formed product, a cheap cross-check that
                        // loses the small multipliers once max|mu| / min|mu| nears 1/eps
};

/// Integration tolerances of shooting: tight, since they bound the orbit's accuracy.
IntegratorSettings default_shooting_integrator();

struct ShootingSettings {
  int segments = 10;  // K
  /// Segment boundaries 0 = tau_0 < ... < tau_K = 1 (K + 1 entries); empty: uniform in time.
  Vec nodes;
  IntegratorSettings integrator = default_shooting_integrator();
  ShootingFloquetMethod floquet = ShootingFloquetMethod::PeriodicSchur;
};

/// The flow over one segment with its derivatives, at the unknowns where it was computed.
struct SegmentFlow {
  Vec end;        // phi_k(x_k)
  Mat monodromy;  // M_k = d phi_k / d x_k
  Mat dp;         // d phi_k / d p_free (n x nfree); forced systems: with T's dependence on p
  Vec dT;         // d phi_k / d T at fixed p
};

class MultipleShootingProblem final : public ZeroProblem {
 public:
  /// `reference` supplies the initial states (sampled at the nodes), the shift, the parameters
  /// (free ones are unknowns), the phase reference x_ref = reference(0), and the collocation mesh
  /// onto which unpack() samples orbits. `subharmonic`: period in forcing periods (forced only).
  /// Throws InputError for inconsistent settings (segments, nodes, free parameters, dimension).
  MultipleShootingProblem(const VectorField& field, const PeriodicOrbit& reference,
                          std::vector<int> free_parameters, int subharmonic = 1,
                          ShootingSettings settings = {});

  int num_unknowns() const override;
  int num_equations() const override;
  /// Non-finite entries when an integration fails (Newton then backtracks or gives up).
  void residual(const Vec& u, Vec& r) const override;
  void jacobian(const Vec& u, Mat& J) const override;
  bool is_sparse() const override { return true; }
  void sparse_jacobian(const Vec& u, SpMat& J) const override;
  /// The new phase reference: x_ref = x_0 of u.
  void accept(const Vec& u) override;
  /// Arclength weights: each segment start weighted by its length in tau (an L2 quadrature of
  /// the orbit, as for collocation), the period by 0.01, the parameters by 1.
  const Vec* metric() const override { return &metric_; }
  /// max_k |x_k|_inf: the integration error, and so the residual's noise, is relative to it.
  double residual_scale(const Vec& u) const override;

  bool autonomous() const { return autonomous_; }
  int segments() const { return static_cast<int>(nodes_.size()) - 1; }
  const Vec& nodes() const { return nodes_; }
  const std::vector<int>& free_parameters() const { return free_; }
  int subharmonic() const { return subharmonic_; }
  const ShootingSettings& settings() const { return settings_; }
  int state_unknowns() const { return n_ * segments(); }

  /// Unknowns from an orbit (its values at the nodes, period, free parameters).
  Vec pack(const PeriodicOrbit& orbit) const;
  /// The orbit at u sampled on the reference's collocation mesh: each representation point
  /// from the integrator's interpolant on its segment (so users get one orbit type). No
  /// multipliers.
  PeriodicOrbit unpack(const Vec& u) const;
  double period(const Vec& u) const;
  Vec parameters(const Vec& u) const;
  /// n x K: the segment starts x_k.
  Mat segment_starts(const Vec& u) const;
  /// The segment flows with sensitivities at u (cached for the last u).
  std::vector<SegmentFlow> segment_flows(const Vec& u) const;

 private:
  double forcing_period(const Vec& p) const;
  Vec dT_dp(const Vec& p) const;
  // Computes (without sensitivities) the segment ends; false if an integration failed.
  bool segment_ends(const Vec& u, Mat& ends) const;
  std::vector<SegmentFlow> compute_flows(const Vec& u) const;

  const VectorField& field_;
  PeriodicOrbit reference_;
  std::vector<int> free_;
  int subharmonic_;
  ShootingSettings settings_;
  int n_;
  bool autonomous_;
  Vec nodes_;
  Vec x_ref_, f_ref_;
  Vec metric_;

  struct Cache {
    std::mutex mutex;
    Vec u;
    std::vector<SegmentFlow> flows;
  };
  std::unique_ptr<Cache> cache_ = std::make_unique<Cache>();
};

}  // namespace cont
