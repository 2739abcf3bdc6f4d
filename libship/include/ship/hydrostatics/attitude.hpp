#pragma once
// The position of a floating ship relative to the calm-water plane, and its frames.
//
// Body axes (DESIGN.md): origin at G, x forward, y starboard, z down. A hull point of the
// geometry frame (x from midship, y, h above keel; hull/hull_geometry.hpp) has body coordinates
// r_b = (x - LCG, y, KG - h).
// Horizontal frame (seed 001, Ayaz, Vassalos & Spyrou 2006, section 2.1): origin at G, x_h the
// horizontal projection of the ship's x axis, y_h horizontal to starboard, z_h vertically down.
// r_h = R r_b with R = R_y(theta) R_x(phi) (seed 001 eq. 4): heel phi about the body x axis
// (+ starboard down), then trim theta about the horizontal y_h axis (+ bow up).
// The depth of a point below the calm-water plane is Z = heave + (R r_b)_z, heave being the
// depth of G below that plane (negative when G is above the water).

#include <Eigen/Dense>
#include <cmath>

namespace ship {

struct Attitude {
  double heave = 0.0;  // depth of G below the calm-water plane [m], z down
  double heel = 0.0;   // phi [rad], + starboard down
  double trim = 0.0;   // theta [rad], + bow up
};

/// Body to horizontal frame, R = R_y(theta) R_x(phi).
inline Eigen::Matrix3d attitude_rotation(double heel, double trim) {
  const double cp = std::cos(heel), sp = std::sin(heel), ct = std::cos(trim), st = std::sin(trim);
  Eigen::Matrix3d r;
  r << ct, st * sp, st * cp,  //
      0.0, cp, -sp,           //
      -st, ct * sp, ct * cp;
  return r;
}

/// Mass and centre of gravity of the loaded ship.
struct Loading {
  double mass = 0.0;  // displacement [kg]
  double lcg = 0.0;   // x of G [m from midship, + forward]
  double kg = 0.0;    // height of G above the keel [m]
};

/// Force and moment about G in the horizontal frame (x_h forward, y_h starboard, z_h down):
/// moment components are the roll (about x_h), pitch (about y_h, + bow up) and yaw moments.
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // [N m]
};

}  // namespace ship
