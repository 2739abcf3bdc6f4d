#pragma once
// Linear manoeuvring derivatives estimated from the principal dimensions by the regressions of
// D. Clarke, P. Gedling & G. Hine, "The application of manoeuvring criteria in hull design using
// linear theory", Trans. RINA 125 (1983) 45-68 (as reproduced in T.I. Fossen, "Handbook of Marine
// Craft Hydrodynamics and Motion Control", 2011, sec. 6.4; recalled, not checked against the
// paper). With T the draught and C_b the block coefficient, in the prime system (forces over
// (rho/2) L^2 U^2, moments over (rho/2) L^3 U^2, v' = v/U, r' = r L/U):
//
//   Y_v'    = -pi (T/L)^2 (1 + 0.40 C_b B/T)
//   Y_r'    = -pi (T/L)^2 (-1/2 + 2.2 B/L - 0.080 B/T)
//   N_v'    = -pi (T/L)^2 (1/2 + 2.4 T/L)
//   N_r'    = -pi (T/L)^2 (1/4 + 0.039 B/T - 0.56 B/L)
//   Y_vdot' = -pi (T/L)^2 (1 + 0.16 C_b B/T - 5.1 (B/L)^2)
//   Y_rdot' = -pi (T/L)^2 (0.67 B/L - 0.0033 (B/T)^2)
//   N_vdot' = -pi (T/L)^2 (1.1 B/L - 0.041 B/T)
//   N_rdot' = -pi (T/L)^2 (1/12 + 0.017 C_b B/T - 0.33 B/L)
//
// so the sway added mass is m_y = -Y_vdot' (rho/2) L^3 and the yaw added moment of inertia
// J_z = -N_rdot' (rho/2) L^5. The leading factor pi (T/L)^2 is slender-body theory's
// (flat-plate) value; the regressions fit captive-model data of conventional hulls.

namespace ship {

struct LinearManoeuvringDerivatives {
  double y_v = 0.0, y_r = 0.0, n_v = 0.0, n_r = 0.0;              // damping, prime
  double y_vdot = 0.0, y_rdot = 0.0, n_vdot = 0.0, n_rdot = 0.0;  // added mass, prime
};

/// Clarke et al. (1983) for length L, breadth B, mean draught T [m] and block coefficient C_b.
LinearManoeuvringDerivatives clarke_linear_derivatives(double length, double breadth,
                                                       double draught, double block_coefficient);

}  // namespace ship
