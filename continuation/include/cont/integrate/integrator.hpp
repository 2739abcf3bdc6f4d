#pragma once
// Time integration of a VectorField at a fixed parameter vector: the one place in capsize that
// talks to SUNDIALS CVODES (every handle is owned RAII inside the implementation).
//
//   cont::Integrator integrator(field, p, settings);
//   cont::IntegrationRequest request;
//   request.output_times = {0.5, 1.0};
//   request.events = {{"x0 = 0", [](double, const cont::Vec& x) { return x[0]; }}};
//   request.sensitivities.initial_state = true;
//   cont::Trajectory run = integrator.run(t0, x0, t_end, request);
//   run.final_point.x, run.final_point.dx_dx0, run.events, run.dense ...
//
// Conventions
// - t_end < t0 integrates backward in time (stable manifolds); output times, events and dense
//   output then run in decreasing t.
// - Periodic coordinates (VectorField::periodic_coordinates()) are not wrapped: x(t) is the
//   continuous lift, so a rotation shows as x_i advancing by one period per revolution. Callers
//   reduce modulo the period where they compare states (periodic boundary conditions, events).
// - Sensitivities are the forward variational equations, integrated with the state by CVODES:
//     S' = f_x(t, x; p) S + [0 | f_p(t, x; p)_selected],  S(t0) = [I | 0],
//   with the field's exact Jacobians, so dx_dx0 = dx(t)/dx(t0) (the monodromy matrix when t - t0
//   is the period) and dx_dp = dx(t)/dp_j for the selected parameters.
// - Errors: InputError for bad arguments (sizes, non-finite numbers, output times outside the
//   interval or out of order); IntegrationError, a NumericalError("CVODES BDF" or "CVODES Adams",
//   what was tried), when the step budget is exhausted or CVODES fails (with t reached, steps,
//   last step, tolerances); it carries the part of the trajectory computed before the failure.
//   An exception thrown by the field or by an event function propagates unchanged (a
//   NumericalError among them arrives as an IntegrationError with the same message).
// - Re-entrant and deterministic: each run owns its CVODES session; the Integrator is const.

#include <memory>
#include <optional>
#include <vector>

#include "cont/core/errors.hpp"
#include "cont/core/vector_field.hpp"
#include "cont/integrate/dense_output.hpp"
#include "cont/integrate/events.hpp"
#include "cont/integrate/settings.hpp"

namespace cont {

/// Which sensitivities to integrate along with the state.
struct SensitivityRequest {
  bool initial_state = false;   // dx(t)/dx(t0): n columns
  std::vector<int> parameters;  // dx(t)/dp_j for these indices into p
  bool any() const { return initial_state || !parameters.empty(); }
};

/// What a run should deliver besides the final state.
struct IntegrationRequest {
  /// Times at which to report the solution (interpolated, as accurate as the steps), in the
  /// direction of integration, within [t0, t_end]. Times after a terminal event are not reached.
  std::vector<double> output_times;
  bool record_steps = false;  // report the solution at t0 and at the end of every internal step
  bool dense_output = false;  // keep a DenseOutput of the whole run
  std::vector<EventSpec> events;
  SensitivityRequest sensitivities;
};

/// The solution at one time. dx_dx0 (n x n) and dx_dp (n x k) are empty unless requested.
struct TrajectoryPoint {
  double t = 0.0;
  Vec x;
  Mat dx_dx0;
  Mat dx_dp;
};

/// CVODES' counters for a run.
struct IntegratorStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long linear_solver_setups = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long event_function_evaluations = 0;   // evaluations of the vector of all g's
  long sensitivity_rhs_evaluations = 0;  // calls of the sensitivity right-hand side
  double first_step = 0.0;               // signed step sizes
  double last_step = 0.0;
  int last_order = 0;
  bool sparse_jacobian = false;  // the Newton matrix was sparse (KLU)
};

struct Trajectory {
  TrajectoryPoint final_point;           // at t_end, or at the terminal event
  std::vector<TrajectoryPoint> outputs;  // at the requested output times that were reached
  std::vector<TrajectoryPoint> steps;    // if record_steps: t0, then every internal step
  std::vector<IntegrationEvent> events;  // every event, in order of occurrence
  std::optional<int> terminal_event;     // index into `events` of the event that stopped the run
  std::optional<DenseOutput> dense;      // if dense_output
  IntegratorStatistics statistics;

  bool stopped_by_event() const { return terminal_event.has_value(); }
};

/// A run that failed (step budget, CVODES error): what() says what was tried, partial() holds
/// what was computed before: outputs, steps and events up to the failure, dense output of the
/// completed steps, and final_point = the last internal step reached.
class IntegrationError : public NumericalError {
 public:
  IntegrationError(const NumericalError& cause, Trajectory partial)
      : NumericalError(cause.algorithm(), cause.tried()),
        partial_(std::make_shared<const Trajectory>(std::move(partial))) {}
  const Trajectory& partial() const { return *partial_; }

 private:
  std::shared_ptr<const Trajectory> partial_;  // shared: exceptions are copied
};

/// The time-T flow map and its derivatives, what shooting methods need:
///   x = phi_T(x0), dx_dx0 = d phi_T / d x0 (monodromy matrix if T is the period),
///   dx_dp = d phi_T / d p (selected parameters), f = f(t0 + T, x; p) = d phi_T / dT.
struct FlowDerivatives {
  Vec x;
  Mat dx_dx0;
  Mat dx_dp;
  Vec f;
  IntegratorStatistics statistics;
};

class Integrator {
 public:
  /// The field must outlive the Integrator. p must have field.parameters().size() entries.
  Integrator(const VectorField& field, Vec p, IntegratorSettings settings = {});

  const VectorField& field() const { return field_; }
  const Vec& parameters() const { return p_; }
  const IntegratorSettings& settings() const { return settings_; }

  /// Integrates from (t0, x0) to t_end (or to the first terminal event).
  Trajectory run(double t0, const Vec& x0, double t_end,
                 const IntegrationRequest& request = {}) const;

  /// Integrates over [t0, t0 + T] with sensitivities to x0 and to p[parameters].
  FlowDerivatives flow(double t0, const Vec& x0, double T,
                       const std::vector<int>& parameters = {}) const;

 private:
  const VectorField& field_;
  Vec p_;
  IntegratorSettings settings_;
};

/// One-shot convenience: Integrator(field, p, settings).run(t0, x0, t_end, request).
Trajectory integrate(const VectorField& field, const Vec& p, double t0, const Vec& x0, double t_end,
                     const IntegratorSettings& settings = {},
                     const IntegrationRequest& request = {});

}  // namespace cont
