#pragma once
// The bifurcation diagram of a ship's periodic motion in waves against the wave steepness or
// the heading (seed 000's bifurcation sequences; issue 7 sec. 4, `capsize bifurcation`): the
// periodic motion of the ship overtaken by the waves (a rotation in xi_G/lambda, one wave
// passage per period) is continued in the parameter with its Floquet multipliers
// (cont::continue_periodic_orbits); at every period doubling the doubled family is switched to
// (cont::switch_at_period_doubling) and continued in turn, up to `max_branches` families. The
// Poincare section is the wave passage: the state each time G passes the crest the orbit starts
// on (xi_G/lambda = x_0 - k, k = 0, ..., m - 1 for an orbit over m waves), so a period-1 orbit
// gives one point per parameter value, a doubled one two (roll alternating to port and
// starboard from one wave to the next at chi_c = 0, where the doubling breaks the mirror
// symmetry).
//
// Why a family ends (Branch::stop_reason): the parameter bound, the period bound (the motion
// approaches the broaching threshold, where it ends on the heteroclinic cycle and the ship is
// captured: surf-riding or broaching, and capsize where the chart says broaching), or a fold
// (the motion ceases to exist: a jump, in the time domain often to capsize).

#include <string>
#include <vector>

#include "cont/periodic/orbit_continuation.hpp"

namespace ship {
class FourDof;
class SixDof;
}  // namespace ship

namespace analyses {

struct OvertakenBifurcationSettings {
  cont::CollocationMesh mesh{40, 4};
  int max_orbits = 300;            // per family
  int max_branches = 3;            // families: the first and those switched to at PDs
  double max_period_waves = 60.0;  // stop a family when T exceeds this many encounter periods
  double initial_step = 1e-3;
  double max_step = 0.02;
};

/// One point of the Poincare section: the state at a wave passage of one orbit.
struct WavePassage {
  int family = 0;          // index into OvertakenBifurcationDiagram::families
  std::size_t orbit = 0;   // index into that family's orbits
  double parameter = 0.0;  // the continued parameter's value
  int passage = 0;         // k = 0 .. m - 1
  cont::Vec x;             // the state there
  bool stable = false;     // the orbit's (no multiplier outside the unit circle)
};

struct OvertakenBifurcationDiagram {
  int parameter = 0;                        // FourDof::kSteepness or FourDof::kCourse
  std::vector<cont::OrbitBranch> families;  // [0] from the start orbit, then PD switches
  std::vector<int> parent;                  // family each was switched from (-1: none)
  std::vector<WavePassage> section;
  std::string start_method;  // how the first orbit was found
};

/// The diagram at (fn, course, steepness) of `model` with parameter `parameter`
/// (FourDof::kSteepness or FourDof::kCourse) continued from `from` to `to` (the start point's
/// value is `from`: p[parameter] = from). Throws cont::InputError for a bad parameter or range,
/// cont::NumericalError if no start orbit is found.
OvertakenBifurcationDiagram overtaken_bifurcation_diagram(
    const ship::FourDof& model, double fn, double course, double steepness, int parameter,
    double from, double to, const OvertakenBifurcationSettings& settings = {});

/// The same for the 6-DOF model (its start: overtaken_orbit of overtaken_motion.hpp; the
/// parameter indices are FourDof's).
OvertakenBifurcationDiagram overtaken_bifurcation_diagram(
    const ship::SixDof& model, double fn, double course, double steepness, int parameter,
    double from, double to, const OvertakenBifurcationSettings& settings = {});

/// The wave passages of one orbit (xi_G/lambda = u(0) - k), k = 0 .. m - 1 with m = -shift.
std::vector<cont::Vec> wave_passages(const cont::PeriodicOrbit& orbit, int position_index);

}  // namespace analyses
