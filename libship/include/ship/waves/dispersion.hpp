#pragma once
// Linear dispersion relation of water waves, omega^2 = g k tanh(k h), in deep water
// (h = infinity: omega^2 = g k) and at finite depth h.
//
// wave_number() solves it for k by Newton's method from the explicit approximation of
// J.D. Fenton & W.D. McKee, "On calculating the lengths of water waves", Coastal Engineering 14
// (1990) 499-513: k h = (omega^2 h/g) coth((omega sqrt(h/g))^(3/2))^(2/3) (error < 1.5 %), which
// Newton refines to rounding in two or three steps.

#include <limits>

namespace ship {

inline constexpr double kDeepWater = std::numeric_limits<double>::infinity();

/// omega [rad/s] of wave number k [1/m] at depth h [m] (h = kDeepWater: deep water).
double dispersion_frequency(double wave_number, double depth = kDeepWater);

/// k [1/m] of frequency omega [rad/s] at depth h [m]; omega > 0, h > 0.
double dispersion_wave_number(double frequency, double depth = kDeepWater);

/// Group velocity d omega / dk [m/s].
double group_velocity(double wave_number, double depth = kDeepWater);

}  // namespace ship
