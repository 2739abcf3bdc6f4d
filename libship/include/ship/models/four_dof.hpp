#pragma once
// Surge-sway-yaw-roll model of a ship running in regular following and quartering waves with a
// course-keeping autopilot (seed 002 eqs. 3.1-3.3, the MMG-type model of Umeda & Vassalos 1996 /
// Umeda 1999; its explicit form in the seed-002 digest section 4.1 is [BG-UNVERIFIED] and was
// checked here term by term against rigid-body mechanics, see the notes below), written in the
// wave-fixed frame as an autonomous system:
//
//   d xi_G/dt = u cos chi - v sin chi - c
//   (m + m_x) du/dt = T(u; n) - R(u) + X_w + (m + m_y) v r + X_H + X_R
//   (m + m_y) dv/dt = -(m + m_x) u r + Y_H + Y_R + Y_w
//   d chi/dt = r
//   (I_zz + J_zz) dr/dt = N_H + N_R + N_w
//   d phi/dt = p
//   (I_xx + J_xx) dp/dt = K_H + K_R + K_w + m_x z_H u r - W GZ(phi) + K_damp
//   T_E d delta/dt = sat(-K_P (chi - chi_c) - K_D r) - delta        (autopilot variant)
//
// Sign conventions (seed 002 section 3; DESIGN.md): wave-fixed origin at a trough, xi in the
// direction of wave travel, moving with the celerity c; body axes at G, x forward, y starboard,
// z down; u, v the body velocities of G; chi the heading from the wave direction, positive to
// starboard (chi = 0 following sea), r = d chi/dt; phi > 0 starboard side down, p = d phi/dt;
// delta > 0 turns the ship to starboard (a stern rudder then pushes the stern to port: Y_R < 0,
// N_R > 0); chi_c the autopilot course, same convention as chi. A point (x, y) of the ship is at
// xi = xi_G + x cos chi - y sin chi on the wave.
//
// Terms (every force in N, every moment in N m about G):
// - T, R: propeller thrust (ThrustPolynomial, thrust deduction and wake included) and calm-water
//   resistance of the ship file, exactly as ship::Surge1Dof; the propeller rate n is that of the
//   nominal Froude number fn in calm water (propulsion/calm_water_speed.hpp).
// - Virtual inertia: diagonal, m + m_x, m + m_y, I_zz + J_zz, I_xx + J_xx
// (definition/dynamics.hpp).
//   The terms (m + m_y) v r and -(m + m_x) u r are the rigid-body and added-mass (Munk) centripetal
//   terms of the body-axis equations (MMG standard, Yasukawa & Yoshimura 2015 eq. 1; MSS
//   container.m has the same two). The digest's form omits (m + m_y) v r in surge; that is an
//   omission of the digest, the term is kinematics. The sway-roll added-mass coupling of
//   Son & Nomoto (m_y l_y, m_y alpha_y) is not in the ship file and not modelled.
// - m_x z_H u r: the added-mass part -m_x u r of the sway inertial force acts at the centre of
//   lateral pressure z_H below G, not at G (digest 4.1; MSS container.m has m_x l_x u r). z_H is
//   estimated as KG - T/2 (half draught; an estimate, for Son & Nomoto's ship it gives 5.84 m
//   against their l_x L = 5.48 m).
// - X_H, Y_H, N_H, K_H: the prime-system polynomial of Son & Nomoto 1982 (definition/dynamics.hpp),
//   U = sqrt(u^2 + v^2), v' = v/U, r' = r L/U, p' = p L/U:
//     Y_H = (rho/2) L^2 U^2 [Y_v v' + Y_r r' + Y_p p' + Y_phi phi + Y_vvv v'^3 + Y_rrr r'^3
//            + Y_vvr v'^2 r' + Y_vrr v' r'^2 + Y_vvphi v'^2 phi + Y_vphiphi v' phi^2
//            + Y_rrphi r'^2 phi + Y_rphiphi r' phi^2],
//   K_H, N_H the same with (rho/2) L^3 U^2, X_H = (rho/2) L^2 U^2 [X_vv v'^2 + X_vr v' r'
//   + X_rr r'^2 + X_phiphi phi^2] (the surge resistance is R(u) above). All about G.
// - Rudder: normal force F_N = (rho/2) A_R f_alpha u^2 sin(delta) (Fujii; manoeuvring/
//   rudder_normal_force.hpp), with inflow speed u and angle of attack delta: the ship file has no
//   wake, propeller-race or flow-straightening data for the rudder, so those MMG refinements are
//   left out (the rudder is weaker than with a propeller race). X_R = -F_N sin delta,
//   Y_R = -F_N cos delta, N_R = -x_R F_N cos delta, K_R = z_R F_N cos delta (seed-001 digest 3.5
//   with a_H = t_R = 0), x_R the rudder's x from G (< 0), z_R = KG - rudder height (below G).
// - Froude-Krylov wave forces, linear in the amplitude zeta_w = H/2:
//     X_w = -rho g zeta_w k cos(chi) int S(x) e^{-k d(x)/2} sin(k xi_G + k cos(chi) x) dx,
//   the sectional form of the SGISC surge force (forces/froude_krylov_surge.hpp) with the
//   longitudinal wave number k cos chi along the hull (x from G); at chi = 0 it is Surge1Dof's
//   force exactly, with Surge1Dof's origin shifted by the hull's phase (froude_krylov_integrals).
//     Y_w, K_w, N_w: the linear Froude-Krylov force and moments of the 3-D hull at its calm
//   attitude, finite beam included (forces/froude_krylov_linear.hpp, FroudeKrylovHeadingTable,
//   exact depth attenuation), evaluated at heel 0 (their heel dependence is neglected).
// - Lift due to the wave particle velocity (FourDofOptions::wave_particle_lift; off by default,
//   seed 002 includes it with empirical corrections of Umeda et al. 1995b that are not
//   available): pure slender-body theory. A strip fixed in space feels the body's sectional
//   lateral added mass m(x) in the lateral particle velocity v_w(x) of the wave, and the force on
//   it is the rate of change of their momentum following the strip, D/Dt = d/dt - u d/dx
//   (the relative-motion force of slender-body theory beyond Froude-Krylov; J.N. Newman,
//   Marine Hydrodynamics, 1977, ch. 7):
//     Y_L = int D/Dt [m v_w] dx = int m dv_w/dt dx + u m(x_A) v_w(x_A),
//     N_L = int x D/Dt [m v_w] dx = int x m dv_w/dt dx + u int m v_w dx + u x_A m(x_A) v_w(x_A),
//     K_L = -z_H Y_L (the force at the centre of lateral pressure),
//   m(x) = 0 at the bow, x_A the aftmost station (a transom carries the stern terms). The wave
//   (elevation -zeta_w cos k xi, deep water, omega = k c) has the horizontal particle velocity
//   -omega zeta_w e^{-kz} cos(k xi) along xi, and in body axes v_w = sin(chi) omega zeta_w
//   e^{-k d(x)/2} cos(k xi(x)) (the depth attenuation at half the local draught, as X_w); it is
//   steady in the wave-fixed frame, so dv_w/dt = (d v_w/d xi) d xi_G/dt (the r-terms of the
//   body's turning are neglected). m(x) is the zero-frequency sway added mass of the Lewis
//   section of the station's breadth, draught and area (hull/lewis_section.hpp), the
//   low-encounter-frequency limit. Zero at chi = 0 and H = 0; odd in chi.
// - Restoring: W GZ with the calm-water righting lever of the hull (CalmWaterRightingLever, a
//   periodic C2 spline over the heel; Restoring::CalmWater, seed 002's model), or, with
//   Restoring::OnTheWave, GZ varying along the wave:
//     GZ = GZ_calm(phi) + (H / H_ref) Delta GZ(phi, xi_G/lambda, chi),
//   Delta GZ the quasi-static change on the wave of height H_ref = restoring_steepness lambda
//   (free sinkage and trim; hydrostatics/wave_righting_lever_variation.hpp). Exact at H = 0 and
//   H = H_ref, linear in the height between and beyond (the first-order dependence that the
//   Mathieu model's M ~ zeta_w of seed 002 eq. 4.1 also assumes); use H_ref = the analysed H.
// - Roll damping K_damp = -(I_xx + J_xx)(2 alpha p + beta p|p|) from the ship's [roll_damping]
//   (or FourDofOptions::roll_damping), plus the speed-dependent K_p' p' term of the derivatives.
//   A ship with neither is rejected (InputError).
// - Autopilot (definition/dynamics.hpp): command -K_P (chi - chi_c) - K_D r; the steering gear
//   follows it with time constant T_E; the command is limited to the rudder's max_angle, either
//   smoothly, delta_max tanh(command / delta_max) (RudderLimit::Smooth, C-infinity, for
//   continuation), or exactly, clamp(command, -delta_max, delta_max) (RudderLimit::Clamp, for
//   simulation: the field is then only continuous where the command crosses +-delta_max, and
//   integrators should restart there, see rudder_command()). The rudder rate limit is not
//   modelled (seed-002 form).
//   PID variant (FourDofOptions::integral_gain K_I > 0; seed 000 steers with a PID autopilot):
//   command -K_P (chi - chi_c) - K_D r - K_I I with the state I = int (chi - chi_c) dt, the
//   last of the state vector, and back-calculation anti-windup (K.J. Astrom & T. Hagglund,
//   Advanced PID Control, ISA 2006, sec. 3.5):
//     dI/dt = (chi - chi_c) - (delta_lim - command) / (K_I T_t),   T_t = sqrt(T_I T_D)
//   (T_I = K_P/K_I, T_D = K_D/K_P; T_t = T_I without derivative action), delta_lim the limited
//   command: while the rudder is at its limit the integral tracks it instead of winding up. At a
//   fixed point the heading error is then zero (up to the cubic tanh - x of the smooth limit).
//
// Variants: RudderMode::Autopilot, state x = (xi_G/lambda, u, v, chi, r, phi, p, delta) (8);
// RudderMode::Frozen, delta is the parameter "delta" and x = (xi_G/lambda, u, v, chi, r, phi, p)
// (7), for "any possible rudder angle" (seed 002 fig. 9); chi is then an angle (period 2 pi).
// xi_G/lambda is periodic with period 1. Parameters: fn (nominal Froude number), chi_c [rad]
// (unused by the frozen variant), steepness H/lambda, and delta [rad] for the frozen variant.
// The wavelength lambda/L is fixed at construction: the hull integrals of the wave forces are
// tabulated for one wave number (build another model for another lambda/L).
//
// Irregular seas (FourDofOptions::sea, for simulation): a long-crested irregular sea
// (waves/irregular_wave.hpp), travelling in the direction of the regular wave, is superposed on
// the regular wave of the steepness parameter (steepness 0: the irregular sea alone). The wave
// forces are linear in the elevation, so each component i (a_i, omega_i, k_i, eps_i) adds the
// regular-wave forces of its own wave number (X_w by the same Filon sections, Y_w, K_w, N_w by a
// heading table at k_i) at its own position on it. The wave-fixed frame still moves with the
// celerity c of lambda: with X_G = xi_G + c t earth-fixed (x = 0 of the sea at the frame's origin
// at t = 0), a_i cos(k_i X - omega_i t + eps_i) = -a_i cos(k_i xi_i) with
//   xi_i = xi_G + (c - omega_i / k_i) t + (eps_i - pi) / k_i,
// the regular-wave convention (trough at xi_i = 0). The field then depends on t [s]: it is not
// autonomous() and is not for continuation. Not combined with the wave-particle lift or GZ on
// the wave (their tables and kinematics are those of the regular wave); deep water only.
//
// Fixed yaw (FourDofOptions::yaw_fixed; seed 000, Kreuzer & Wendt 2000, sec. 6b, fig. 15:
// ship C in quartering seas "with yaw fixed"): the heading is held at its initial value by a
// yaw restraint, as a model captive in yaw and free in the other modes. The yaw equation is
// replaced by the restraint: d chi/dt = 0 and dr/dt = 0, the restraint's moment being whatever
// cancels N (it is not computed); r keeps its initial value, which must be 0 for the restraint
// to be a fixed heading (a nonzero r would enter the hull, Munk and centripetal terms as a
// steady turn that the heading does not follow: the caller's concern, the CLI rejects it). The
// rudder is held where it is, d delta/dt = 0 (the autopilot has nothing to correct; a frozen
// rudder stays the parameter delta), and the PID integral with it, dI/dt = 0. Surge, sway and
// roll are the free model's at the same state. The state vector and its dimension are
// unchanged (the held states stay in it, constant), so every simulation, CSV and checkpoint
// works as for free yaw; the Jacobian has zero rows for chi, r (and delta, I), so equilibria are
// not isolated in those states: the option is for simulation, not for continuation.
//
// Mirror symmetry: for a port-starboard symmetric hull, S: (xi, u, v, chi, r, phi, p, delta)
// -> (xi, u, -v, -chi, -r, -phi, -p, -delta) with chi_c -> -chi_c (and delta -> -delta for the
// frozen variant) satisfies F(Sx; Sp) = S F(x; p): the Y, K, N derivatives are odd in (v, r, p,
// phi) by construction (only odd monomials appear), X is even, the Froude-Krylov Y, K, N are odd
// in chi and X_w is even. It holds with yaw_fixed too (the held rates are 0, odd and even).
//
// FourDofOptions::lateral_coupling = false switches the coupling off: the surge equation loses
// (m + m_y) v r, X_H and X_R, and the waves no longer act on sway, yaw and roll. The surge-xi
// pair then is Surge1Dof's (at chi = 0) and sway-yaw-roll is the calm-water manoeuvring model.
// Written once as a template over the scalar; AutoDiffVectorField gives the exact Jacobian.

