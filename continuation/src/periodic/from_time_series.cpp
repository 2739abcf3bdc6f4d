#include "cont/periodic/from_time_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "cont/core/errors.hpp"
#include "cont/integrate/integrator.hpp"
#include "cont/periodic/orbit_continuation.hpp"

namespace cont {

namespace {

constexpr const char* kFromTimeSeries = "periodic orbit from simulation";

// The time series seen on the section: crossing points and times.
struct Crossings {
  std::vector<Vec> points;
  std::vector<double> times;
  std::vector<double> residuals;  // per crossing: min over j of the relative return distance
};

class ReturnDetector {
 public:
  ReturnDetector(const VectorField& field, const TimeSeriesStartSettings& settings)
      : settings_(settings), periodic_(field.periodic_coordinates()) {}

  /// d = a - b with periodic coordinates reduced to the nearest multiple of their period.
  Vec reduced_difference(const Vec& a, const Vec& b) const {
    Vec d = a - b;
    for (const PeriodicCoordinate& c : periodic_)
      d[c.index] -= c.period * std::round(d[c.index] / c.period);
    return d;
  }

  double scale(const Vec& x) const {
    Vec y = x.cwiseAbs();
    for (const PeriodicCoordinate& c : periodic_) y[c.index] = std::min(y[c.index], c.period);
    return 1.0 + y.maxCoeff();
  }

  /// After appending crossing k: the smallest j with a return within tolerance, if any.
  std::optional<int> add(Crossings& c) const {
    const int k = static_cast<int>(c.points.size()) - 1;
    double best = std::numeric_limits<double>::infinity();
    std::optional<int> found;
    for (int j = 1; j <= std::min(settings_.max_multiplicity, k); ++j) {
      const Vec& now = c.points[static_cast<std::size_t>(k)];
      const double r = reduced_difference(now, c.points[static_cast<std::size_t>(k - j)])
                           .lpNorm<Eigen::Infinity>() /
                       scale(now);
      best = std::min(best, r);
      if (!found && r <= settings_.return_tolerance) found = j;
    }
    c.residuals.push_back(best);
    return found;
  }

