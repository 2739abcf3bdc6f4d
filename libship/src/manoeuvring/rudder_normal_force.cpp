#include "ship/manoeuvring/rudder_normal_force.hpp"

#include <cmath>

namespace ship {

double fujii_normal_force_slope(double aspect_ratio) {
  return 6.13 * aspect_ratio / (aspect_ratio + 2.25);
}

double rudder_normal_force(double rho, double area, double aspect_ratio, double u_r,
                           double alpha_r) {
  return 0.5 * rho * area * u_r * u_r * fujii_normal_force_slope(aspect_ratio) * std::sin(alpha_r);
}

}  // namespace ship
