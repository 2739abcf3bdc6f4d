// Convergence studies of the two methods: collocation under NTST doubling (superconvergence at
// mesh points, O(h^(NCOL+1)) between them), shooting under integrator-tolerance refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cont/integrate/integrator.hpp"
#include "cont/periodic/from_time_series.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/periodic/shooting_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

TEST(CollocationConvergence, SuperconvergesAtMeshPointsOnAForcedOrbit) {
  // A forced orbit has no phase freedom (x(0) at t = 0 is unique), so pointwise errors are
  // well defined: Duffing x'' + 0.3 x' - x + x^3 = 0.2 cos(1.2 t), the stable period-1 response.
  // Reference: shooting at rtol = 1e-13 for x(0), and CVODES from it at the same tolerance for
  // x(t) at the representation points. Gauss collocation with NCOL = m: O(h^(2m)) at mesh
  // points (de Boor & Swartz 1973), O(h^(m+1)) at the other representation points.
  cont::testbed::Duffing duffing;
  Vec p = duffing.parameters().defaults();
  p[3] = 0.2;
  Vec x0(2);
  x0 << 1.0, 0.0;
  const auto start = cont::periodic_orbit_from_simulation(duffing, p, x0);
  cont::ShootingSettings tight;
  tight.segments = 4;
  tight.integrator.method = cont::IntegrationMethod::Adams;
  tight.integrator.rtol = 1e-13;
  tight.integrator.atol = 1e-14;
  const auto reference = cont::correct_shooting_orbit(duffing, start, tight);
  const int m = 3;
  std::vector<double> at_mesh, between;
  for (int ntst : {10, 20, 40}) {
    const auto c =
        cont::correct_periodic_orbit(duffing, start.remeshed(cont::CollocationMesh(ntst, m)));
    cont::IntegrationRequest request;
    for (int k = 0; k < c.mesh.points(); ++k)
      request.output_times.push_back(c.period * c.mesh.time(k));
    const auto exact = cont::integrate(duffing, p, 0.0, reference.values.col(0), c.period,
                                       tight.integrator, request);
    double e_mesh = 0, e_between = 0;
    for (int k = 0; k < c.mesh.points(); ++k) {
      const double e = (c.values.col(k) - exact.outputs[static_cast<std::size_t>(k)].x)
                           .lpNorm<Eigen::Infinity>();
      (k % m == 0 ? e_mesh : e_between) = std::max(k % m == 0 ? e_mesh : e_between, e);
    }
    at_mesh.push_back(e_mesh);
    between.push_back(e_between);
    std::printf(
        "[ shooting ] Duffing collocation NTST %2d NCOL %d: error at mesh points %.2e, "
        "between %.2e\n",
        ntst, m, e_mesh, e_between);
  }
  for (std::size_t k = 1; k < at_mesh.size(); ++k) {
    const double mesh_order = std::log2(at_mesh[k - 1] / at_mesh[k]);
    const double between_order = std::log2(between[k - 1] / between[k]);
    std::printf(
        "[ shooting ]   observed orders: mesh points %.2f (2 NCOL = %d), between %.2f "
        "(NCOL + 1 = %d)\n",
        mesh_order, 2 * m, between_order, m + 1);
    EXPECT_GT(mesh_order, 2 * m - 0.3);
    EXPECT_GT(between_order, m + 1 - 0.3);
    EXPECT_LT(between_order, 2 * m - 1);  // not superconvergent there
  }
}

TEST(ShootingConvergence, ErrorFollowsTheIntegratorTolerance) {
  // Stuart-Landau (mu = 0.5, omega = 1.3): exact period 2 pi / omega, radius sqrt(mu),
  // multiplier exp(-2 mu T). Shooting has no mesh: its error is the integration error, a modest
  // multiple of the tolerance, so it must fall with it at order ~1 (Newton tolerances 10 x rtol:
  // tighter ones cannot be met by a residual computed to rtol).
  cont::testbed::StuartLandau sl;
  const double mu = 0.5, omega = 1.3, T = 2 * kPi / omega;
  Vec p(2);
  p << mu, omega;
  cont::PeriodicOrbit guess;
  guess.mesh = cont::CollocationMesh(20, 4);
  guess.values.resize(2, guess.mesh.points());
  for (int k = 0; k < guess.mesh.points(); ++k) {
    const double a = 2 * kPi * guess.mesh.time(k), r = 0.7 * (1 + 0.05 * std::sin(3 * a));
    guess.values.col(k) << r * std::cos(a), r * std::sin(a);
  }
  guess.period = 1.02 * T;
  guess.parameters = p;
  guess.shift = Vec::Zero(2);
  for (auto method : {cont::IntegrationMethod::Adams, cont::IntegrationMethod::BDF}) {
    std::vector<double> log_tol, log_err;
    for (double tol = 1e-6; tol > 1e-12 * 0.99; tol /= 10) {
      cont::ShootingSettings s;
      s.segments = 4;
      s.integrator.method = method;
      s.integrator.rtol = tol;
      s.integrator.atol = tol;
      cont::NewtonSettings newton;
      newton.residual_tolerance = 10 * tol;
      newton.step_tolerance = 10 * tol;
      const auto o = cont::correct_shooting_orbit(sl, guess, s, newton);
      double radius = 0;
      for (int k = 0; k < o.mesh.points(); ++k)
        radius = std::max(radius, std::abs(o.values.col(k).norm() - std::sqrt(mu)));
      const double period = std::abs(o.period - T);
      const double multiplier = std::abs(o.floquet.values[1].real() - std::exp(-2 * mu * T));
      std::printf(
          "[ shooting ] %s rtol %.0e: errors period %.1e, radius %.1e, multiplier %.1e, "
          "trivial multiplier %.1e\n",
          cont::to_string(method).c_str(), tol, period, radius, multiplier,
          o.floquet.trivial_error);
      EXPECT_LT(period, 100 * tol);
      EXPECT_LT(radius, 100 * tol);
      EXPECT_LT(multiplier, 100 * tol);
      EXPECT_LT(o.floquet.trivial_error, 1000 * tol);
      log_tol.push_back(std::log10(tol));
      log_err.push_back(std::log10(std::max({period, radius, multiplier})));
    }
    // Least-squares slope of log(error) against log(tolerance).
    const double n = static_cast<double>(log_tol.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < log_tol.size(); ++i) {
      sx += log_tol[i], sy += log_err[i];
      sxx += log_tol[i] * log_tol[i], sxy += log_tol[i] * log_err[i];
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    std::printf("[ shooting ] %s: error ~ rtol^%.2f\n", cont::to_string(method).c_str(), slope);
    EXPECT_GT(slope, 0.8);
  }
}

}  // namespace
