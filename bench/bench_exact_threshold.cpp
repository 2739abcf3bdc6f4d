// The exact surf-riding threshold (heteroclinic connection of the surge model, issue 4 sec. 5)
// for the built-in a2-purse-seiner:
//   - one SGISC grid line (lambda/L = 1.5, H/lambda = 0.03:0.15:0.0012, 101 cases) by BVP
//     natural-parameter continuation in the steepness (target: under 2 ms per case; the time
//     per case is the reported time / 101);
//   - one case from scratch (bracket by manifolds to 1e-9 in Fn, then the BVP);
//   - the same case by --method simulation (bisection on time-domain runs to 1e-6 in Fn): the
//     time ratio simulation / exact per case that the README reports.
#include <benchmark/benchmark.h>

#include "analyses/io/value_range.hpp"
#include "analyses/surf_riding/exact_threshold.hpp"
#include "analyses/surf_riding/simulated_threshold.hpp"
#include "ship/definition/ship_file.hpp"

namespace {

const ship::Ship& seiner() {
  static const ship::Ship s = ship::load_ship("a2-purse-seiner");
  return s;
}

void BM_ExactThresholdGridLineByContinuation(benchmark::State& state) {
  const auto steepness = analyses::parse_value_range("0.03:0.15:0.0012", "--steepness");
  std::size_t failures = 0;
  for (auto _ : state) {
    std::size_t f = 0;
    const auto line = analyses::exact_surf_riding_line(seiner(), 1.5, steepness.values, &f);
    benchmark::DoNotOptimize(line.data());
    failures += f;
  }
  const double cases = static_cast<double>(steepness.size());
  state.counters["cases"] = cases;
  state.counters["failures"] = static_cast<double>(failures);

}
BENCHMARK(BM_ExactThresholdGridLineByContinuation)->Unit(benchmark::kMillisecond);

void BM_ExactThresholdSingleCase(benchmark::State& state) {
  const auto wave = ship::RegularWave::from_ratios(seiner().length(), 1.5, 0.1087);
  for (auto _ : state) {
    const auto t = analyses::exact_surf_riding_threshold(seiner(), wave);
    benchmark::DoNotOptimize(t.fn_cr);
  }
}
BENCHMARK(BM_ExactThresholdSingleCase)->Unit(benchmark::kMillisecond);

// At the simulation's accuracy: bracket to 1e-6 only (the BVP then still solves for Fn).
void BM_ExactThresholdSingleCaseBracket1e6(benchmark::State& state) {
  const auto wave = ship::RegularWave::from_ratios(seiner().length(), 1.5, 0.1087);
  analyses::ExactThresholdSettings settings;
  settings.bracket_tolerance = 1e-6;
  for (auto _ : state) {
    const auto t = analyses::exact_surf_riding_threshold(seiner(), wave, settings);
    benchmark::DoNotOptimize(t.fn_cr);
  }
}
BENCHMARK(BM_ExactThresholdSingleCaseBracket1e6)->Unit(benchmark::kMillisecond);

void BM_SimulatedThresholdSingleCase(benchmark::State& state) {
  const auto wave = ship::RegularWave::from_ratios(seiner().length(), 1.5, 0.1087);
  for (auto _ : state) {
    const auto t = analyses::simulated_surf_riding_threshold(seiner(), wave);
    benchmark::DoNotOptimize(t.fn_cr);
  }
}
BENCHMARK(BM_SimulatedThresholdSingleCase)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
