#pragma once
// Writers for families of periodic orbits (cont::OrbitBranch). The family's summary rows and
// special points go through branch_writer (period and amplitude are its extra columns, the
// Floquet multipliers its eigenvalues); this file adds
//   multipliers.csv  one row per orbit: index, parameter, period, trivial-multiplier error, and
//                    modulus, argument and ln|mu| of every multiplier (by decreasing modulus)
//   profiles.csv     sampled orbits: orbit index, parameter, period, tau, t, state components

#include <filesystem>

#include "cont/periodic/orbit_continuation.hpp"

namespace analyses {

void write_multipliers_csv(const cont::OrbitBranch& family, const std::filesystem::path& file);

/// Every `stride`-th orbit (and every special one), sampled at `samples` equally spaced tau.
void write_orbit_profiles_csv(const cont::OrbitBranch& family, const std::filesystem::path& file,
                              int stride, int samples = 101);

}  // namespace analyses