#include <array>
#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

#include "cont/core/autodiff_vector_field.hpp"
#include "ship/definition/ship.hpp"
#include "ship/detail/scalar.hpp"
#include "ship/forces/froude_krylov_linear.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/hydrostatics/righting_lever_table.hpp"
#include "ship/hydrostatics/wave_righting_lever_variation.hpp"
#include "ship/hydrostatics/wetted_hull_pressure.hpp"  // WaveTrain
#include "ship/propulsion/calm_water_speed.hpp"
#include "ship/waves/irregular_wave.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

enum class RudderMode { Autopilot, Frozen };
enum class RudderLimit { Smooth, Clamp };
enum class Restoring { CalmWater, OnTheWave };

struct FourDofOptions {
  double lambda_over_l = 1.5;  // wavelength over L_bp, fixed for the model
  RudderMode rudder = RudderMode::Autopilot;
  RudderLimit rudder_limit = RudderLimit::Smooth;
  bool lateral_coupling = true;  // false: surge decoupled from sway, yaw and roll (see above)
  /// Lift due to the wave particle velocity by slender-body theory (see above).
  bool wave_particle_lift = false;
  std::optional<RollDamping> roll_damping;  // overrides the ship's [roll_damping]
  int righting_lever_heels = 144;           // grid of the calm-water GZ spline (2.5 deg)
  int wave_force_headings = 72;             // grid of the Froude-Krylov heading table
  Restoring restoring = Restoring::CalmWater;
  double restoring_steepness = 0.0;       // H_ref / lambda of Restoring::OnTheWave (required there)
  int restoring_heels = 72;               // grid of Delta GZ over the heel (5 deg)
  int restoring_positions = 8;            // grid of Delta GZ over xi_G / lambda
  int restoring_headings = 12;            // grid of Delta GZ over the heading (30 deg)
  double restoring_cut_tolerance = 1e-5;  // curved waterline cuts, relative to the hull depth
  /// K_I [1/s] of a PID autopilot (0: the ship's PD autopilot; see above). Adds the state I.
  double integral_gain = 0.0;
  /// A long-crested irregular sea superposed on the regular wave (see above; simulation only).
  std::optional<LongCrestedSea> sea;
  /// Yaw restrained (seed 000 sec. 6b "yaw fixed"; see above): chi, r, delta (and I) held at
  /// their initial values, r = 0 expected; surge, sway and roll free. For simulation.
  bool yaw_fixed = false;
  /// Rudder held at its initial angle with the yaw free (seed 000 sec. 6a, following seas:
  /// "fixed rudder while the ship was free to yaw"): d delta/dt = 0 and, with PID, dI/dt = 0;
  /// the autopilot is off. For simulation (the delta row of the Jacobian is zero).
  bool rudder_held = false;
};

