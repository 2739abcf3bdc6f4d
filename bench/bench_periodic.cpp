// Periodic-orbit continuation (orthogonal collocation, NCOL = 4): time per pseudo-arclength step
// (predictor, Newton on the sparse collocation system, Floquet multipliers by periodic Schur,
// LPC/PD/NS test functions, mesh adaptation every 5 steps) for NTST = 25, 50, 100, 200, on
//   - the Lorenz family born at the Hopf point rho = 470/19 (n = 3), started at rho ~ 22;
//   - a ring of four diffusively coupled Brusselators (n = 8), the in-phase family born at
//     B = 1 + A^2.
// The collocation systems are factorised by UMFPACK (ZeroProblem::sparse_solver of the
// collocation problem): with KLU the step time grows quadratically in NTST (4.5 s at NTST = 200
// on the ring against 0.13 s).
// Reported beside the time: the Floquet accuracy, max over the steps of |mu_trivial - 1|.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;

/// Four Brusselator cells on a ring with diffusion D in both species:
///   x_i' = A - (B + 1) x_i + x_i^2 y_i + D (x_{i+1} - 2 x_i + x_{i-1}),
///   y_i' = B x_i - x_i^2 y_i + D (y_{i+1} - 2 y_i + y_{i-1}).
/// The homogeneous state x = A, y = B / A has its in-phase Hopf point at B = 1 + A^2.
class BrusselatorRing final : public cont::AutoDiffVectorField<BrusselatorRing> {
 public:
  static constexpr int kCells = 4;
  std::string name() const override { return "brusselator-ring"; }
  int dim() const override { return 2 * kCells; }
  const cont::Parameters& parameters() const override { return parameters_; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& u, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    const S &A = p[0], &B = p[1], &D = p[2];
    for (int i = 0; i < kCells; ++i) {
      const int l = (i + kCells - 1) % kCells, r = (i + 1) % kCells;
      const S &x = u[2 * i], &y = u[2 * i + 1];
      f[2 * i] = A - (B + 1.0) * x + x * x * y + D * (u[2 * r] - 2.0 * x + u[2 * l]);
      f[2 * i + 1] = B * x - x * x * y + D * (u[2 * r + 1] - 2.0 * y + u[2 * l + 1]);
    }
  }

 private:
  cont::Parameters parameters_{{"A", 1.0, "-", "feed"},
                               {"B", 1.5, "-", "reaction rate (continued)"},
                               {"D", 0.1, "-", "diffusion between neighbouring cells"}};
};

/// An orbit of the family a few steps from the Hopf point, on a mesh of `ntst` intervals.
cont::PeriodicOrbit start_orbit(const cont::VectorField& field, const cont::Branch& equilibria,
                                int ntst, double step) {
  const auto hopf = equilibria.special(cont::PointType::Hopf);
  if (hopf.empty()) throw std::runtime_error("bench_periodic: no Hopf point");
  cont::OrbitSettings os;
  os.arclength.initial_step = os.arclength.max_step = os.arclength.min_step = step;
  os.arclength.max_points = 8;
  const auto family = cont::continue_orbits_from_hopf(field, equilibria, hopf[0],
                                                      cont::CollocationMesh(ntst, 4), os);
  return family.orbits.back();
}

void time_steps(benchmark::State& state, const cont::VectorField& field,
                const cont::PeriodicOrbit& start, int free, double step) {
  constexpr int kSteps = 10;
  cont::OrbitSettings os;
  os.arclength.initial_step = os.arclength.max_step = os.arclength.min_step = step;
  os.arclength.max_points = kSteps + 1;
  double trivial_error = 0.0, seconds = 0.0;
  for (auto _ : state) {
    const auto begin = std::chrono::steady_clock::now();
    const cont::OrbitBranch family = cont::continue_periodic_orbits(field, start, free, os);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (static_cast<int>(family.orbits.size()) != kSteps + 1)
      state.SkipWithError(("stopped early: " + family.stop_reason).c_str());
    for (const auto& o : family.orbits)
      trivial_error = std::max(trivial_error, o.floquet.trivial_error);
    benchmark::DoNotOptimize(family.orbits.back().period);
  }
  state.counters["step_ms"] =
      benchmark::Counter(kSteps * static_cast<double>(state.iterations()) / 1e3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["trivial_multiplier_error"] = trivial_error;
  state.counters["ntst"] = static_cast<double>(start.mesh.intervals());
}

void BM_LorenzFamily(benchmark::State& state) {
  static const cont::testbed::Lorenz lorenz;
  static const cont::Branch equilibria = [] {
    Vec p(3);
    p << 10.0, 0.5, 8.0 / 3.0;
    cont::EquilibriumSettings es;
    es.arclength.parameter_min = 0;
    es.arclength.parameter_max = 30;
    es.arclength.max_step = 0.5;
    const auto origin = cont::continue_equilibria(lorenz, Vec::Zero(3), p, 1, es);
    return cont::switch_branch(lorenz, origin, origin.special(cont::PointType::BranchPoint)[0], es);
  }();
  const int ntst = static_cast<int>(state.range(0));
  const cont::PeriodicOrbit start = start_orbit(lorenz, equilibria, ntst, 0.5);
  time_steps(state, lorenz, start, 1, 0.2);
}

void BM_BrusselatorRingFamily(benchmark::State& state) {
  static const BrusselatorRing ring;
  static const cont::Branch equilibria = [] {
    Vec p = ring.parameters().defaults();
    Vec x0(ring.dim());
    for (int i = 0; i < BrusselatorRing::kCells; ++i) x0.segment(2 * i, 2) << p[0], p[1] / p[0];
    cont::EquilibriumSettings es;
    es.arclength.parameter_max = 3.0;
    es.arclength.max_step = 0.1;
    return cont::continue_equilibria(ring, x0, p, 1, es);
  }();
  const int ntst = static_cast<int>(state.range(0));
  const cont::PeriodicOrbit start = start_orbit(ring, equilibria, ntst, 0.05);
  time_steps(state, ring, start, 1, 0.05);
}

BENCHMARK(BM_LorenzFamily)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BrusselatorRingFamily)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
