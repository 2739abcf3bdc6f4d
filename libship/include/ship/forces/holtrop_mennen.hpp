#pragma once
// Calm-water resistance of a displacement ship by the statistical method of Holtrop & Mennen,
// in the revised form of Holtrop (1984):
//   J. Holtrop, G.G.J. Mennen, "An approximate power prediction method", International
//     Shipbuilding Progress 29 (335), 1982, 166-170;
//   J. Holtrop, "A statistical re-analysis of resistance and propulsion data", International
//     Shipbuilding Progress 31 (363), 1984, 272-276.
//
//   R = R_F (1 + k1) + R_APP + R_W + R_B + R_TR + R_A
//
// R_F by the ITTC-1957 line; the form factor 1 + k1, the wetted surface S and the half angle of
// entrance i_E by Holtrop's regressions (unless given); the wave resistance R_W by the 1984
// formulas R_W-A (Fn < 0.40), R_W-B (Fn > 0.55) and the linear interpolation between them;
// bulb R_B, immersed transom R_TR and correlation allowance R_A (C_A of the 1982 paper).
// lcb is in per cent of L forward of 0.5 L (negative aft), as in the papers.
//
// Tested against the papers' worked examples (tests/ship/test_holtrop_mennen.cpp). The
// regression data cover ordinary displacement hulls; for other forms the result is an estimate.

#include <optional>

namespace ship {

struct HoltropMennenHull {
  double length = 0.0;                   // L, waterline length [m]
  double breadth = 0.0;                  // B [m]
  double draught_fore = 0.0;             // T_F [m]
  double draught_aft = 0.0;              // T_A [m]
  double volume = 0.0;                   // displacement volume [m^3]
  double lcb_percent = 0.0;              // lcb [% L forward of 0.5 L]
  double midship_coefficient = 0.0;      // C_M
  double waterplane_coefficient = 0.0;   // C_WP
  double bulb_area = 0.0;                // A_BT, transverse bulb area [m^2]
  double bulb_centre_height = 0.0;       // h_B, centre of A_BT above keel [m]
  double transom_area = 0.0;             // A_T, immersed transom area at rest [m^2]
  double stern_shape = 0.0;              // C_stern: -25 pram with gondola, -10 V, 0 normal, 10 U
  double appendage_area = 0.0;           // S_APP, wetted area of appendages [m^2]
  double appendage_form_factor = 1.0;    // (1 + k2)_eq
  std::optional<double> wetted_surface;  // S [m^2]; Holtrop's regression if absent
  std::optional<double> entrance_half_angle_deg;  // i_E [deg]; Holtrop's regression if absent
};

/// The speed-independent quantities of the method (named as in the papers).
struct HoltropMennenCoefficients {
  double draught = 0.0;                  // T = (T_F + T_A)/2
  double block = 0.0;                    // C_B
  double prismatic = 0.0;                // C_P
  double length_of_run = 0.0;            // L_R
  double wetted_surface = 0.0;           // S
  double entrance_half_angle_deg = 0.0;  // i_E
  double form_factor = 0.0;              // 1 + k1 (1984 regression)
  double c1 = 0, c2 = 0, c3 = 0, c5 = 0, c7 = 0, c15 = 0, c16 = 0, c17 = 0;
  double m1 = 0, m3 = 0, lambda = 0;
  double correlation_allowance = 0.0;  // C_A
};

/// Components at one speed [N].
struct HoltropMennenResistance {
  double froude_number = 0.0;
  double friction_coefficient = 0.0;  // C_F (ITTC-1957)
  double friction = 0.0;              // R_F (without the form factor)
  double appendage = 0.0;             // R_APP
  double wave = 0.0;                  // R_W
  double bulb = 0.0;                  // R_B
  double transom = 0.0;               // R_TR
  double correlation = 0.0;           // R_A
  double total = 0.0;                 // R_F (1 + k1) + R_APP + R_W + R_B + R_TR + R_A
};

class HoltropMennen {
 public:
  HoltropMennen(const HoltropMennenHull& hull, double water_density, double kinematic_viscosity);

  const HoltropMennenHull& hull() const { return hull_; }
  const HoltropMennenCoefficients& coefficients() const { return c_; }
  /// All components at speed u > 0 [m/s] (zero at u = 0).
  HoltropMennenResistance resistance(double speed) const;
  /// R_W by the 1984 formulas at Froude number fn > 0 [N].
  double wave_resistance(double froude_number) const;
  /// Viscous resistance coefficient C_V = (1 + k1) C_F + C_A at speed u (enters the wake).
  double viscous_resistance_coefficient(double speed) const;

 private:
  double wave_resistance_a(double fn) const;  // R_W-A (Fn <= 0.40)
  double wave_resistance_b(double fn) const;  // R_W-B (Fn >= 0.55)

  HoltropMennenHull hull_;
  double rho_, nu_;
  HoltropMennenCoefficients c_;
};

/// Upper end of Holtrop & Mennen's (1982, table 1) range for ships of this prismatic
/// coefficient: Fn 0.45 for C_P <= 0.67 (container ships), 0.30 at C_P 0.75 (cargo liners), 0.24
/// from C_P 0.85 on (tankers and bulk carriers), linear in C_P in between so that the range does
/// not jump with C_P.
double holtrop_mennen_max_froude_number(double prismatic);

/// Upper end of a smooth fit of Holtrop-Mennen's total resistance: the range above, ended at
/// Fn 0.40 where R_W-A gives way to the interpolation towards R_W-B (dR/du jumps there, by a factor
/// of about 5 for C_P ~ 0.55, which no low-degree polynomial follows).
double holtrop_mennen_fit_froude_number(double prismatic);

}  // namespace ship
