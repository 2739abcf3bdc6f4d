#include "cont/integrate/settings.hpp"

#include <cmath>

#include "cont/core/errors.hpp"

namespace cont {
namespace {

constexpr const char* kSettingsSource = "integrator settings";

void require(bool ok, const char* key, const std::string& reason) {
  if (!ok) throw InputError(kSettingsSource, key, reason);
}

}  // namespace

void IntegratorSettings::validate(int n) const {
  require(std::isfinite(rtol) && rtol >= 0.0 && rtol < 1.0, "rtol", "must be in [0, 1)");
  if (atol_components.size() > 0) {
    require(atol_components.size() == n, "atol_components",
            "has " + std::to_string(atol_components.size()) + " entries, the system has " +
                std::to_string(n) + " states");
    require(atol_components.allFinite() && atol_components.minCoeff() >= 0.0, "atol_components",
            "must be finite and >= 0");
    require(rtol > 0.0 || atol_components.minCoeff() > 0.0, "atol_components",
            "a component with atol = 0 and rtol = 0 has no error control");
  } else {
    require(std::isfinite(atol) && atol >= 0.0, "atol", "must be finite and >= 0");
    require(rtol > 0.0 || atol > 0.0, "atol", "rtol and atol cannot both be zero");
  }
  require(std::isfinite(initial_step) && initial_step >= 0.0, "initial_step",
          "must be >= 0 (0: estimated)");
  require(std::isfinite(max_step) && max_step >= 0.0, "max_step", "must be >= 0 (0: no bound)");
  require(std::isfinite(min_step) && min_step >= 0.0, "min_step", "must be >= 0 (0: no bound)");
  require(max_step == 0.0 || min_step <= max_step, "min_step", "exceeds max_step");
  const int order_cap = method == IntegrationMethod::BDF ? 5 : 12;
  require(max_order >= 0 && max_order <= order_cap, "max_order",
          "must be in [0, " + std::to_string(order_cap) + "] for " + to_string(method));
  require(step_budget > 0, "step_budget", "must be positive");
  require(sparse_min_dim >= 1, "sparse_min_dim", "must be positive");
}

std::string to_string(IntegrationMethod method) {
  return method == IntegrationMethod::BDF ? "BDF" : "Adams";
}

}  // namespace cont
