// analyses::simulate on the cusp model with mu = lambda = 0, x' = -x^3, whose solution is
// x(t) = x0 / sqrt(1 + 2 x0^2 t); the output grid; failures keep the computed series; CSV form.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "analyses/simulation/time_series.hpp"
#include "cont/core/errors.hpp"
#include "cont/testbed/testbed.hpp"

namespace {

using cont::Vec;

std::unique_ptr<cont::VectorField> cusp() {
  return cont::find_testbed_model("cusp").make(0);
}

TEST(TimeSeries, OutputGridEndsExactlyAtTEnd) {
  const auto tenths = analyses::output_grid(0.0, 1.0, 0.1);
  ASSERT_EQ(tenths.size(), 11u);
  EXPECT_EQ(tenths.back(), 1.0);
  EXPECT_DOUBLE_EQ(tenths[3], 0.3);
  const auto uneven = analyses::output_grid(0.0, 1.0, 0.3);
  ASSERT_EQ(uneven.size(), 5u);  // 0, 0.3, 0.6, 0.9, 1
  EXPECT_EQ(uneven.back(), 1.0);
  EXPECT_THROW(analyses::output_grid(0.0, 1.0, 0.0), cont::InputError);
  EXPECT_THROW(analyses::output_grid(1.0, 1.0, 0.1), cont::InputError);
  EXPECT_THROW(analyses::output_grid(0.0, 1.0, 1e-9, "--dt", 1000), cont::InputError);
}

TEST(TimeSeries, CuspDecayMatchesClosedForm) {
  const auto field = cusp();
  const Vec p = Vec::Zero(2);  // mu = lambda = 0
  const double x0 = 1.5;
  analyses::SimulationSettings settings;
  settings.t_end = 4.0;
  settings.dt = 0.25;
  settings.integrator.rtol = 1e-10;
  settings.integrator.atol = 1e-12;
  const auto series = analyses::simulate(*field, p, Vec::Constant(1, x0), settings);
  ASSERT_TRUE(series.complete()) << series.failure;
  ASSERT_EQ(series.size(), 17u);
  EXPECT_EQ(series.state_names, std::vector<std::string>{"x"});
  for (std::size_t k = 0; k < series.size(); ++k)
    EXPECT_NEAR(series.x[k][0], x0 / std::sqrt(1.0 + 2.0 * x0 * x0 * series.t[k]), 1e-8)
        << series.t[k];
  // dt = 0: t0 and every internal step, ending at t_end.
  settings.dt = 0.0;
  const auto steps = analyses::simulate(*field, p, Vec::Constant(1, x0), settings);
  EXPECT_EQ(static_cast<long>(steps.size()), steps.statistics.steps + 1);
  EXPECT_EQ(steps.t.front(), 0.0);
  EXPECT_EQ(steps.t.back(), 4.0);
}

TEST(TimeSeries, FailureKeepsWhatWasComputed) {
  const auto field = cusp();
  analyses::SimulationSettings settings;
  settings.t_end = 100.0;
  settings.dt = 1e-3;
  settings.integrator.step_budget = 20;
  const auto series = analyses::simulate(*field, Vec::Zero(2), Vec::Constant(1, 1.0), settings);
  EXPECT_FALSE(series.complete());
  EXPECT_NE(series.failure.find("step budget of 20"), std::string::npos) << series.failure;
  ASSERT_GT(series.size(), 1u);
  EXPECT_LT(series.t.back(), 100.0);
  EXPECT_NEAR(series.x.back()[0], 1.0 / std::sqrt(1.0 + 2.0 * series.t.back()), 1e-6);
}

TEST(TimeSeries, CsvHasHeaderAndRoundTripNumbers) {
  analyses::TimeSeries series;
  series.state_names = {"x", "odd,name"};
  series.t = {0.0, 0.1};
  series.x = {Vec::Ones(2), (Vec(2) << 1.0 / 3.0, -2e-300).finished()};
  std::ostringstream out;
  analyses::write_time_series_csv(series, out);
  std::istringstream in(out.str());
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_EQ(header, "t,x,\"odd,name\"");
  EXPECT_EQ(row0, "0,1,1");
  const auto comma = row1.find(',', row1.find(',') + 1);
  EXPECT_EQ(std::stod(row1.substr(row1.find(',') + 1)), 1.0 / 3.0);
  EXPECT_EQ(std::stod(row1.substr(comma + 1)), -2e-300);
}

}  // namespace
