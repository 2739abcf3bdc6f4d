// The parametric-roll stability chart (a) of `capsize parametric-roll` on a 200 x 200 grid of
// (w_e/omega, M) for the built-in a2-purse-seiner: one exact monodromy of the damped Mathieu
// equation per cell (sixth-order Magnus), rows split over threads.
// Target (issue 3, section 6): under 5 s on 2 cores.
#include <benchmark/benchmark.h>

#include <vector>

#include "analyses/parametric_roll/stability_chart.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/roll_1dof_coefficients.hpp"

namespace {

const ship::RollCoefficients& seiner() {
  static const ship::RollCoefficients c =
      ship::roll_coefficients(ship::load_ship("a2-purse-seiner"));
  return c;
}

std::vector<double> axis(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo + (hi - lo) * i / (n - 1));
  return v;
}

// The chart's default window: w_e/omega in [0.4, 3], M in [0, 1].
void BM_StabilityChartGrid200(benchmark::State& state) {
  const auto ratio = axis(0.4, 3.0, 200), gm = axis(0.0, 1.0, 200);
  analyses::StabilityChartSettings s;
  s.threads = static_cast<int>(state.range(0));
  double unstable = 0;
  for (auto _ : state) {
    const auto grid = analyses::upright_stability_grid(seiner().natural_frequency, seiner().damping,
                                                       ratio, gm, s);
    benchmark::DoNotOptimize(grid.growth_rate.data());
    unstable = 0;
    for (double u : grid.unstable) unstable += u;
  }
  state.counters["cells"] = 40000;
  state.counters["unstable_cells"] = unstable;
  state.counters["cells_per_s"] = benchmark::Counter(
      40000.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StabilityChartGrid200)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The tongue boundaries of the same window as curves (pseudo-arclength).
void BM_StabilityChartBoundaries(benchmark::State& state) {
  std::size_t points = 0;
  for (auto _ : state) {
    const auto curves =
        analyses::tongue_boundaries(seiner().natural_frequency, seiner().damping, 0.4, 3.0, 1.0);
    points = 0;
    for (const auto& c : curves) points += c.frequency_ratio.size();
    benchmark::DoNotOptimize(points);
  }
  state.counters["curve_points"] = static_cast<double>(points);
}
BENCHMARK(BM_StabilityChartBoundaries)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