/// The right-hand sides of FourDof's momentum equations before division by the virtual inertia
/// (N, N m; the terms listed above), for models that add degrees of freedom (SixDof).
template <class S>
struct FourDofForces {
  S surge{0.0}, sway{0.0}, yaw{0.0};
  S roll{0.0};            // all roll terms, roll_wave and roll_restoring included
  S roll_wave{0.0};       // K_w, the linear Froude-Krylov roll moment
  S roll_restoring{0.0};  // -W GZ
  S rudder_rate{0.0};     // d delta / dt [rad/s] (autopilot variant; 0 with yaw fixed or
                          // rudder held)
  S integral_rate{0.0};   // dI/dt [rad] (PID variant; 0 with yaw fixed or rudder held)
};

class FourDof : public cont::AutoDiffVectorField<FourDof> {
 public:
  enum Index {
    kPosition = 0,             // xi_G / lambda
    kSurge = 1,                // u [m/s]
    kSway = 2,                 // v [m/s]
    kHeading = 3,              // chi [rad]
    kYawRate = 4,              // r [rad/s]
    kRoll = 5,                 // phi [rad]
    kRollRate = 6,             // p [rad/s]
    kRudder = 7,               // delta [rad] (autopilot variant only)
    kHeadingErrorIntegral = 8  // I [rad s] (PID variant only; the last state, also in SixDof)
  };
  enum ParameterIndex { kFn = 0, kCourse = 1, kSteepness = 2, kRudderAngle = 3 };

