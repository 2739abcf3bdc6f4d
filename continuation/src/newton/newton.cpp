#include "cont/newton/newton.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cont/core/errors.hpp"
#include "cont/linalg/linear_solver.hpp"

namespace cont {

std::string NewtonResult::diagnostics() const {
  std::ostringstream out;
  out.precision(3);
  out << iterations << " Newton iterations, ||F|| ";
  for (std::size_t i = 0; i < residual_norms.size(); ++i)
    out << (i ? " -> " : "") << std::scientific << residual_norms[i];
  bool damped = false;
  for (double d : damping) damped |= d < 1.0;
  if (damped) {
    out << ", damping";
    for (double d : damping) out << ' ' << std::defaultfloat << d;
  }
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

NewtonResult newton_solve(const ZeroProblem& system, const Vec& u0,
                          const NewtonSettings& settings) {
  NewtonResult result;
  result.u = u0;
  const int n = system.num_equations();
  if (system.num_unknowns() != n)
    throw std::invalid_argument("newton_solve: the problem is not square");
  Vec r(n), r_trial(n);
  system.residual(result.u, r);
  double rnorm = r.lpNorm<Eigen::Infinity>();
  result.residual_norms.push_back(rnorm);
  if (!std::isfinite(rnorm)) {
    result.message = "residual is not finite at the initial guess";
    return result;
  }

  auto solver = make_linear_solver(settings.linear_solver, system);
  Mat J;
  SpMat Js;
  for (int it = 0; it < settings.max_iterations; ++it) {
    try {
      if (system.is_sparse()) {
        system.sparse_jacobian(result.u, Js);
        solver->factorize(Js);
      } else {
        system.jacobian(result.u, J);
        solver->factorize(J);
      }
    } catch (const NumericalError& e) {
      // At a singular point (a branch point) the residual can already be at tolerance: the
      // iterate is a solution even though no Newton step can be taken from it.
      const double rtol =
          settings.residual_tolerance * std::max(1.0, system.residual_scale(result.u));
      result.converged = rnorm <= rtol;
      result.message = std::string("singular Jacobian: ") + e.what();
      return result;
    }
    const Vec du = -solver->solve(r);
    const double dunorm = du.lpNorm<Eigen::Infinity>();
    result.step_norms.push_back(dunorm);
    if (!std::isfinite(dunorm)) {
      result.message = "Newton step is not finite";
      return result;
    }

    // Armijo backtracking on ||F||_2: accept the largest lambda = 2^-k with sufficient decrease.
    double lambda = 1.0;
    Vec trial = result.u + du;
    system.residual(trial, r_trial);
    if (settings.damping) {
      const double r0 = r.norm();
      while (!(r_trial.allFinite() && r_trial.norm() <= (1.0 - 1e-4 * lambda) * r0) &&
             lambda > settings.min_damping) {
        lambda *= 0.5;
        trial = result.u + lambda * du;
        system.residual(trial, r_trial);
      }
    }
    result.damping.push_back(lambda);
    result.u = trial;
    r = r_trial;
    rnorm = r.lpNorm<Eigen::Infinity>();
    result.residual_norms.push_back(rnorm);
    result.iterations = it + 1;
    if (!std::isfinite(rnorm)) {
      result.message = "residual became non-finite";
      return result;
    }
    // Converged when the residual is at tolerance (relative to the size of the balanced
    // terms) and the last correction is below the step tolerance (relative to |u|).
    const double scale = std::max(1.0, result.u.lpNorm<Eigen::Infinity>());
    const double rtol =
        settings.residual_tolerance * std::max(1.0, system.residual_scale(result.u));
    if (rnorm <= rtol && lambda * dunorm <= settings.step_tolerance * scale) {
      result.converged = true;
      return result;
    }
  }
  result.message = "no convergence in " + std::to_string(settings.max_iterations) + " iterations";
  return result;
}

}  // namespace cont
