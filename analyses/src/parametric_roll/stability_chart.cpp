#include "analyses/parametric_roll/stability_chart.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <thread>

#include "cont/arclength/pseudo_arclength.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/zero_problem.hpp"

namespace analyses {

namespace {

// Illinois regula falsi on [lo, hi] with f(lo) f(hi) < 0, to |hi - lo| <= tol.
double illinois(const std::function<double(double)>& f, double lo, double hi, double flo,
                double fhi, double tol) {
  int side = 0;
  for (int it = 0; it < 200 && std::abs(hi - lo) > tol; ++it) {
    double x = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(x > std::min(lo, hi) && x < std::max(lo, hi))) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (fx == 0.0) return x;
    if ((fx > 0) == (flo > 0)) {
      lo = x;
      flo = fx;
      if (side == -1) fhi *= 0.5;
      side = -1;
    } else {
      hi = x;
      fhi = fx;
      if (side == +1) flo *= 0.5;
      side = +1;
    }
  }
  return std::abs(flo) < std::abs(fhi) ? lo : hi;
}

// g_n(nu, M) = 0 as a zero problem in u = (nu, M), exact gradient, a fixed number of steps.
class TongueBoundaryProblem final : public cont::ZeroProblem {
 public:
  TongueBoundaryProblem(int tongue, double omega, double alpha, int steps)
      : tongue_(tongue), omega_(omega), alpha_(alpha), steps_(steps) {}
  int num_unknowns() const override { return 2; }
  int num_equations() const override { return 1; }
  void residual(const cont::Vec& u, cont::Vec& r) const override {
    r.resize(1);
    r[0] = tongue_function(tongue_, u[0], u[1], omega_, alpha_, steps_);
  }
  void jacobian(const cont::Vec& u, cont::Mat& J) const override {
    double g[2];
    tongue_function(tongue_, u[0], u[1], omega_, alpha_, steps_, g);
    J.resize(1, 2);
    J << g[0], g[1];
  }

 private:
  int tongue_;
  double omega_, alpha_;
  int steps_;
};

}  // namespace

UprightGrid upright_stability_grid(double omega, double alpha,
                                   const std::vector<double>& frequency_ratio,
                                   const std::vector<double>& gm_variation,
                                   const StabilityChartSettings& settings) {
  UprightGrid grid;
  grid.frequency_ratio = frequency_ratio;
  grid.gm_variation = gm_variation;
  const std::size_t rows = frequency_ratio.size(), cols = gm_variation.size();
  grid.growth_rate.assign(rows * cols, 0.0);
  grid.multiplier.assign(rows * cols, 0.0);
  grid.unstable.assign(rows * cols, 0.0);
  const auto work = [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i)
      for (std::size_t j = 0; j < cols; ++j) {
        const auto s = upright_stability(0.5 * frequency_ratio[i], gm_variation[j], omega, alpha,
                                         settings.monodromy);
        const std::size_t k = i * cols + j;
        grid.growth_rate[k] = s.growth_rate;
        grid.multiplier[k] = std::abs(s.multipliers[0]);
        grid.unstable[k] = s.unstable ? 1.0 : 0.0;
      }
  };
  const std::size_t threads =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, settings.threads)), 1, rows);
  if (threads <= 1) {
    work(0, rows);
    return grid;
  }
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t)
    pool.emplace_back(work, t * rows / threads, (t + 1) * rows / threads);
  for (auto& th : pool) th.join();
  return grid;
}

