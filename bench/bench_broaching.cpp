// Broaching analyses of the surge-sway-yaw-roll model (issue 6 sec. 5) for the built-in
// a2-purse-seiner in seed 002's wave (lambda/L = 1.5, H/lambda = 1/9.2):
//   - the broaching threshold of one condition from scratch (chi_c = -10 deg: bracket and BVP
//     of the symmetric connection, continuation to the course, certifying bracket to 1e-9);
//   - the thresholds along 100 courses by continuation of the connecting orbit (the chart's
//     threshold curve; target: under 100 ms per condition, the time per condition is the
//     reported time / 100);
//   - `capsize chart` on a 100 x 100 (heading x Fn) grid on 1 and 2 threads (target: under
//     30 s on 2 cores);
//   - the simulation-based chart on a 10-point subsample of the same grid (time per run: the
//     ratio simulated / continuation chart in the README is 10^4 x that / the chart's time).
#include <benchmark/benchmark.h>

#include <cmath>

#include "analyses/broaching/broaching_threshold.hpp"
#include "analyses/broaching/simulated_chart.hpp"
#include "analyses/broaching/stability_chart.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/four_dof.hpp"

namespace {

constexpr double kDeg = ship::kPi / 180.0;
constexpr double kSteepness = 1.0 / 9.2;

const ship::FourDof& seiner(ship::RudderLimit limit = ship::RudderLimit::Smooth) {
  static const ship::Ship s = ship::load_ship("a2-purse-seiner");
  static const ship::FourDof smooth(s, {});
  static const ship::FourDof clamp = [] {
    ship::FourDofOptions o;
    o.rudder_limit = ship::RudderLimit::Clamp;
    return ship::FourDof(s, o);
  }();
  return limit == ship::RudderLimit::Smooth ? smooth : clamp;
}

std::vector<double> grid(double first, double last, int count) {
  std::vector<double> v(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    v[static_cast<std::size_t>(i)] = first + (last - first) * i / (count - 1);
  return v;
}

void BM_BroachingThresholdSingleCondition(benchmark::State& state) {
  seiner();  // the model (its hull tables) is built outside the timed loop
  for (auto _ : state) {
    const auto t = analyses::broaching_threshold(seiner(), -10.0 * kDeg, kSteepness);
    benchmark::DoNotOptimize(t.fn_cr);
  }
}
BENCHMARK(BM_BroachingThresholdSingleCondition)->Unit(benchmark::kMillisecond);

// The same with the continued orbit certified by the manifolds at its Fn +- 1e-7 only
// (BroachingSettings::certificate_radius; the bracket is then 2e-7 wide instead of 1e-9).
void BM_BroachingThresholdSingleConditionRadiusCertificate(benchmark::State& state) {
  seiner();
  analyses::BroachingSettings settings;
  settings.certificate_radius = 1e-7;
  for (auto _ : state) {
    const auto t = analyses::broaching_threshold(seiner(), -10.0 * kDeg, kSteepness, settings);
    benchmark::DoNotOptimize(t.fn_cr);
    state.counters["manifolds"] = t.manifolds;
  }
}
BENCHMARK(BM_BroachingThresholdSingleConditionRadiusCertificate)->Unit(benchmark::kMillisecond);

void BM_BroachingThresholdAlongCourses(benchmark::State& state) {
  const std::vector<double> courses = grid(0.0, -30.0 * kDeg, 100);
  const double steepness[] = {kSteepness};
  std::size_t failures = 0;
  for (auto _ : state) {
    std::size_t f = 0;
    const auto line = analyses::broaching_threshold_line(seiner(), courses, steepness, &f);
    benchmark::DoNotOptimize(line.data());
    failures += f;
  }
  state.counters["conditions"] = 100;
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK(BM_BroachingThresholdAlongCourses)->Unit(benchmark::kMillisecond);

void BM_StabilityChart100x100(benchmark::State& state) {
  const std::vector<double> courses = grid(-30.0 * kDeg, 30.0 * kDeg, 100);
  const std::vector<double> fns = grid(0.1, 0.5, 100);
  analyses::ChartSettings settings;
  settings.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto chart = analyses::stability_chart(seiner(), courses, fns, kSteepness, settings);
    benchmark::DoNotOptimize(chart.regions.data());
  }
  state.counters["threads"] = static_cast<double>(settings.threads);
}
BENCHMARK(BM_StabilityChart100x100)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SimulatedChartSubsample(benchmark::State& state) {
  // Ten Froude numbers of the grid range at chi_c = -10 deg, across the threshold.
  const std::vector<double> courses = {-10.0 * kDeg};
  const std::vector<double> fns = grid(0.1, 0.5, 10);
  for (auto _ : state) {
    const auto chart = analyses::simulated_stability_chart(seiner(ship::RudderLimit::Clamp),
                                                           courses, fns, kSteepness);
    benchmark::DoNotOptimize(chart.outcomes.data());
  }
  state.counters["runs"] = 10;
}
BENCHMARK(BM_SimulatedChartSubsample)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
