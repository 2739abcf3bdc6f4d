#pragma once
// Lewis sections: the two-parameter family of ship-like sections obtained by conformally mapping
// the unit circle (F.M. Lewis, "The inertia of the water surrounding a vibrating ship",
// Trans. SNAME 37, 1929). With the angle theta from the keel (theta = 0) to the waterline
// (theta = pi/2), the starboard contour below the waterline is
//
//   y(theta) = M [(1 + a1) sin(theta) - a3 sin(3 theta)]        half-breadth
//   z(theta) = M [(1 - a1) cos(theta) + a3 cos(3 theta)]        depth below the waterline
//
// so b = M (1 + a1 + a3), d = M (1 - a1 + a3), and the area coefficient is
// sigma = S / (2 b d) = (pi/4) (1 - a1^2 - 3 a3^2) / ((1 + a3)^2 - a1^2).
// Given H0 = b/d and sigma: a1 = (1 + a3)(H0 - 1)/(H0 + 1) and 1 + a3 = (3 + sqrt(9 - 2Q))/Q with
// Q = 3 + (4 sigma/pi)(1 - c^2) + c^2, c = (H0 - 1)/(H0 + 1) (solved here from the area formula;
// the same closed form as in J.M.J. Journee, "Theoretical manual of SEAWAY", TU Delft report
// 1216a, 2001). The map is a valid (non-re-entrant) section when the zeros of its derivative,
// zeta^4 - a1 zeta^2 - 3 a3 = 0, lie inside the unit circle; it is used as a hull section only if
// it also stays within its breadth and draught (0 <= y <= b, z <= d).
//
// Outside the range of valid Lewis forms for its H0, sigma is moved to the nearest valid value
// (between sigma and the ellipse pi/4, which is always valid); LewisSection says so.

#include <vector>

namespace ship {

struct LewisSection {
  double half_breadth = 0.0;      // b [m]
  double draught = 0.0;           // d [m]
  double area_coefficient = 0.0;  // sigma actually used
  double requested_coefficient = 0.0;
  double a1 = 0.0, a3 = 0.0, scale = 0.0;  // M
  bool adjusted = false;                   // sigma was moved into the valid range

  /// Starboard contour from the keel (theta = 0) to the waterline (theta = pi/2), `points`
  /// points equally spaced in theta: (y, depth below the waterline).
  void contour(int points, std::vector<double>& y, std::vector<double>& depth) const;
  double area() const;  // immersed area 2 b d sigma [m^2]
  /// Two-dimensional added mass per unit length [kg/m] in the limits where the section and its
  /// mirror image in the waterline move as one doubled Lewis contour in infinite fluid, which
  /// the mapping coefficients give in closed form: heave at infinite frequency (the free surface
  /// a node of the potential; Lewis 1929), sway at zero frequency (the free surface a rigid
  /// wall; Landweber & de Macagno, J. Ship Res. 1, 1957), the sway added mass of manoeuvring
  /// and low-encounter-frequency slender-body theory:
  ///   heave(inf)  (rho pi / 2) M^2 [(1 + a1)^2 + 3 a3^2],
  ///   sway(0)     (rho pi / 2) M^2 [(1 - a1)^2 + 3 a3^2],
  /// both rho pi R^2 / 2 for the semicircle (checked against the close-fit method,
  /// tests/ship/test_section_hydrodynamics.cpp).
  double heave_added_mass(double water_density) const;
  double sway_added_mass(double water_density) const;
};

/// Lewis coefficients for half-breadth b, draught d and area coefficient sigma = S/(2 b d).
/// b = 0 or d = 0 give a degenerate (zero) section.
LewisSection lewis_section(double half_breadth, double draught, double area_coefficient);

/// True if (a1, a3) map the unit circle onto a simple, non-re-entrant section.
bool lewis_form_is_valid(double a1, double a3);

}  // namespace ship
