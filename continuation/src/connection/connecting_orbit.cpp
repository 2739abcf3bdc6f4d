#include "cont/connection/connecting_orbit.hpp"

#include <algorithm>

namespace cont {

Vec ConnectingOrbit::operator()(double tau) const {
  tau = std::clamp(tau, 0.0, 1.0);
  double s = 0.0;
  const int j = mesh.locate(tau, s);
  Vec l;
  mesh.lagrange(s, l);
  const int m = mesh.degree();
  return values.middleCols(j * m, m + 1) * l;
}

ConnectingOrbit ConnectingOrbit::remeshed(const CollocationMesh& new_mesh) const {
  ConnectingOrbit o = *this;
  o.mesh = new_mesh;
  o.values.resize(dim(), new_mesh.points());
  for (int k = 0; k < new_mesh.points(); ++k) o.values.col(k) = (*this)(new_mesh.time(k));
  return o;
}

}  // namespace cont
