#include "ship/hydro/free_surface_green.hpp"

#include <cmath>

#include "ship/hydro/exponential_integral.hpp"
#include "ship/math/constants.hpp"

namespace ship {

namespace {}

GreenValue free_surface_green_regular(double y, double z, double eta, double zeta, double nu) {
  using cd = std::complex<double>;
  const double x = z + zeta;
  const double dy = y - eta;
  const double s = dy >= 0.0 ? 1.0 : -1.0;  // d|y - eta|/dy
  const double Y = std::abs(dy);
  const cd w(nu * x, nu * Y);  // imaginary part >= +0: the upper side of the cut at Y = 0
  const cd f = scaled_e1_plus_log(w);
  const cd ee1 = f - std::log(w);  // e^w E1(w), for the gradient (log-singular at w = 0)
  const double decay = std::exp(nu * x);
  const double c = std::cos(nu * Y), sn = std::sin(nu * Y);
  const cd wave(2.0 * kPi * decay * sn, 2.0 * kPi * decay * c);  // 2 pi e^{nu x}(sin + i cos)
  GreenValue g;
  g.value = -2.0 * f.real() + 2.0 * std::log(nu) + wave;
  // d/dx of the wave terms is nu (wave); d/dY is 2 pi nu e^{nu x} (cos - i sin).
  const cd wave_dY(2.0 * kPi * nu * decay * c, -2.0 * kPi * nu * decay * sn);
  g.dz = -2.0 * (nu * ee1).real() + nu * wave;
  g.dy = s * (-2.0 * (cd(0.0, nu) * ee1).real() + wave_dY);
  return g;
}

GreenValue free_surface_green(double y, double z, double eta, double zeta, double nu) {
  GreenValue g = free_surface_green_regular(y, z, eta, zeta, nu);
  const double dy = y - eta, dz = z - zeta, dz2 = z + zeta;
  const double r2 = dy * dy + dz * dz, r2i = dy * dy + dz2 * dz2;
  g.value += 0.5 * std::log(r2) + 0.5 * std::log(r2i);
  g.dy += dy / r2 + dy / r2i;
  g.dz += dz / r2 + dz2 / r2i;
  return g;
}

}  // namespace ship
