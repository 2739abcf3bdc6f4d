#pragma once
// The averaged approximation of the overtaken periodic motion (seed 002 sec. 4.3, after Umeda &
// Vassalos 1996: the model written about the mean motion, the wave forces averaged over an
// encounter): first-order averaging in van der Pol amplitudes of the rotation xi_G/lambda
// (cont/averaging/averaged_rotation.hpp), started from straight running at the calm-water speed.
// Its fixed point is the one-harmonic approximation of the orbit (mean state, first harmonics,
// encounter frequency) and the slow flow's eigenvalues estimate the Floquet multipliers. A second
// method beside the exact collocation orbit of overtaken_motion.hpp: close to it where the
// encounter is fast and the waves small, departing from it towards the broaching threshold,
// where the motion is far from one harmonic (tests/analyses/test_broaching.cpp).

#include "cont/averaging/averaged_rotation.hpp"

namespace ship {
class FourDof;
}

namespace analyses {

/// The averaged overtaken motion at (fn, chi_c = course, steepness). Throws NumericalError if
/// the slow flow's fixed point is not found.
cont::AveragedRotation averaged_overtaken_motion(
    const ship::FourDof& model, double fn, double course, double steepness,
    const cont::AveragedRotationSettings& settings = {});

}  // namespace analyses
