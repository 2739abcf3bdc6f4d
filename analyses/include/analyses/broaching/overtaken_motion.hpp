#pragma once
// The overtaken periodic motion of the surge-sway-yaw-roll model (seed 002 sec. 4.3): below the
// broaching threshold the waves overtake the ship one after another and its motion is periodic
// in the wave frame, a rotation (xi_G/lambda falls by one per period, the encounter period).
// It is started from its averaged approximation (averaged_overtaken_motion.hpp; or, where that
// fails, from a time-domain run, cont::periodic_orbit_from_simulation), converged by collocation
// with its exact Floquet multipliers (periodic Schur), and continued in Fn towards the threshold
// (cont::continue_periodic_orbits), where its period grows without bound: the family ends on the
// heteroclinic cycle of the crest saddle. Folds of cycles, period doublings and Neimark-Sacker
// points on the way are located: where the overtaken motion loses stability.

#include <string>

#include "cont/periodic/orbit_continuation.hpp"

namespace ship {
class FourDof;
class SixDof;
}  // namespace ship

namespace analyses {

struct OvertakenMotionSettings {
  double max_period_waves = 60.0;  // stop the family when T exceeds this many lambda/(c - u0)
  int max_orbits = 400;
  cont::CollocationMesh mesh{60, 4};
};

struct OvertakenMotion {
  cont::PeriodicOrbit start;  // at the first Fn
  std::string start_method;   // how it was found (averaged approximation or time-domain run)
  cont::OrbitBranch family;   // continued in Fn (increasing, towards the threshold)
};

/// The overtaken orbit alone at (fn, chi_c = course, steepness) on `mesh`, with its Floquet
/// multipliers: the start of overtaken_motion (method: how it was found). Throws NumericalError
/// if neither way finds it (e.g. the ship is captured: fn above the threshold).
cont::PeriodicOrbit overtaken_orbit(const ship::FourDof& model, double fn, double course,
                                    double steepness, const cont::CollocationMesh& mesh,
                                    std::string* method = nullptr);

/// The same for the 6-DOF model: the reduced model's overtaken orbit (model.manoeuvring()),
/// lifted with heave and trim at their calm-water values and no memory, corrected by
/// collocation in the whole state (the vertical motion is a damped forced response); where that
/// fails, the time-domain run of the 6-DOF model from the lifted start.
cont::PeriodicOrbit overtaken_orbit(const ship::SixDof& model, double fn, double course,
                                    double steepness, const cont::CollocationMesh& mesh,
                                    std::string* method = nullptr);

/// The overtaken motion at (fn, chi_c = course, steepness), from the run started at the crest
/// with the calm-water speed, continued in Fn up to fn_max. Throws NumericalError if the run
/// does not settle on a rotation (e.g. it is captured: fn above the threshold).
OvertakenMotion overtaken_motion(const ship::FourDof& model, double fn, double course,
                                 double steepness, double fn_max,
                                 const OvertakenMotionSettings& settings = {});

}  // namespace analyses