  /// Throws cont::InputError(ship source, key, reason) if the ship lacks what the model needs
  /// (KG or GM, roll damping) or an option is invalid.
  explicit FourDof(const Ship& ship, const FourDofOptions& options = {});

  std::string name() const override { return "surge-sway-yaw-roll"; }
  int dim() const override { return frozen_ ? 7 : (pid_ ? 9 : 8); }
  const cont::Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override;
  std::vector<cont::PeriodicCoordinate> periodic_coordinates() const override;

  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const;

  /// The generalized forces at state x (the first 8 components as FourDof's state are read),
  /// parameters p and time t [s] (used by an irregular sea only); the PID variant reads I at
  /// x[integral_index] (-1: FourDof's own, kHeadingErrorIntegral).
  template <class S>
  FourDofForces<S> generalized_forces(const Eigen::Matrix<S, -1, 1>& x,
                                      const Eigen::Matrix<S, -1, 1>& p, double t = 0.0,
                                      int integral_index = -1) const;
  /// True for the PID autopilot (integral_gain > 0).
  bool pid() const { return pid_; }
  /// True with the yaw restraint (FourDofOptions::yaw_fixed): chi, r, delta and I held.
  bool yaw_fixed() const { return options_.yaw_fixed; }

  /// False with an irregular sea: the field then depends on t.
  bool autonomous() const { return sea_.empty(); }
  /// The irregular sea's components as the model uses them (empty without a sea).
  int sea_components() const { return static_cast<int>(sea_.size()); }
  /// The components at time t [s] as trains seen from G (xi_i = xi_G + shift; see above).
  void sea_trains(double t, std::vector<WaveTrain>& trains) const {
    trains.resize(sea_.size());
    for (std::size_t i = 0; i < sea_.size(); ++i)
      trains[i] = {sea_[i].forces.k, sea_[i].amplitude, sea_[i].drift * t + sea_[i].offset};
  }

