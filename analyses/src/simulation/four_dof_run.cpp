#include "analyses/simulation/four_dof_run.hpp"

#include <algorithm>
#include <cmath>

#include "cont/core/errors.hpp"

namespace analyses {

std::string to_string(FourDofOutcome outcome) {
  switch (outcome) {
    case FourDofOutcome::Periodic:
      return "periodic";
    case FourDofOutcome::SurfRiding:
      return "surf-riding";
    case FourDofOutcome::Broaching:
      return "broaching";
    case FourDofOutcome::Capsize:
      return "capsize";
    case FourDofOutcome::Undetermined:
      break;
  }
  return "undetermined";
}

FourDofRun simulate_four_dof(const ship::FourDof& model, const cont::Vec& p, const cont::Vec& x0,
                             const FourDofRunSettings& settings) {
  return simulate_four_dof(model, model, p, x0, settings);
}

FourDofRun simulate_four_dof(const cont::VectorField& field, const ship::FourDof& model,
                             const cont::Vec& p, const cont::Vec& x0,
                             const FourDofRunSettings& settings) {
  using ship::FourDof;
  if (field.dim() < 8 || x0.size() != field.dim())
    throw cont::InputError("simulate_four_dof", "field",
                           "needs FourDof's 8 states first and an initial state of its dimension");
  if (model.frozen_rudder() || model.options().rudder_limit != ship::RudderLimit::Clamp)
    throw cont::InputError("simulate_four_dof", "model",
                           "needs the autopilot variant with the exact rudder clamp");
  if (!(settings.capsize_roll > 0.0))
    throw cont::InputError("--phi-max-deg", std::to_string(settings.capsize_roll), "must be > 0");
  if (!(settings.broaching_heading > 0.0))
    throw cont::InputError("--broaching-deg", std::to_string(settings.broaching_heading),
                           "must be > 0");
  const std::vector<double> grid = output_grid(0.0, settings.t_end, settings.dt);
  const double course = p[FourDof::kCourse];
  const double dmax = model.max_rudder_angle();

  // The PID autopilot's integral is the last state of FourDof and of the models that extend it.
  const int integral = model.pid() ? field.dim() - 1 : -1;
  const auto command = [&model, course, integral](const cont::Vec& x) {
    return model.rudder_command(x[FourDof::kHeading], x[FourDof::kYawRate], course,
                                integral < 0 ? 0.0 : x[integral]);
  };
  cont::IntegrationRequest request;
  request.events = {
      {"rudder command = +limit", [&](double, const cont::Vec& x) { return command(x) - dmax; },
       cont::EventDirection::Both, true},
      {"rudder command = -limit", [&](double, const cont::Vec& x) { return command(x) + dmax; },
       cont::EventDirection::Both, true},
      {"capsize",
       [&](double, const cont::Vec& x) {
         return std::abs(x[FourDof::kRoll]) - settings.capsize_roll;
       },
       cont::EventDirection::Rising, true}};

  FourDofRun out;
  TimeSeries& series = out.series;
  series.state_names = field.state_names();
  series.t.push_back(0.0);
  series.x.push_back(x0);
  const cont::Integrator integrator(field, p, settings.integrator);
  double t = 0.0;
  cont::Vec x = x0;
  std::size_t next = 1;  // next output time in grid
  const auto add = [&series](const cont::IntegratorStatistics& s) {
    cont::IntegratorStatistics& a = series.statistics;
    a.steps += s.steps;
    a.rhs_evaluations += s.rhs_evaluations;
    a.jacobian_evaluations += s.jacobian_evaluations;
    a.error_test_failures += s.error_test_failures;
    a.last_step = s.last_step;
    a.last_order = s.last_order;
  };
  while (next < grid.size()) {
    request.output_times.assign(grid.begin() + static_cast<std::ptrdiff_t>(next), grid.end());
    cont::Trajectory run;
    try {
      run = integrator.run(t, x, settings.t_end, request);
    } catch (const cont::IntegrationError& e) {
      run = e.partial();
      series.failure = e.what();
    }
    add(run.statistics);
    for (const auto& point : run.outputs) {
      series.t.push_back(point.t);
      series.x.push_back(point.x);
      ++next;
    }
    if (!series.failure.empty()) break;
    if (!run.stopped_by_event()) break;  // reached t_end
    const cont::IntegrationEvent& event = run.events[static_cast<std::size_t>(*run.terminal_event)];
    if (event.index == 2) {  // capsize
      out.capsize_time = event.t;
      if (series.t.back() < event.t) {
        series.t.push_back(event.t);
        series.x.push_back(event.x);
      }
      break;
    }
    if (++out.rudder_switches > settings.max_restarts) {
      series.failure = "more than " + std::to_string(settings.max_restarts) +
                       " rudder-clamp switches (chattering at the rudder limit?)";
      break;
    }
    t = event.t;
    x = event.x;
  }

  // With the yaw fixed the heading is held by the restraint: no broaching (header).
  for (std::size_t i = 0; i < (model.yaw_fixed() ? 0 : series.size()); ++i) {
    const cont::Vec& xi = series.x[i];
    if (std::abs(xi[FourDof::kHeading] - course) > settings.broaching_heading &&
        std::abs(command(xi)) >= dmax) {
      out.broaching_time = series.t[i];
      break;
    }
  }
  // Position on the wave over the last quarter of what was computed.
  const double t_last = series.t.back();
  double lo = 1e300, hi = -1e300, first = 0.0;
  bool started = false;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (series.t[i] < 0.75 * t_last) continue;
    const double xi = series.x[i][FourDof::kPosition];
    if (!started) first = xi, started = true;
    lo = std::min(lo, xi);
    hi = std::max(hi, xi);
  }
  out.last_quarter_advance = series.x.back()[FourDof::kPosition] - first;
  out.last_quarter_span = hi - lo;
  if (out.capsize_time)
    out.outcome = FourDofOutcome::Capsize;
  else if (out.broaching_time)
    out.outcome = FourDofOutcome::Broaching;
  else if (t_last >= 0.5 * settings.t_end && out.last_quarter_span < 0.25)
    out.outcome = FourDofOutcome::SurfRiding;
  else if (std::abs(out.last_quarter_advance) >= 1.0)
    out.outcome = FourDofOutcome::Periodic;
  return out;
}

}  // namespace analyses
