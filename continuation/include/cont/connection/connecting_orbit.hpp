#pragma once
// A connecting orbit truncated to a finite interval, in collocation form.
//
// The orbit x(t) leaves the source equilibrium x0* along its one-dimensional unstable manifold
// and approaches the target equilibrium x1* along its stable manifold; on the truncated
// interval t in [0, T] it is represented as x(tau), tau = t / T in [0, 1], by its values at the
// representation points of a CollocationMesh (collocation_mesh.hpp).
//
// Kinds of connection (the `shift` member):
// - shifted (shift given): x1* = x0* + shift. shift = 0 is a homoclinic orbit (Lorenz); a shift
//   by whole periods of periodic coordinates is the connection of a saddle to its own copy one
//   period on (the pendulum's saddle at x and x + 2 pi; the surf-riding crest saddle at xi and
//   xi - lambda), homoclinic on the cylinder, heteroclinic on its lift;
// - heteroclinic (shift empty): x1* is a separate equilibrium, an unknown of its own.

#include "cont/core/types.hpp"
#include "cont/periodic/collocation_mesh.hpp"

namespace cont {

struct ConnectingOrbit {
  CollocationMesh mesh{1, 1};
  Mat values;      // n x mesh.points()
  double T = 0.0;  // length of the truncated time interval
  Vec parameters;  // full parameter vector
  Vec source;      // x0*
  Vec target;      // x1* (= source + shift for shifted connections)
  Vec shift;       // empty: heteroclinic to a separate equilibrium

  int dim() const { return static_cast<int>(values.rows()); }
  bool shifted() const { return shift.size() > 0; }
  /// x(tau) by the collocation polynomial of the interval containing tau (clamped to [0, 1]).
  Vec operator()(double tau) const;
  Vec start() const { return values.col(0); }
  Vec end() const { return values.col(values.cols() - 1); }
  /// The same orbit on another mesh (interpolated).
  ConnectingOrbit remeshed(const CollocationMesh& mesh) const;
};

}  // namespace cont