  /// The autopilot's rudder command -K_P (chi - chi_c) - K_D r [rad] before the limit; the
  /// clamp of RudderLimit::Clamp switches where |command| = max_rudder_angle().
  template <class S>
  S rudder_command(const S& heading, const S& yaw_rate, const S& course) const {
    return -autopilot_.proportional_gain * (heading - course) -
           autopilot_.derivative_gain * yaw_rate;
  }
  /// The PID variant's command with the heading-error integral I [rad s] (a separate overload:
  /// an AutoDiff default argument would carry an empty derivative vector into the sum).
  template <class S>
  S rudder_command(const S& heading, const S& yaw_rate, const S& course, const S& integral) const {
    return rudder_command(heading, yaw_rate, course) - options_.integral_gain * integral;
  }

  // Plain-double helpers for analyses and tests.
  const FourDofOptions& options() const { return options_; }
  bool frozen_rudder() const { return frozen_; }
  double length() const { return length_; }
  double wavelength() const { return lambda_; }                       // lambda [m]
  double wave_number() const { return k_; }                           // k [1/m]
  double celerity() const { return c_; }                              // c [m/s]
  double propeller_rate(const cont::Vec& p) const;                    // n [1/s], NaN if none
  double max_rudder_angle() const { return rudder_.max_angle; }       // [rad]
  double surge_virtual_mass() const { return mass_ + added_.surge; }  // m + m_x [kg]
  double sway_virtual_mass() const { return mass_ + added_.sway; }    // m + m_y [kg]
  double yaw_virtual_inertia() const { return izz_ + added_.yaw; }    // I_zz + J_zz
  double roll_virtual_inertia() const { return ixx_ + added_.roll; }  // I_xx + J_xx
  double lateral_force_depth() const { return z_h_; }                 // z_H below G [m]
  double rudder_depth() const { return z_r_; }                        // z_R below G [m]
  double rudder_x() const { return x_r_; }                            // x_R from G [m]
  double weight() const { return mass_ * kGravity; }                  // W [N]
  double mass() const { return mass_; }                               // m [kg]
  const CalmWaterRightingLever& righting_lever() const { return gz_; }
  /// GZ [m] the model uses at heel phi [rad], xi_G / lambda, heading chi [rad], steepness H/lambda.
  double righting_lever(double phi, double xi_over_lambda, double chi, double steepness) const {
    return restoring_lever(phi, xi_over_lambda, chi, steepness);
  }
  const Resistance& resistance() const { return resistance_; }
  const ThrustPolynomial& thrust() const { return thrust_; }
  /// Rudder normal force per u^2 sin(delta): (rho/2) A_R f_alpha [kg/m].
  double rudder_force_coefficient() const { return rudder_coefficient_; }
  /// Prime-system derivative ("Y_v", ...) as the model uses it (0 if the ship has none).
  double derivative(const std::string& key) const;
  /// Linear roll damping moment per unit p at speed u [N m s] (-dK/dp at p = 0, phi = v = r = 0).
  double roll_damping_slope(double speed) const;

