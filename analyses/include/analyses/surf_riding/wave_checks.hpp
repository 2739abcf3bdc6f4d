#pragma once
// Validation of the regular-wave inputs of the surf-riding analyses.
//
// A regular deep-water wave breaks above H/lambda = 1/7 (Michell 1893: 0.142). The SGISC
// surf-riding grid (MSC.1/Circ.1627 2.6, H/lambda = 0.03:0.15:0.0012) nevertheless runs to 0.15:
// its last six steepness values are beyond breaking, where the linear theory is formal and the
// statistical weights of those waves negligible. So a single wave must be below 1/7, while a
// grid may extend to 0.15; its cases at or above 1/7 are computed as the grid prescribes and
// flagged (is_breaking).

#include <string_view>

#include "ship/waves/breaking.hpp"

namespace analyses {

using ship::kBreakingSteepness;
/// The documented range of lambda/L: below 0.2 the wave is shorter than a fifth of the ship and
/// exerts almost no surge force (Fn_cr -> 0); above 10 it is a swell the ship rides as a whole.
inline constexpr double kMinLambdaOverL = 0.2;
inline constexpr double kMaxLambdaOverL = 10.0;
/// Largest steepness of the SGISC surf-riding wave grid.
inline constexpr double kSgiscMaxSteepness = 0.15;

inline bool is_breaking(double steepness) {
  return steepness >= kBreakingSteepness;
}

/// Throws cont::InputError(source, value, reason) unless lambda/L lies in [0.2, 10].
void check_lambda_over_l(double lambda_over_l, std::string_view source);
/// Throws cont::InputError(source, value, reason) unless 0 < H/lambda < 1/7, or, for a value of
/// a grid (in_grid), 0 < H/lambda <= 0.15.
void check_steepness(double steepness, std::string_view source, bool in_grid = false);
/// Both, for one wave of a grid (library entry points accept the SGISC grid).
void check_wave(double lambda_over_l, double steepness, std::string_view source);

}  // namespace analyses
