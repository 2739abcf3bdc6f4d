#pragma once
// Mathematical constants of libship, defined once (SI units and radians inside; degrees only
// at the edges, converted with kDeg).

#include <numbers>

namespace ship {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;  // radians per degree

}  // namespace ship