 private:
  const TimeSeriesStartSettings& settings_;
  std::vector<PeriodicCoordinate> periodic_;
};

std::string history(const Crossings& c) {
  std::ostringstream s;
  s.precision(2);
  const std::size_t n = c.residuals.size();
  const std::size_t first = n > 6 ? n - 6 : 0;
  for (std::size_t i = first; i < n; ++i)
    if (std::isfinite(c.residuals[i]))
      s << (i > first ? ", " : "") << std::scientific << c.residuals[i];
  return s.str();
}

}  // namespace

PeriodicOrbit periodic_orbit_from_simulation(const VectorField& field, const Vec& p, const Vec& x0,
                                             const TimeSeriesStartSettings& settings,
                                             TimeSeriesStartReport* report) {
  const char* source = "periodic_orbit_from_simulation";
  if (!(settings.transient >= 0.0) || !std::isfinite(settings.transient))
    throw InputError(source, "transient", "must be finite and >= 0");
  if (!(settings.observation_time > 0.0) || !std::isfinite(settings.observation_time))
    throw InputError(source, "observation_time", "must be finite and > 0");
  if (settings.max_crossings < 2) throw InputError(source, "max_crossings", "must be >= 2");
  if (settings.max_multiplicity < 1) throw InputError(source, "max_multiplicity", "must be >= 1");
  if (!(settings.return_tolerance > 0.0))
    throw InputError(source, "return_tolerance", "must be > 0");

  const Integrator integrator(field, p, settings.integrator);  // validates p and the settings
  const int n = field.dim();
  if (x0.size() != n) throw InputError(source, "x0", "has the wrong dimension");
  const std::optional<double> forcing = field.forcing_period(p);
  TimeSeriesStartReport seen;

  // 1. Transient, ending on a multiple of the forcing period for forced systems (so that the
  //    orbit starts at forcing phase 0, as collocation expects).
  double t_s = settings.transient;
  if (forcing) t_s = std::ceil(settings.transient / *forcing - 1e-12) * *forcing;
  seen.transient = t_s;
  Vec x_mid = x0, x_s = x0;
  try {
    if (t_s > 0.0) {
      IntegrationRequest request;
      request.output_times = {0.5 * t_s};
      const Trajectory tr =
          Integrator(field, p, settings.transient_integrator).run(0.0, x0, t_s, request);
      x_mid = tr.outputs.front().x;
      x_s = tr.final_point.x;
    }
  } catch (const NumericalError& e) {
    throw NumericalError(kFromTimeSeries, "the transient from x0 failed: " + std::string(e.what()));
  }

  // 2. The section.
  std::optional<PeriodicCoordinate> rotating;
  if (!forcing)
    for (const PeriodicCoordinate& c : field.periodic_coordinates()) {
      const double advance = std::abs(x_s[c.index] - x_mid[c.index]) / c.period;
      if (advance > 2.0 &&
          (!rotating ||
           advance > std::abs(x_s[rotating->index] - x_mid[rotating->index]) / rotating->period))
        rotating = c;
    }
  const Vec f_s = field(t_s, x_s, p);
  EventSpec section;
  if (forcing) {
    seen.section = "stroboscopic";
  } else if (rotating) {
    seen.section =
        "periodic coordinate " + field.state_names()[static_cast<std::size_t>(rotating->index)];
    const int i = rotating->index;
    const double c = x_s[i], P = rotating->period;
    section = {"level", [i, c, P](double, const Vec& x) { return std::sin(kPi * (x[i] - c) / P); },
               EventDirection::Both, false};
  } else {
    seen.section = "hyperplane";
    const double speed = f_s.norm();
    if (!(speed > 1e-10 * (1.0 + x_s.norm())))
      throw NumericalError(kFromTimeSeries, "after the transient of " + format_number(t_s) +
                                                " the trajectory rests on an equilibrium (|f| = " +
                                                format_number(speed) +
                                                "): no periodic attractor from this x0");
    const Vec normal = f_s / speed;
    section = {"section", [x_s, normal](double, const Vec& x) { return (x - x_s).dot(normal); },
               EventDirection::Rising, false};
  }

  // 3. Crossings, in chunks of the observation window, until a return is found.
  const ReturnDetector detector(field, settings);
  Crossings crossings;
  crossings.points.push_back(x_s);  // the section passes through x(t_s) in every case
  crossings.times.push_back(t_s);
  crossings.residuals.push_back(std::numeric_limits<double>::infinity());
  std::optional<int> multiplicity;
  const double t_stop = t_s + settings.observation_time;
  double t = t_s;
  Vec x = x_s;
  try {
    while (!multiplicity && t < t_stop &&
           static_cast<int>(crossings.points.size()) <= settings.max_crossings) {
      IntegrationRequest request;
      double t_end;
      if (forcing) {
        const int periods = 10;
        t_end = t + periods * *forcing;
        for (int k = 1; k <= periods; ++k) request.output_times.push_back(t + k * *forcing);
        request.output_times.back() = t_end;
      } else {
        t_end = std::min(t_stop, t + settings.observation_time / 25.0);
        request.events = {section};
      }
      const Trajectory run = integrator.run(t, x, t_end, request);
      std::vector<std::pair<double, Vec>> seen_now;
      if (forcing)
        for (const TrajectoryPoint& q : run.outputs) seen_now.emplace_back(q.t, q.x);
      else
        for (const IntegrationEvent& e : run.events) seen_now.emplace_back(e.t, e.x);
      for (auto& [tc, xc] : seen_now) {
        crossings.points.push_back(xc);
        crossings.times.push_back(tc);
        multiplicity = detector.add(crossings);
        if (multiplicity || static_cast<int>(crossings.points.size()) > settings.max_crossings)
          break;
      }
      t = run.final_point.t;
      x = run.final_point.x;
    }
  } catch (const NumericalError& e) {
    throw NumericalError(kFromTimeSeries, "after the transient of " + format_number(t_s) + ", " +
                                              std::to_string(crossings.points.size() - 1) +
                                              " crossings of the " + seen.section +
                                              " section, the integration failed: " + e.what());
  }
  seen.crossings = static_cast<int>(crossings.points.size()) - 1;
  seen.return_residuals = crossings.residuals;
  if (!multiplicity) {
    throw NumericalError(
        kFromTimeSeries,
        "no periodic attractor found: transient " + format_number(t_s) + ", then " +
            std::to_string(seen.crossings) + " crossings of the " + seen.section +
            " section over t = " + format_number(t_s) + " .. " + format_number(t) +
            "; last return-map residuals (" + "smallest over up to " +
            std::to_string(settings.max_multiplicity) + " crossings per period) " +
            history(crossings) + " > return_tolerance " + format_number(settings.return_tolerance) +
            " (raise transient, observation_time or return_tolerance, or start elsewhere)");
  }
  const int j = *multiplicity;
  const std::size_t k = crossings.points.size() - 1;
  const double T = forcing ? j * *forcing
                           : crossings.times[k] - crossings.times[k - static_cast<std::size_t>(j)];
  seen.multiplicity = j;
  seen.period_estimate = T;
  if (report) *report = seen;

  // 4. One period from the last crossing, sampled on the mesh; then collocation.
  PeriodicOrbit guess;
  guess.mesh = settings.mesh;
  guess.period = T;
  guess.parameters = p;
  const int points = guess.mesh.points();
  IntegrationRequest request;
  for (int i = 0; i < points; ++i) request.output_times.push_back(T * guess.mesh.time(i));
  request.output_times.back() = T;
  Trajectory period_run;
  try {
    period_run = integrator.run(0.0, crossings.points[k], T, request);
  } catch (const NumericalError& e) {
    throw NumericalError(kFromTimeSeries, std::string("sampling one period failed: ") + e.what());
  }
  guess.values.resize(n, points);
  for (int i = 0; i < points; ++i)
    guess.values.col(i) = period_run.outputs[static_cast<std::size_t>(i)].x;
  guess.shift = Vec::Zero(n);
  const Vec advance = guess.values.col(points - 1) - guess.values.col(0);
  for (const PeriodicCoordinate& c : field.periodic_coordinates())
    guess.shift[c.index] = c.period * std::round(advance[c.index] / c.period);
  guess.values.col(points - 1) = guess.values.col(0) + guess.shift;
  const double spread = guess.amplitude().maxCoeff();
  if (guess.shift.isZero() && spread <= 100.0 * settings.return_tolerance * detector.scale(x))
    throw NumericalError(kFromTimeSeries,
                         "the trajectory settled on an equilibrium (the orbit found "
                         "after the transient of " +
                             format_number(t_s) + " has amplitude " + format_number(spread) + ")");

  const int subharmonic = forcing ? j : 1;
  try {
    PeriodicOrbit orbit = correct_periodic_orbit(field, guess, settings.newton, subharmonic);
    if (settings.adapt_mesh)
      orbit = correct_periodic_orbit(field, adapt_mesh(orbit), settings.newton, subharmonic);
    return orbit;
  } catch (const NumericalError& e) {
    throw NumericalError(kFromTimeSeries, "a return was found (" + seen.section + " section, " +
                                              std::to_string(j) +
                                              " crossings per period, T = " + format_number(T) +
                                              ") but collocation did not converge: " + e.what());
  }
}

}  // namespace cont