std::vector<TongueBoundary> tongue_boundaries(double omega, double alpha, double ratio_min,
                                              double ratio_max, double gm_max,
                                              const StabilityChartSettings& settings) {
  const double nu_min = 0.5 * ratio_min, nu_max = 0.5 * ratio_max;
  const int steps = settings.monodromy.steps(nu_min, gm_max);
  std::vector<TongueBoundary> curves;

  cont::ArclengthSettings arc;
  arc.initial_step = 0.25 * settings.curve_step;
  arc.max_step = settings.curve_step;
  arc.min_step = 1e-10;
  arc.max_angle = 0.25;
  arc.newton.residual_tolerance = 1e-11;
  arc.newton.step_tolerance = 1e-11;

  const auto inside = [&](const cont::Vec& u) {
    return u[0] >= nu_min && u[0] <= nu_max && u[1] >= 0.0 && u[1] <= gm_max;
  };

  for (int n = 1; n <= settings.max_tongue; ++n) {
    const double centre = 1.0 / n;
    if (centre < nu_min || centre > nu_max) continue;
    const auto g_top = [&](double nu) {
      return tongue_function(n, nu, gm_max, omega, alpha, steps);
    };
    // Roots of g_n along the top edge, between the neighbouring tongues' centres.
    const double lo = std::max(nu_min, 1.0 / (n + 0.5));
    const double hi = std::min(nu_max, n == 1 ? 2.0 * nu_max : 1.0 / (n - 0.5));
    std::vector<double> roots;
    double x0 = lo, f0 = g_top(lo);
    for (int k = 1; k <= settings.scan_points; ++k) {
      const double x1 = lo + (hi - lo) * k / settings.scan_points;
      const double f1 = g_top(x1);
      if ((f0 > 0) != (f1 > 0)) roots.push_back(illinois(g_top, x0, x1, f0, f1, 1e-14));
      x0 = x1;
      f0 = f1;
    }
    std::vector<bool> used(roots.size(), false);
    TongueBoundaryProblem problem(n, omega, alpha, steps);
    cont::PseudoArclength tracer(problem, arc, 1);
    for (std::size_t r = 0; r < roots.size(); ++r) {
      if (used[r]) continue;
      used[r] = true;
      TongueBoundary curve;
      curve.tongue = n;
      curve.multiplier = n % 2 == 0 ? +1 : -1;
      cont::Vec u0(2);
      u0 << roots[r], gm_max;
      cont::ArcPoint point = tracer.start(u0, -1);
      const auto add = [&](const cont::Vec& u) {
        curve.frequency_ratio.push_back(2.0 * u[0]);
        curve.gm_variation.push_back(u[1]);
        cont::Vec h;
        problem.residual(u, h);
        curve.max_residual = std::max(curve.max_residual, std::abs(h[0]));
      };
      add(point.u);
      double ds = arc.initial_step;
      for (int k = 0; k < settings.max_curve_points; ++k) {
        std::string why;
        auto next = tracer.step(point, ds, &why);
        if (!next) {
          std::ostringstream os;
          os << "tracing the boundary of tongue " << n << " (w_e/omega = " << 2.0 / n
             << ") from w_e/omega = " << 2.0 * point.u[0] << ", M = " << point.u[1]
             << " failed: " << why;
          throw cont::NumericalError("tongue boundary continuation", os.str());
        }
        // The tip: M turns from decreasing to increasing along the curve.
        if (!curve.has_tip && point.tangent[1] < 0.0 && next->tangent[1] >= 0.0) {
          const auto phi = [](const cont::ArcPoint& p) { return p.tangent[1]; };
          const auto tip = cont::locate_on_segment(tracer, point, next->step, point.tangent[1],
                                                   next->tangent[1], phi, 1e-12);
          if (tip && inside(tip->u)) {
            curve.has_tip = true;
            curve.tip_frequency_ratio = 2.0 * tip->u[0];
            curve.tip_gm_variation = tip->u[1];
          }
        }
        if (!inside(next->u)) {
          // Clip the last segment to the chart's edge (linear: the segment is short).
          const cont::Vec& a = point.u;
          const cont::Vec& b = next->u;
          double t = 1.0;
          const auto clip = [&](double va, double vb, double edge) {
            if ((va - edge) * (vb - edge) < 0.0) t = std::min(t, (edge - va) / (vb - va));
          };
          clip(a[0], b[0], nu_min);
          clip(a[0], b[0], nu_max);
          clip(a[1], b[1], 0.0);
          clip(a[1], b[1], gm_max);
          const cont::Vec edge = a + t * (b - a);
          curve.frequency_ratio.push_back(2.0 * edge[0]);
          curve.gm_variation.push_back(edge[1]);
          // Ending on the top edge at another root: that root's trace is this one reversed.
          if (b[1] > gm_max)
            for (std::size_t q = 0; q < roots.size(); ++q)
              if (!used[q] && std::abs(roots[q] - edge[0]) < 1e-6) used[q] = true;
          break;
        }
        point = *next;
        add(point.u);
      }
      curves.push_back(std::move(curve));
    }
  }
  return curves;
}

double threshold_at_tuning(int tongue, double tuning, double omega, double alpha, double gm_max,
                           const MonodromySettings& settings) {
  const int steps = settings.steps(tuning, gm_max);
  const auto g = [&](double M) { return tongue_function(tongue, tuning, M, omega, alpha, steps); };
  const int samples = 256;
  double m0 = 0.0, g0 = g(0.0);
  for (int k = 1; k <= samples; ++k) {
    const double m1 = gm_max * k / samples;
    const double g1 = g(m1);
    if ((g0 > 0) != (g1 > 0)) return illinois(g, m0, m1, g0, g1, 1e-15);
    m0 = m1;
    g0 = g1;
  }
  std::ostringstream os;
  os << "no stability boundary of tongue " << tongue << " at tuning " << tuning << " for M in [0, "
     << gm_max << "]";
  throw cont::NumericalError("parametric-roll threshold", os.str());
}

}  // namespace analyses
