#pragma once
// Rudder normal force, Fujii's formula (H. Fujii & T. Tsuda, "Experimental researches on rudder
// performance (2)", J. Zosen Kiokai 110, 1961; the form used by the MMG model and by Son & Nomoto
// 1982, e.g. cybergalactic/MSS container.m):
//
//   F_N = (rho/2) A_R U_R^2 f_alpha sin(alpha_R),   f_alpha = 6.13 Lambda / (Lambda + 2.25),
//
// with A_R the rudder area, Lambda its aspect ratio (span^2 / area), U_R the inflow speed and
// alpha_R the effective angle of attack. f_alpha [1/rad] is the lift-curve slope; it tends to
// 6.13 (close to the 2 pi of thin-aerofoil theory) as Lambda -> infinity.

namespace ship {

/// f_alpha = 6.13 Lambda / (Lambda + 2.25) [1/rad] for aspect ratio Lambda > 0.
double fujii_normal_force_slope(double aspect_ratio);

/// F_N [N] for density rho, area A_R, aspect ratio, inflow speed U_R and angle alpha_R [rad].
double rudder_normal_force(double water_density, double area, double aspect_ratio,
                           double inflow_speed, double angle_of_attack);

}  // namespace ship
