#include "analyses/surf_riding/wave_checks.hpp"

#include <cmath>
#include <string>

#include "analyses/io/csv.hpp"
#include "cont/core/errors.hpp"

namespace analyses {

void check_lambda_over_l(double lambda_over_l, std::string_view source) {
  if (!(lambda_over_l >= kMinLambdaOverL && lambda_over_l <= kMaxLambdaOverL))
    throw cont::InputError(std::string(source), format_number(lambda_over_l),
                           "wavelength to ship length ratio lambda/L must lie in [" +
                               format_number(kMinLambdaOverL) + ", " +
                               format_number(kMaxLambdaOverL) + "]");
}

void check_steepness(double steepness, std::string_view source, bool in_grid) {
  const std::string key = format_number(steepness);
  if (!(std::isfinite(steepness) && steepness > 0.0))
    throw cont::InputError(std::string(source), key, "wave steepness H/lambda must be > 0");
  if (!in_grid && !(steepness < kBreakingSteepness))
    throw cont::InputError(std::string(source), key,
                           "wave steepness H/lambda must be below the breaking limit 1/7 = 0.1429 "
                           "(a grid may extend to 0.15, the end of the SGISC wave grid)");
  if (in_grid && !(steepness <= kSgiscMaxSteepness))
    throw cont::InputError(std::string(source), key,
                           "wave steepness H/lambda is above the breaking limit 1/7 = 0.1429 and "
                           "beyond 0.15, the end of the SGISC wave grid");
}

void check_wave(double lambda_over_l, double steepness, std::string_view source) {
  check_lambda_over_l(lambda_over_l, source);
  check_steepness(steepness, source, true);
}

}  // namespace analyses
