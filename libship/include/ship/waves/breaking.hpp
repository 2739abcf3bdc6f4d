#pragma once
// The steepness at which a regular deep-water wave breaks: every check of H/lambda uses this one
// constant.

namespace ship {

/// Deep-water breaking limit of the wave steepness H/lambda, 1/7 (Michell 1893: 0.142).
inline constexpr double kBreakingSteepness = 1.0 / 7.0;

}  // namespace ship
