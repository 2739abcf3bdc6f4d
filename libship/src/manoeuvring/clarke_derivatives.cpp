#include "ship/manoeuvring/clarke_derivatives.hpp"

#include "ship/waves/regular_wave.hpp"

namespace ship {

LinearManoeuvringDerivatives clarke_linear_derivatives(double L, double B, double T, double cb) {
  const double f = -kPi * (T / L) * (T / L), bt = B / T, bl = B / L, tl = T / L;
  LinearManoeuvringDerivatives d;
  d.y_v = f * (1.0 + 0.40 * cb * bt);
  d.y_r = f * (-0.5 + 2.2 * bl - 0.080 * bt);
  d.n_v = f * (0.5 + 2.4 * tl);
  d.n_r = f * (0.25 + 0.039 * bt - 0.56 * bl);
  d.y_vdot = f * (1.0 + 0.16 * cb * bt - 5.1 * bl * bl);
  d.y_rdot = f * (0.67 * bl - 0.0033 * bt * bt);
  d.n_vdot = f * (1.1 * bl - 0.041 * bt);
  d.n_rdot = f * (1.0 / 12.0 + 0.017 * cb * bt - 0.33 * bl);
  return d;
}

}  // namespace ship
