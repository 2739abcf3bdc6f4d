#pragma once
// Time-domain simulation of any model (`capsize simulate`): the solution of x' = f(t, x; p) on
// an output grid, by the project's one integrator (cont::Integrator, SUNDIALS CVODES).
//
// Periodic coordinates (e.g. xi_G/lambda of a ship on a wave) are not wrapped: the series is
// the continuous lift, so an overtaken ship's xi_G/lambda grows by one per wave passage.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "cont/core/vector_field.hpp"
#include "cont/integrate/integrator.hpp"

namespace analyses {

struct SimulationSettings {
  double t0 = 0.0;
  double t_end = 1.0;  // > t0
  double dt = 0.0;     // output step; 0 reports t0 and every internal step of the integrator
  cont::IntegratorSettings integrator;
};

struct TimeSeries {
  std::vector<std::string> state_names;
  std::vector<double> t;
  std::vector<cont::Vec> x;
  cont::IntegratorStatistics statistics;
  /// Empty if the run reached t_end; otherwise the integrator's NumericalError message, and the
  /// series holds what was computed up to the failure.
  std::string failure;

  bool complete() const { return failure.empty(); }
  std::size_t size() const { return t.size(); }
};

/// The output grid t0, t0 + dt, ..., with t_end as its last time (a grid step that lands on
/// t_end within 1e-9 dt is t_end). Throws InputError(flag, ...) for dt <= 0, t_end <= t0 or more
/// than max_count times.
std::vector<double> output_grid(double t0, double t_end, double dt,
                                const std::string& flag = "--dt",
                                std::size_t max_count = 10'000'000);

/// Integrates the model from (settings.t0, x0) to settings.t_end at parameters p. A failure of
/// the integrator (cont::IntegrationError) does not throw: the series keeps what was computed and
/// says why it stopped. Bad input throws cont::InputError.
TimeSeries simulate(const cont::VectorField& field, const cont::Vec& p, const cont::Vec& x0,
                    const SimulationSettings& settings);

/// CSV: header `t,<state names>`, one row per sample, numbers in shortest round-trip form.
void write_time_series_csv(const TimeSeries& series, std::ostream& out);
/// Same into a file; throws cont::InputError(file, "output", reason) if it cannot be written.
void write_time_series_csv(const TimeSeries& series, const std::filesystem::path& file);

}  // namespace analyses
