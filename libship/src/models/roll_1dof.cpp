#include "ship/models/roll_1dof.hpp"

namespace ship {

cont::Parameters roll_parameters(const RollCoefficients& c) {
  return cont::Parameters(
      {{"tuning", 1.0, "-", "tuning ratio w_e / (2 omega) (1: roll period = 2 encounter periods)"},
       {"gm_variation", c.gm_variation, "-", "amplitude M of the GM variation GM(t)/GM - 1"},
       {"gz_cubic", c.gz_cubic, "1/rad^2", "cubic coefficient beta of GZ = GM (phi + beta phi^3)"},
       {"damping", c.damping, "1/s", "linear roll damping alpha (= a omega / pi)"},
       {"quadratic_damping", c.quadratic_damping, "1/rad",
        "quadratic roll damping c2 of c2 phi'|phi'| (= 3 b / 4)"},
       {"roll_excitation", 0.0, "rad",
        "wave-slope roll excitation zeta_w k gamma sin(chi) (0 in following and head seas)"},
       {"natural_frequency", c.natural_frequency, "rad/s",
        "natural roll frequency omega = 2 pi / T_phi"}});
}

Roll1Dof::Roll1Dof(const RollCoefficients& coefficients)
    : coefficients_(coefficients), parameters_(roll_parameters(coefficients)) {}

}  // namespace ship