 private:
  // Hull manoeuvring force polynomial of one mode (Y, K or N), prime system.
  struct LateralDerivatives {
    double v = 0, r = 0, p = 0, phi = 0, vvv = 0, rrr = 0, vvr = 0, vrr = 0, vvphi = 0, vphiphi = 0,
           rrphi = 0, rphiphi = 0;
    template <class S>
    S operator()(const S& v1, const S& r1, const S& p1, const S& phi) const {
      return v * v1 + r * r1 + p * p1 + this->phi * phi + vvv * v1 * v1 * v1 + rrr * r1 * r1 * r1 +
             vvr * v1 * v1 * r1 + vrr * v1 * r1 * r1 + vvphi * v1 * v1 * phi +
             vphiphi * v1 * phi * phi + rrphi * r1 * r1 * phi + rphiphi * r1 * phi * phi;
    }
  };
  struct SurgeWaveSection {                  // one interval of the Filon quadrature of X_w
    double half_width, middle, mean, slope;  // a, m (from G), gbar, delta of g = S e^{-kd/2}
  };
  // The linear Froude-Krylov forces of one wave number: X_w and (Y_w, K_w, N_w).
  struct WaveNumberForces {
    double k = 0.0;
    std::vector<SurgeWaveSection> surge;
    FroudeKrylovHeadingTable lateral;
  };
  // A component of the irregular sea: its forces, a_i, and xi_i - xi_G = drift t + offset.
  struct SeaComponent {
    WaveNumberForces forces;
    double amplitude = 0.0, drift = 0.0, offset = 0.0;
  };

  static WaveNumberForces wave_number_forces(const Hull& hull, double lcg,
                                             const LinearFroudeKrylov& fk, double k, int headings);
  template <class S>
  S surge_wave_force(const WaveNumberForces& w, const S& heading, const S& xi_g,
                     const S& amplitude) const;
  struct LiftStation {  // one station of the slender-body lift quadrature
    double x;           // from G [m]
    double weight;      // trapezoidal weight [m]
    double mass;        // m(x) e^{-k d(x)/2} [kg/m]
  };
  // Y_L and N_L (see above) at heading chi, G at xi_g, wave amplitude zeta, surge speed u and
  // d xi_G/dt.
  template <class S>
  void wave_particle_lift(const S& chi, const S& xi_g, const S& zeta, const S& u, const S& xi_rate,
                          S& y, S& n) const;
  // The irregular sea's X_w, Y_w, K_w, N_w at heading chi, G at xi_g [m], time t. For AutoDiff
  // scalars the sum is differentiated in its two inputs only (a two-direction AutoDiff) and
  // chained into the state's directions: one pass over the components instead of one per
  // chunk of directions.
  template <class S>
  std::array<S, 4> sea_wave_forces(const S& chi, const S& xi_g, double t) const;
  template <class T>
  std::array<T, 4> sea_wave_forces_direct(const T& chi, const T& xi_g, double t) const;
  template <class S>
  S limited(const S& command) const;
  template <class S>
  S restoring_lever(const S& phi, const S& xi_over_lambda, const S& chi, const S& steepness) const {
    if (options_.restoring == Restoring::CalmWater) return gz_(phi);
    return gz_(phi) +
           (steepness / options_.restoring_steepness) * gz_wave_(phi, xi_over_lambda, chi);
  }

  FourDofOptions options_;
  bool frozen_, pid_ = false;
  double tracking_time_ = 0.0;  // T_t of the anti-windup [s]
  double length_, rho_, mass_, ixx_, izz_, sqrt_gl_;
  double lambda_, k_, c_;
  struct AddedInertia {
    double surge = 0, sway = 0, roll = 0, yaw = 0;  // m_x, m_y [kg], J_xx, J_zz [kg m^2]
  } added_;
  Rudder rudder_;
  Autopilot autopilot_;
  double rudder_coefficient_, x_r_, z_r_, z_h_;
  double roll_alpha_ = 0.0, roll_beta_ = 0.0;  // [1/s], [1/rad]
  double x_vv_ = 0, x_vr_ = 0, x_rr_ = 0, x_phiphi_ = 0;
  LateralDerivatives y_, k_h_, n_;
  Resistance resistance_;
  ThrustPolynomial thrust_;
  WaveNumberForces regular_;                // of the regular wave (k)
  std::vector<SeaComponent> sea_;           // of the irregular sea
  std::vector<LiftStation> lift_stations_;  // aft to fore
  CalmWaterRightingLever gz_;
  WaveRightingLeverVariation gz_wave_;  // Restoring::OnTheWave only
  cont::Parameters parameters_;
};

template <class S>
S FourDof::limited(const S& command) const {
  using std::tanh;
  const double m = rudder_.max_angle;
  if (options_.rudder_limit == RudderLimit::Smooth) return m * tanh(command / m);
  const double value = detail::scalar_value(command);
  if (value > m) return S(m);
  if (value < -m) return S(-m);
  return command;
}

