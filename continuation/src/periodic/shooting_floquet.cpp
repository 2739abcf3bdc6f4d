#include "cont/periodic/shooting_floquet.hpp"

#include "cont/periodic/floquet.hpp"

namespace cont {

FloquetMultipliers monodromy_product_multipliers(const std::vector<Mat>& factors, bool autonomous,
                                                 ShootingFloquetMethod method) {
  if (method == ShootingFloquetMethod::PeriodicSchur) {
    CVec values;
    Vec log_modulus;
    periodic_schur_multipliers(factors, values, log_modulus);
    return classify_multipliers(values, autonomous, log_modulus);
  }
  Mat product = factors.front();
  for (std::size_t k = 1; k < factors.size(); ++k) product = factors[k] * product;
  Eigen::EigenSolver<Mat> eig(product, false);
  return classify_multipliers(eig.eigenvalues(), autonomous);
}

FloquetMultipliers shooting_multipliers(const MultipleShootingProblem& problem, const Vec& u) {
  return shooting_multipliers(problem, u, problem.settings().floquet);
}

FloquetMultipliers shooting_multipliers(const MultipleShootingProblem& problem, const Vec& u,
                                        ShootingFloquetMethod method) {
  const std::vector<SegmentFlow> flows = problem.segment_flows(u);
  std::vector<Mat> factors;
  factors.reserve(flows.size());
  for (const SegmentFlow& s : flows) factors.push_back(s.monodromy);
  return monodromy_product_multipliers(factors, problem.autonomous(), method);
}

}  // namespace cont
