#include "cont/integrate/integrator.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "cont/core/errors.hpp"
#include "cvodes_session.hpp"

namespace cont {
namespace {

constexpr const char* kIntegratorSource = "integrate";

std::string str(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

void validate_run(const VectorField& field, double t0, const Vec& x0, double t_end,
                  const IntegrationRequest& request, int num_parameters) {
  const int n = field.dim();
  if (x0.size() != n)
    throw InputError(kIntegratorSource, "x0",
                     "has " + std::to_string(x0.size()) + " components, the model '" +
                         field.name() + "' has " + std::to_string(n) + " states");
  if (!x0.allFinite()) throw InputError(kIntegratorSource, "x0", "is not finite");
  if (!std::isfinite(t0)) throw InputError(kIntegratorSource, "t0", "is not finite");
  if (!std::isfinite(t_end)) throw InputError(kIntegratorSource, "t_end", "is not finite");
  const double dir = t_end >= t0 ? 1.0 : -1.0;
  double previous = t0;
  for (double t : request.output_times) {
    if (!std::isfinite(t))
      throw InputError(kIntegratorSource, "output_times", "contains a non-finite time");
    if (dir * (t - t0) < 0.0 || dir * (t - t_end) > 0.0)
      throw InputError(kIntegratorSource, "output_times",
                       "time " + str(t) + " is outside [" + str(t0) + ", " + str(t_end) + "]");
    if (dir * (t - previous) < 0.0)
      throw InputError(kIntegratorSource, "output_times",
                       "times must follow the direction of integration (" + str(t) + " after " +
                           str(previous) + ")");
    previous = t;
  }
  for (const EventSpec& e : request.events)
    if (!e.g)
      throw InputError(kIntegratorSource, "events", "event '" + e.name + "' has no function");
  for (int j : request.sensitivities.parameters)
    if (j < 0 || j >= num_parameters)
      throw InputError(kIntegratorSource, "sensitivities.parameters",
                       "index " + std::to_string(j) + " is not a parameter of '" + field.name() +
                           "' (it has " + std::to_string(num_parameters) + ")");
}

}  // namespace

Integrator::Integrator(const VectorField& field, Vec p, IntegratorSettings settings)
    : field_(field), p_(std::move(p)), settings_(std::move(settings)) {
  if (p_.size() != field_.parameters().size())
    throw InputError(kIntegratorSource, "p",
                     "has " + std::to_string(p_.size()) + " entries, the model '" + field_.name() +
                         "' has " + std::to_string(field_.parameters().size()) + " parameters");
  if (!p_.allFinite()) throw InputError(kIntegratorSource, "p", "is not finite");
  settings_.validate(field_.dim());
}

Trajectory Integrator::run(double t0, const Vec& x0, double t_end,
                           const IntegrationRequest& request) const {
  validate_run(field_, t0, x0, t_end, request, static_cast<int>(p_.size()));
  const int n = field_.dim();
  const double dir = t_end >= t0 ? 1.0 : -1.0;
  const auto& times = request.output_times;
  const bool with_sens = request.sensitivities.any();
  const int state_cols = request.sensitivities.initial_state ? n : 0;
  const int param_cols = static_cast<int>(request.sensitivities.parameters.size());

  Trajectory result;
  TrajectoryPoint start{t0, x0, {}, {}};
  if (with_sens) {
    start.dx_dx0 = Mat::Identity(n, state_cols);
    start.dx_dp = Mat::Zero(n, param_cols);
  }
  std::size_t next_output = 0;
  while (next_output < times.size() && times[next_output] == t0) {
    result.outputs.push_back(start);
    ++next_output;
  }
  if (request.record_steps) result.steps.push_back(start);
  if (request.dense_output) result.dense.emplace(n);
  if (t_end == t0) {
    result.final_point = start;
    return result;
  }

  std::optional<integrate_detail::CvodesSession> cvodes;
  TrajectoryPoint last_reached = start;  // the final point of a failed run's partial trajectory
  try {
    cvodes.emplace(field_, p_, settings_, t0, x0, t_end, request.events, request.sensitivities);
    integrate_detail::CvodesSession& session = *cvodes;

    auto point_at = [&](double t) {
      TrajectoryPoint point{t, session.interpolate(t, 0), {}, {}};
      session.sensitivities(t, point.dx_dx0, point.dx_dp);
      return point;
    };
    // The current internal step covers [t_step_begin, t_n]; CVodeGetDky is valid there until the
    // next step is taken, so outputs and the dense-output piece are taken before advancing again.
    double t_step_begin = t0;
    auto add_dense_piece = [&](double t_to) {
      if (!request.dense_output) return;
      const double tn = session.current_time(), h = session.last_step();
      const int q = session.last_order();
      DenseOutput::Piece piece{t_step_begin, t_to, tn, h, Mat(n, q + 1)};
      double scale = 1.0;  // h^j / j!
      for (int j = 0; j <= q; ++j) {
        if (j > 0) scale *= h / j;
        piece.z.col(j) = scale * session.interpolate(tn, j);
      }
      result.dense->append(std::move(piece));
    };

    double t = t0;
    Vec x = x0;
    for (;;) {
      // A call advances by a new internal step unless the last return was a root inside the
      // current step (then it returns the rest of that step first).
      const bool new_step = session.current_time() == t;
      if (new_step && session.steps() >= settings_.step_budget)
        throw NumericalError(
            session.algorithm(),
            "step budget of " + std::to_string(settings_.step_budget) +
                " internal steps exhausted; " + session.describe_progress() +
                " (raise the step budget; with Adams the problem may be stiff, try BDF; or the "
                "solution blows up)");
      const int flag = session.advance(t, x);

      while (next_output < times.size() && dir * (times[next_output] - t) <= 0.0) {
        result.outputs.push_back(point_at(times[next_output]));
        ++next_output;
      }

      if (flag == CV_ROOT_RETURN) {
        const std::vector<int> found = session.roots_found();
        bool stop = false;
        for (std::size_t i = 0; i < found.size(); ++i) {
          if (found[i] == 0) continue;
          const EventSpec& spec = request.events[i];
          IntegrationEvent event;
          event.index = static_cast<int>(i);
          event.name = spec.name;
          event.t = t;
          event.x = x;
          session.sensitivities(t, event.dx_dx0, event.dx_dp);
          event.crossing = found[i] > 0 ? EventDirection::Rising : EventDirection::Falling;
          event.terminal = spec.terminal;
          result.events.push_back(std::move(event));
          if (spec.terminal && !stop) {
            stop = true;
            result.terminal_event = static_cast<int>(result.events.size()) - 1;
          }
        }
        if (stop) {
          add_dense_piece(t);
          const IntegrationEvent& hit =
              result.events[static_cast<std::size_t>(*result.terminal_event)];
          result.final_point = TrajectoryPoint{t, x, hit.dx_dx0, hit.dx_dp};
          if (request.record_steps) result.steps.push_back(result.final_point);
          break;
        }
        // A root inside the step: the next call returns the rest of it. A root exactly at the
        // step end t_n is all CVODES returns of that step: close the step here.
        if (t != session.current_time()) continue;
      }

      // A step end (or a root at one), or t_end itself (CV_TSTOP_RETURN). A step that ends within
      // CVODES' time round-off of t_end is the last one: report it at t_end exactly.
      const double h = session.last_step();
      const double roundoff =
          100.0 * std::numeric_limits<double>::epsilon() * (std::abs(t_end) + std::abs(h));
      const bool at_end = flag == CV_TSTOP_RETURN || std::abs(t - t_end) <= roundoff;
      // CVODES only warns when the step no longer changes t, and would spend the rest of the
      // budget on steps that go nowhere: that is a failure (blow-up, or a non-smooth field).
      if (!at_end && t + h == t) {
        std::ostringstream os;
        os.precision(4);
        os << "the step size " << h << " fell below the resolution of t; "
           << session.describe_progress()
           << " (the solution blows up, or the field is not smooth there)";
        throw NumericalError(session.algorithm(), os.str());
      }
      if (at_end) t = t_end;
      add_dense_piece(t);
      TrajectoryPoint point = point_at(t);
      last_reached = point;
      if (request.record_steps) result.steps.push_back(point);
      t_step_begin = t;
      if (at_end) {
        while (next_output < times.size()) {  // times equal to t_end within round-off
          result.outputs.push_back(point);
          ++next_output;
        }
        result.final_point = std::move(point);
        break;
      }
    }
    result.statistics = session.statistics();
  } catch (const NumericalError& e) {
    result.final_point = std::move(last_reached);
    if (cvodes) result.statistics = cvodes->statistics();
    throw IntegrationError(e, std::move(result));
  }
  return result;
}

FlowDerivatives Integrator::flow(double t0, const Vec& x0, double T,
                                 const std::vector<int>& parameters) const {
  if (!std::isfinite(T)) throw InputError(kIntegratorSource, "T", "is not finite");
  IntegrationRequest request;
  request.sensitivities.initial_state = true;
  request.sensitivities.parameters = parameters;
  Trajectory run_result = run(t0, x0, t0 + T, request);
  FlowDerivatives out;
  out.x = std::move(run_result.final_point.x);
  out.dx_dx0 = std::move(run_result.final_point.dx_dx0);
  out.dx_dp = std::move(run_result.final_point.dx_dp);
  field_.rhs(t0 + T, out.x, p_, out.f);
  out.statistics = run_result.statistics;
  return out;
}

Trajectory integrate(const VectorField& field, const Vec& p, double t0, const Vec& x0, double t_end,
                     const IntegratorSettings& settings, const IntegrationRequest& request) {
  return Integrator(field, p, settings).run(t0, x0, t_end, request);
}

}  // namespace cont