template <class S>
S FourDof::surge_wave_force(const WaveNumberForces& w, const S& heading, const S& xi_g,
                            const S& amplitude) const {
  using std::cos;
  using std::sin;
  const double k = w.k;
  const S kx = k * cos(heading);
  // Im{e^{i k xi_G} int g e^{i kx x} dx} by Filon's rule (froude_krylov_surge.hpp):
  // each interval contributes 2 a e^{i kx m} [gbar j0(kx a) + i delta j1(kx a)].
  S re(0.0), im(0.0);
  for (const SurgeWaveSection& s : w.surge) {
    S j0, j1;
    detail::spherical_bessel_j0_j1(S(kx * s.half_width), j0, j1);
    const S c = cos(kx * s.middle), sn = sin(kx * s.middle);
    const S a = s.mean * j0, b = s.slope * j1;
    re += 2.0 * s.half_width * (a * c - b * sn);
    im += 2.0 * s.half_width * (a * sn + b * c);
  }
  const S phase = k * xi_g;
  return -rho_ * kGravity * amplitude * kx * (sin(phase) * re + cos(phase) * im);
}

template <class T>
std::array<T, 4> FourDof::sea_wave_forces_direct(const T& chi, const T& xi_g, double t) const {
  std::array<T, 4> out{T(0.0 * xi_g), T(0.0 * xi_g), T(0.0 * xi_g), T(0.0 * xi_g)};
  const bool coupled = options_.lateral_coupling;
  for (const SeaComponent& c : sea_) {
    const T xi_i = xi_g + (c.drift * t + c.offset);
    const T a_i = 0.0 * xi_g + c.amplitude;
    out[0] += surge_wave_force(c.forces, chi, xi_i, a_i);
    if (coupled) {
      const Wrench6<T> w = c.forces.lateral(chi, xi_i, a_i);
      out[1] += w[1];
      out[2] += w[3];
      out[3] += w[5];
    }
  }
  return out;
}

template <class S>
std::array<S, 4> FourDof::sea_wave_forces(const S& chi, const S& xi_g, double t) const {
  if constexpr (std::is_arithmetic_v<S>) {
    return sea_wave_forces_direct(chi, xi_g, t);
  } else {
    using Inner = Eigen::AutoDiffScalar<Eigen::Vector2d>;
    const std::array<Inner, 4> w =
        sea_wave_forces_direct(Inner(chi.value(), 2, 0), Inner(xi_g.value(), 2, 1), t);
    const Eigen::Index width = std::max(chi.derivatives().size(), xi_g.derivatives().size());
    std::array<S, 4> out;
    for (std::size_t i = 0; i < 4; ++i) {
      typename S::DerType d = S::DerType::Zero(width);
      if (chi.derivatives().size() == width) d += w[i].derivatives()[0] * chi.derivatives();
      if (xi_g.derivatives().size() == width) d += w[i].derivatives()[1] * xi_g.derivatives();
      out[i] = S(w[i].value(), d);
    }
    return out;
  }
}

template <class S>
void FourDof::wave_particle_lift(const S& chi, const S& xi_g, const S& zeta, const S& u,
                                 const S& xi_rate, S& y, S& n) const {
  using std::cos;
  using std::sin;
  const S amplitude = sin(chi) * (k_ * c_) * zeta;  // omega zeta_w sin(chi)
  const S kx = k_ * cos(chi);
  S dm_dt(0.0), x_dm_dt(0.0), m_v(0.0);  // int m dv/dt, int x m dv/dt, int m v (per amplitude)
  for (const LiftStation& s : lift_stations_) {
    const S phase = k_ * xi_g + kx * s.x;
    const S sn = sin(phase), cs = cos(phase);
    const double wm = s.weight * s.mass;
    dm_dt -= wm * k_ * sn;
    x_dm_dt -= wm * s.x * k_ * sn;
    m_v += wm * cs;
  }
  const LiftStation& aft = lift_stations_.front();
  const S stern = u * aft.mass * cos(k_ * xi_g + kx * aft.x);  // u m(x_A) v_w(x_A) / amplitude
  y = amplitude * (dm_dt * xi_rate + stern);
  n = amplitude * (x_dm_dt * xi_rate + u * m_v + aft.x * stern);
}

