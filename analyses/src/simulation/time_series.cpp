#include "analyses/simulation/time_series.hpp"

#include <cmath>
#include <fstream>
#include <ostream>

#include "analyses/io/csv.hpp"
#include "cont/core/errors.hpp"

namespace analyses {
namespace {

/// RFC 4180 quoting for a header cell.
std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::vector<double> output_grid(double t0, double t_end, double dt, const std::string& flag,
                                std::size_t max_count) {
  if (!(std::isfinite(dt) && dt > 0.0))
    throw cont::InputError(flag, format_number(dt), "the output step must be > 0");
  if (!(t_end > t0))
    throw cont::InputError("--t-end", format_number(t_end),
                           "must be later than the start time " + format_number(t0));
  const double ratio = (t_end - t0) / dt;
  if (!(ratio + 1.0 <= static_cast<double>(max_count)))
    throw cont::InputError(flag, format_number(dt),
                           "gives more than " + std::to_string(max_count) + " output times");
  // Tolerate decimal steps that do not divide the span exactly in binary.
  const auto steps = static_cast<std::size_t>(std::floor(ratio + 1e-9));
  std::vector<double> times;
  times.reserve(steps + 2);
  for (std::size_t k = 0; k <= steps; ++k) times.push_back(t0 + static_cast<double>(k) * dt);
  if (std::abs(ratio - static_cast<double>(steps)) <= 1e-9)
    times.back() = t_end;
  else
    times.push_back(t_end);
  return times;
}

TimeSeries simulate(const cont::VectorField& field, const cont::Vec& p, const cont::Vec& x0,
                    const SimulationSettings& settings) {
  cont::IntegrationRequest request;
  if (settings.dt > 0.0)
    request.output_times = output_grid(settings.t0, settings.t_end, settings.dt);
  else if (!(settings.t_end > settings.t0))
    throw cont::InputError("--t-end", format_number(settings.t_end),
                           "must be later than the start time " + format_number(settings.t0));
  else
    request.record_steps = true;

  TimeSeries series;
  series.state_names = field.state_names();
  auto take = [&](const cont::Trajectory& run) {
    const auto& points = settings.dt > 0.0 ? run.outputs : run.steps;
    for (const auto& point : points) {
      series.t.push_back(point.t);
      series.x.push_back(point.x);
    }
    series.statistics = run.statistics;
  };
  const cont::Integrator integrator(field, p, settings.integrator);
  try {
    take(integrator.run(settings.t0, x0, settings.t_end, request));
  } catch (const cont::IntegrationError& e) {
    take(e.partial());
    series.failure = e.what();
  }
  return series;
}

void write_time_series_csv(const TimeSeries& series, std::ostream& out) {
  out << "t";
  for (const auto& name : series.state_names) out << ',' << csv_cell(name);
  out << '\n';
  for (std::size_t k = 0; k < series.size(); ++k) {
    out << format_number(series.t[k]);
    for (Eigen::Index i = 0; i < series.x[k].size(); ++i)
      out << ',' << format_number(series.x[k][i]);
    out << '\n';
  }
}

void write_time_series_csv(const TimeSeries& series, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw cont::InputError(file.string(), "output", "cannot create the file");
  write_time_series_csv(series, out);
  out.close();
  if (!out) throw cont::InputError(file.string(), "output", "write failed");
}

}  // namespace analyses
