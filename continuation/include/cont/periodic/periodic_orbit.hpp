#pragma once
// A periodic orbit (or a rotation) in collocation form, with its Floquet multipliers.
//
// Time is rescaled to tau = t / T in [0, 1]. For a rotation (ship overtaken by waves: xi_G/lambda
// advances by one per period) u(1) = u(0) + shift, shift = k * period on the periodic
// coordinates; for an ordinary periodic orbit shift = 0.

#include <limits>

#include "cont/core/types.hpp"
#include "cont/periodic/collocation_mesh.hpp"

namespace cont {

/// Weight of the period in the arclength inner product of orbit families, the same for
/// collocation and shooting so that one ArclengthSettings traces a family alike with both (the
/// state is measured in L2 over tau in [0, 1], the parameters with weight 1). AUTO gives the
/// period weight 0; a small positive weight keeps the metric definite while letting the period
/// grow fast near homoclinic limits.
inline constexpr double kPeriodArclengthWeight = 0.01;

struct FloquetMultipliers {
  CVec values;        // sorted by decreasing modulus (inf where the modulus overflows)
  Vec log_modulus;    // ln |mu| of each, finite even where values overflow
  int unstable = -1;  // multipliers with |mu| > 1, the trivial one excluded
  double trivial_error = std::numeric_limits<double>::quiet_NaN();  // |mu_trivial - 1|
                                                                    // (autonomous orbits)
  bool autonomous = true;
};

struct PeriodicOrbit {
  CollocationMesh mesh{1, 1};
  Mat values;         // n x mesh.points(): u at the representation points
  double period = 0;  // T
  Vec parameters;     // full parameter vector
  Vec shift;          // u(1) - u(0)
  FloquetMultipliers floquet;

  int dim() const { return static_cast<int>(values.rows()); }
  /// u(tau) by the collocation polynomial of the interval containing tau (tau in [0, 1]).
  Vec operator()(double tau) const;
  /// max over representation points of |u_i - u_i(0)| per component, the orbit's amplitude
  /// (for rotations: of u minus the linear drift tau * shift).
  Vec amplitude() const;
  /// The orbit on a new mesh (interpolated).
  PeriodicOrbit remeshed(const CollocationMesh& mesh) const;
};

}  // namespace cont