template <class S>
FourDofForces<S> FourDof::generalized_forces(const Eigen::Matrix<S, -1, 1>& x,
                                             const Eigen::Matrix<S, -1, 1>& p, double t,
                                             int integral_index) const {
  using std::abs;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S& u = x[kSurge];
  const S& v = x[kSway];
  const S& chi = x[kHeading];
  const S& r = x[kYawRate];
  const S& phi = x[kRoll];
  const S& pr = x[kRollRate];
  const S delta = frozen_ ? S(p[kRudderAngle]) : S(x[kRudder]);
  const S xi_g = x[kPosition] * lambda_;
  const S zeta = 0.5 * p[kSteepness] * lambda_;
  const S n = propeller_rate_for_speed(thrust_, resistance_, S(p[kFn] * sqrt_gl_));
  const bool coupled = options_.lateral_coupling;

  // Hull manoeuvring forces, prime system (speed U > 0 assumed: ahead motion).
  const S speed = sqrt(u * u + v * v);
  const S v1 = v / speed, r1 = r * length_ / speed, p1 = pr * length_ / speed;
  const S force_scale = 0.5 * rho_ * length_ * length_ * speed * speed;
  const S moment_scale = force_scale * length_;
  const S y_h = force_scale * y_(v1, r1, p1, phi);
  const S k_h = moment_scale * k_h_(v1, r1, p1, phi);
  const S n_h = moment_scale * n_(v1, r1, p1, phi);

  // Rudder.
  const S normal_force = rudder_coefficient_ * u * u * sin(delta);
  const S cd = cos(delta);

  // Froude-Krylov wave forces.
  S x_w = surge_wave_force(regular_, chi, xi_g, zeta);
  S y_w(0.0), k_w(0.0), n_w(0.0);
  if (coupled) {
    const Wrench6<S> w = regular_.lateral(chi, xi_g, zeta);
    y_w = w[1];
    k_w = w[3];
    n_w = w[5];
  }
  if (!sea_.empty()) {  // irregular sea: each component at its xi_i
    const std::array<S, 4> w = sea_wave_forces(chi, xi_g, t);
    x_w += w[0];
    if (coupled) {
      y_w += w[1];
      k_w += w[2];
      n_w += w[3];
    }
  }

  S y_lift(0.0), n_lift(0.0);
  if (coupled && options_.wave_particle_lift)
    wave_particle_lift(chi, xi_g, zeta, u, S(u * cos(chi) - v * sin(chi) - c_), y_lift, n_lift);

  S x_lateral(0.0);
  if (coupled)
    x_lateral = (mass_ + added_.sway) * v * r +
                force_scale *
                    (x_vv_ * v1 * v1 + x_vr_ * v1 * r1 + x_rr_ * r1 * r1 + x_phiphi_ * phi * phi) -
                normal_force * sin(delta);

  const S damping = -(ixx_ + added_.roll) * (2.0 * roll_alpha_ * pr + roll_beta_ * pr * abs(pr));

  FourDofForces<S> out;
  out.surge = thrust_(u, n) - resistance_(u) + x_w + x_lateral;
  out.sway = -(mass_ + added_.surge) * u * r + y_h - normal_force * cd + y_w + y_lift;
  out.yaw = n_h - x_r_ * normal_force * cd + n_w + n_lift;
  out.roll_wave = k_w;
  out.roll_restoring =
      -mass_ * kGravity * restoring_lever(phi, x[kPosition], chi, S(p[kSteepness]));
  out.roll = k_h + z_r_ * normal_force * cd - z_h_ * y_lift + added_.surge * z_h_ * u * r +
             damping + out.roll_wave + out.roll_restoring;
  // Yaw fixed or rudder held: the rudder and the integral are held (rates 0, as initialised).
  if (options_.yaw_fixed || options_.rudder_held) return out;
  if (!frozen_ && !pid_)
    out.rudder_rate =
        (limited(rudder_command(chi, r, S(p[kCourse]))) - delta) / autopilot_.time_constant;
  if (pid_) {
    const S& integral = x[integral_index < 0 ? kHeadingErrorIntegral : integral_index];
    const S command = rudder_command(chi, r, S(p[kCourse]), integral);
    const S limit = limited(command);
    out.rudder_rate = (limit - delta) / autopilot_.time_constant;
    out.integral_rate =
        (chi - p[kCourse]) - (limit - command) / (options_.integral_gain * tracking_time_);
  }
  return out;
}

template <class S>
void FourDof::evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                       Eigen::Matrix<S, -1, 1>& f) const {
  using std::cos;
  using std::sin;
  const FourDofForces<S> q = generalized_forces(x, p, t);
  const S& chi = x[kHeading];
  f[kPosition] = (x[kSurge] * cos(chi) - x[kSway] * sin(chi) - c_) / lambda_;
  f[kSurge] = q.surge / (mass_ + added_.surge);
  f[kSway] = q.sway / (mass_ + added_.sway);
  // Yaw fixed: the restraint's moment cancels q.yaw, and the heading is held (see above).
  f[kHeading] = options_.yaw_fixed ? S(0.0) : S(x[kYawRate]);
  f[kYawRate] = options_.yaw_fixed ? S(0.0) : S(q.yaw / (izz_ + added_.yaw));
  f[kRoll] = x[kRollRate];
  f[kRollRate] = q.roll / (ixx_ + added_.roll);
  if (!frozen_) f[kRudder] = q.rudder_rate;
  if (pid_) f[kHeadingErrorIntegral] = q.integral_rate;
}

}  // namespace ship

// Its AutoDiff code is compiled once, in four_dof.cpp (see cont/core/autodiff_vector_field.hpp).
extern template class cont::AutoDiffVectorField<ship::FourDof>;
