#pragma once
// Six-degree-of-freedom model of a ship running in regular following and quartering waves with
// an autopilot: the surge-sway-yaw-roll model (four_dof.hpp) with heave and pitch added, the
// heave, roll and pitch restoring and Froude-Krylov forces integrated over the instantaneous
// wetted hull, and the radiation forces of heave and pitch by their infinite-frequency added
// mass and fluid-memory states (Cummins; seeds 000, 001, 003). Autonomous in the wave-fixed
// frame, like FourDof, so that every analysis of the reduced model runs on it.
//
// Axes (seed 001 section 2, Ayaz, Vassalos & Spyrou 2006, after Hamamoto & Kim 1993):
// horizontal body axes at G, x_h the horizontal projection of the ship's x axis, y_h to
// starboard, z_h vertically down; the frame follows the ship only in yaw. u, v, w are the
// velocities of G along x_h, y_h, z_h; p, q, r the components of the angular velocity along
// them (seed 001 eq. 6: P = phi' cos theta, Q = theta', R = psi' - phi' sin theta). Attitude
// as hydrostatics/attitude.hpp: heave z = depth of G below the calm-water plane, heel phi
// (+ starboard down), trim theta (+ bow up); heading chi from the wave direction (+ starboard)
// and xi_G on the wave as FourDof.
//
// State x = (xi_G/lambda, u, v, chi, r, phi, p, delta, z, w, theta, q, s_heave..., s_pitch...):
// the first eight exactly FourDof's, then heave [m], heave rate [m/s], trim [rad], pitch rate
// [rad/s] and the memory states of the heave and pitch radiation (zero at rest); with a PID
// autopilot (manoeuvring.integral_gain > 0) its heading-error integral I last.
// Parameters as FourDof (fn, chi_c, steepness).
//
//   d xi_G/dt = (u cos chi - v sin chi - c) / lambda
//   d chi/dt  = r + p tan theta,   d phi/dt = p / cos theta,   d theta/dt = q,   dz/dt = w
//   (m + m_x) du/dt = X                    FourDof's surge force (its (m + m_y) v r included)
//   (m + m_y) dv/dt = Y                    FourDof's sway force (its -(m + m_x) u r included)
//   (m + A33) dw/dt + A35 dq/dt = Z_p + m g - C_h s_h
//   I'_xx dp/dt + (I_yy - I_xx) sin(2 theta)/2 dr/dt
//        = K - (I_yy - I_xx)[sin(2 theta) q p + cos(2 theta) q r] + I_yy r q
//   (I_yy + A55) dq/dt + A53 dw/dt
//        = M_p - C_p s_p - (I_yy - I_xx) sin(2 theta) r^2/2 - (I_xx cos^2 theta + I_yy sin^2 theta)
//        r p
//   I'_zz dr/dt - (I_xx - I_zz) sin(2 theta)/2 dp/dt = N - (I_xx - I_zz)[sin(2 theta) q r - cos(2
//   theta) q p] ds_h/dt = A_h s_h + B_h w,   ds_p/dt = A_p s_p + B_p q                   (radiation
//   memory)
// with I'_xx = I_xx cos^2 theta + I_yy sin^2 theta + J_xx and I'_zz = I_xx sin^2 theta + I_zz
// cos^2 theta + J_zz: the rotational equations of seed 001 eq. 11 (their derivation with I_yy =
// I_zz, which seed 001 assumes and this model follows: the pitch inertia is m k_zz^2), the
// added inertias J_xx, J_zz of FourDof on the diagonal. At theta = q = 0 they are FourDof's roll
// and yaw equations. The horizontal frame turns at psi' = r + p tan theta; seed 001 writes r in
// the transport terms (exact only for p tan theta = 0), FourDof's terms are kept as they are.
//
// Forces:
// - X, Y, N and K except its restoring and wave parts: FourDof's (resistance, propeller, hull
//   manoeuvring polynomial, rudder, the linear Froude-Krylov surge, sway and yaw wave forces, the
//   optional wave-particle lift, roll damping; four_dof.hpp). The surge wave force is kept
//   linear so that the surf-riding dynamics, and the thresholds, are the reduced model's.
// - Heave force Z_p, roll moment K_p and pitch moment M_p: hydrostatic plus incident-wave
//   (Froude-Krylov, Wheeler-stretched Airy pressure: the Smith effect) pressure integrated over
//   the hull below the instantaneous wave surface, at the actual heave, heel and trim
//   (hydrostatics/wetted_hull_pressure.hpp). K_p replaces FourDof's -W GZ(phi) and its linear
//   K_w: restoring in roll now varies with heave and trim and along the wave (the mechanism of
//   pure loss of stability and parametric roll), gravity acts at G. (RollRestoring::
//   ReducedModel keeps FourDof's roll terms instead, for the consistency check below.)
// - Radiation in heave and pitch: A33, A35 = A53, A55 the infinite-frequency added masses
//   by strip theory at zero speed, sum of the sections' close-fit values at omega = infinity
//   (hydro/frank_close_fit.hpp; x from G, vertical motion of a section w - x q, down):
//     A33 = int a33, A35 = -int x a33, A55 = int x^2 a33;
//   memory: the kernels K33(t), K55(t) of the same sections' damping, each fitted by a stable,
//   passive state-space system (hydro/radiation_memory.hpp), at frequencies below the first
//   irregular frequency of the sections (flagged by the energy check and left out), and the
//   coupling K35(t) = K53(t) (zero speed: B35 = B53 = -int x b33, A35(w) = -int x a33) by a
//   stable system of its own (SixDofOptions::memory_coupling), run twice: driven by the pitch
//   rate for the heave force and by the heave rate for the pitch moment. A coupling kernel need
//   not be passive; the 2 x 2 matrix of kernels must be, Re K^(i w) positive semi-definite (the
//   radiation only takes energy out; checked over the sampled band, else NumericalError). A
//   coupling below 1e-3 of sqrt(max|K^33| max|K^55|) (a fore-aft symmetric hull) is left out. The
//   forward-speed terms of STF are left out.
// - Diffraction in heave and pitch (SixDofOptions::diffraction): the relative-motion (long-wave)
//   approximation of strip theory. A section feels its added mass times the vertical
//   acceleration of the incident flow following the section, taken at its mean depth
//   T* = S/B (the mean-depth attenuation of the Smith effect):
//     f_D3(x) = a33(x, inf) D w_f/Dt,   D/Dt = (d xi_s/dt) d/d xi  (the flow is steady in each
//     component's own frame), w_f = a omega sin(k xi_s) e^{-k T*} (down +),
//     d xi_s/dt = u cos chi - v sin chi - x r sin chi - c,   xi_s = xi_G + x cos chi,
//   Z_D = int f_D3 dx, M_D = -int x f_D3 dx, summed over the regular wave and the sea's
//   components. In a regular wave at zero speed its amplitude is omega^2 a33 zeta_a e^{-k T*}
//   per length; with speed, omega omega_e a33 zeta_a e^{-k T*}: STF's diffraction term
//   (strip_theory.hpp, the Haskind form) with a33(omega) -> a33(inf) (the added mass the model
//   uses), the wave damping part b33 w_f and the depth distribution over the contour left out.
//   It vanishes where the ship is at rest on the wave (surf-riding equilibria are unchanged).
// - Sway, roll and yaw radiation: FourDof's constant added masses and manoeuvring damping
//   (the low-frequency limit the manoeuvring derivatives represent; seed 001 does the same).
//
// Irregular seas (options.manoeuvring.sea, for simulation): FourDof's surge, sway and yaw wave
// forces superpose the components (four_dof.hpp); the heave force, roll and pitch moments are
// integrated over the hull below the sum of the components' surfaces, with their summed
// Wheeler-stretched pressure (WettedHullPressure with WaveTrains: nonlinear in the total
// elevation). The memory states integrate the radiation of the actual motion, whatever the sea.
//
// Validity: heave and pitch as linear radiation about the calm draught (memory from the
// zero-speed strip theory: low encounter frequencies in following seas are where strip theory
// is weakest, seed-003 digest); nonlinear restoring and Froude-Krylov forces.
//
// Fixed yaw (options.manoeuvring.yaw_fixed; seed 000 sec. 6b, a model restrained in yaw; see
// four_dof.hpp): r' = 0 is imposed and the restraint's yaw moment is whatever holds it, so the
// yaw row of the roll-yaw system is the restraint's and its roll row becomes I'_xx p' = K (the
// coupling (I_yy - I_xx) sin(2 theta)/2 r' vanishes with r'); d chi/dt = 0: the kinematic
// p tan theta of the heading is taken up by the restraint too (it holds chi, not the yaw angle
// of the body axes). The rudder and the PID integral are held (FourDof's rates are 0); surge,
// sway, heave, pitch and the memory are unchanged, with r at its initial value (0).
//
// Mirror symmetry: (xi, u, -v, -chi, -r, -phi, -p, -delta, z, w, theta, q, s) with chi_c ->
// -chi_c maps solutions onto solutions for a port-starboard symmetric hull (with yaw fixed too).

#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

#include "cont/core/autodiff_vector_field.hpp"
#include "ship/hydro/radiation_memory.hpp"
#include "ship/hydrostatics/wetted_hull_pressure.hpp"
#include "ship/models/four_dof.hpp"

namespace ship {

/// The roll restoring and wave moment: over the instantaneous wetted hull, or the reduced
/// model's (FourDof's -W GZ(phi) and linear K_w; heave and pitch keep the wetted hull). With
/// ReducedModel the fixed points of the two models coincide in FourDof's eight states (at a
/// fixed point p = q = r = 0, so the trim-dependent inertia terms vanish): the consistency check
/// of the composition.
enum class RollRestoring { WettedHull, ReducedModel };

struct SixDofOptions {
  /// The manoeuvring part (lambda/L, rudder limit, lift, roll damping, table grids); its
  /// restoring must be Restoring::CalmWater (roll restoring comes from the wetted hull).
  FourDofOptions manoeuvring;
  bool memory = true;  // heave and pitch memory states (false: A_inf only, no wave damping)
  bool memory_coupling = true;  // the heave-pitch memory K35 = K53 too (with memory; above)
  RollRestoring roll_restoring = RollRestoring::WettedHull;
  double memory_fit_error = 0.05;  // target of each kernel fit (radiation_memory.hpp)
  int memory_max_order = 8;
  int memory_frequencies = 60;  // samples of the fit, up to the first irregular frequency
  bool diffraction = true;      // heave and pitch diffraction, relative-motion form (above)
  int strips = 20;              // strip theory sections for A_inf and the memory
  int segments = 12;            // close-fit segments per half section
};

/// A fitted radiation kernel of one mode and its infinite-frequency added mass.
struct RadiationModel {
  double added_mass_infinity = 0.0;                // A_jj(inf) [kg or kg m^2]
  RadiationMemory memory;                          // empty (order 0) without memory
  std::vector<double> omega, added_mass, damping;  // the samples fitted
};

class SixDof : public cont::AutoDiffVectorField<SixDof> {
 public:
  enum Index {
    kPosition = FourDof::kPosition,
    kSurge = FourDof::kSurge,
    kSway = FourDof::kSway,
    kHeading = FourDof::kHeading,
    kYawRate = FourDof::kYawRate,
    kRoll = FourDof::kRoll,
    kRollRate = FourDof::kRollRate,
    kRudder = FourDof::kRudder,
    kHeave = 8,       // z [m], depth of G below the calm-water plane
    kHeaveRate = 9,   // w [m/s]
    kPitch = 10,      // theta [rad], + bow up
    kPitchRate = 11,  // q [rad/s]
    kMemory = 12      // first memory state (heave's, pitch's, then the coupling's two)
  };
  enum ParameterIndex {
    kFn = FourDof::kFn,
    kCourse = FourDof::kCourse,
    kSteepness = FourDof::kSteepness
  };

  /// Throws cont::InputError as FourDof, or for a frozen rudder or GZ-on-the-wave option, and
  /// cont::NumericalError if a memory kernel cannot be fitted stable and passive.
  explicit SixDof(const Ship& ship, const SixDofOptions& options = {});

  std::string name() const override { return "six-dof"; }
  int dim() const override {
    return kMemory + heave_.memory.order() + pitch_.memory.order() + 2 * coupling_.memory.order() +
           (manoeuvring_.pid() ? 1 : 0);
  }
  const cont::Parameters& parameters() const override { return manoeuvring_.parameters(); }
  std::vector<std::string> state_names() const override;
  std::vector<cont::PeriodicCoordinate> periodic_coordinates() const override {
    return {{kPosition, 1.0}};
  }

  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const;

  const SixDofOptions& options() const { return options_; }
  /// False with an irregular sea (options.manoeuvring.sea): the field then depends on t.
  bool autonomous() const { return manoeuvring_.autonomous(); }
  /// The reduced model whose forces this one shares (same ship, options.manoeuvring).
  const FourDof& manoeuvring() const { return manoeuvring_; }
  const WettedHullPressure& wetted_hull() const { return pressure_; }
  const RadiationModel& heave_radiation() const { return heave_; }
  const RadiationModel& pitch_radiation() const { return pitch_; }
  /// K35 = K53 (order 0 without coupling); added_mass_infinity is A35(inf).
  const RadiationModel& heave_pitch_radiation() const { return coupling_; }
  double heave_pitch_added_mass() const { return a35_; }  // A35 = A53 (inf) [kg m]
  double pitch_inertia() const { return iyy_; }           // I_yy = I_zz [kg m^2]
  /// The calm-water floating position: heave z and trim theta of the upright ship.
  double calm_heave() const { return calm_.heave; }
  double calm_trim() const { return calm_.trim; }
  /// A state at rest on the calm-water attitude with FourDof's state x4 in its first entries.
  cont::Vec state_from(const cont::Vec& x4) const;

 private:
  // The wetted-hull wrench at (heave, heel, trim, xi_G, heading, amplitude). For AutoDiff
  // scalars its six-input Jacobian is taken with a fixed six-direction AutoDiff and chained into
  // the caller's directions: the pressure integral, most of the cost, is then evaluated once
  // with 6 derivatives instead of once per chunk of the state's directions.
  // Z_D, M_D (above) at G's xi_g [m], heading chi, velocities u, v, r, the regular wave's
  // amplitude zeta and the sea's trains; for AutoDiff scalars differentiated in these six
  // inputs and chained (as the wetted-hull wrench).
  template <class S>
  std::array<S, 2> diffraction_force(const S& xi_g, const S& chi, const S& u, const S& v,
                                     const S& r, const S& zeta,
                                     std::span<const WaveTrain> sea) const;
  template <class T>
  std::array<T, 2> diffraction_direct(const T& xi_g, const T& chi, const T& u, const T& v,
                                      const T& r, const T& zeta,
                                      std::span<const WaveTrain> sea) const;
  struct DiffractionStrip {
    double x = 0.0, width = 0.0;  // from G [m], strip width [m]
    double added_mass = 0.0;      // a33(inf) [kg/m]
    double mean_depth = 0.0;      // T* = S / B [m]
  };

  template <class S>
  Wrench6<S> wetted_hull_wrench(const S& heave, const S& heel, const S& trim, const S& xi_g,
                                const S& heading, const S& amplitude,
                                std::span<const WaveTrain> sea) const;

  void fit_coupling(const SixDofOptions& o);

  SixDofOptions options_;
  FourDof manoeuvring_;
  WettedHullPressure pressure_;
  Attitude calm_;
  double mass_, ixx_, iyy_, izz_, jxx_, jzz_;
  double a35_ = 0.0;
  RadiationModel heave_, pitch_, coupling_;
  std::vector<DiffractionStrip> diffraction_strips_;  // empty without diffraction
};

template <class S>
Wrench6<S> SixDof::wetted_hull_wrench(const S& heave, const S& heel, const S& trim, const S& xi_g,
                                      const S& heading, const S& amplitude,
                                      std::span<const WaveTrain> sea) const {
  const double k = manoeuvring_.wave_number();
  if constexpr (std::is_arithmetic_v<S>) {
    return pressure_(heave, heel, trim, xi_g, heading, amplitude, k, sea);
  } else {
    using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
    const S* in[6] = {&heave, &heel, &trim, &xi_g, &heading, &amplitude};
    std::array<Inner, 6> a;
    Eigen::Index width = 0;
    for (int j = 0; j < 6; ++j) {
      a[static_cast<std::size_t>(j)] = Inner(in[j]->value(), 6, j);
      width = std::max(width, in[j]->derivatives().size());
    }
    const Wrench6<Inner> w = pressure_(a[0], a[1], a[2], a[3], a[4], a[5], k, sea);
    Wrench6<S> out;
    for (std::size_t i = 0; i < 6; ++i) {
      typename S::DerType d = S::DerType::Zero(width);
      for (int j = 0; j < 6; ++j)
        if (in[j]->derivatives().size() == width) d += w[i].derivatives()[j] * in[j]->derivatives();
      out[i] = S(w[i].value(), d);
    }
    return out;
  }
}

template <class T>
std::array<T, 2> SixDof::diffraction_direct(const T& xi_g, const T& chi, const T& u, const T& v,
                                            const T& r, const T& zeta,
                                            std::span<const WaveTrain> sea) const {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const T cc = cos(chi), sc = sin(chi);
  const T advance = u * cc - v * sc;  // d xi_G / dt + c
  std::array<T, 2> out{T(0.0 * xi_g), T(0.0 * xi_g)};
  const auto add = [&](double k, const T& a, const T& xi) {
    const double c = sqrt(kGravity / k), omega = k * c;
    for (const DiffractionStrip& s : diffraction_strips_) {
      const T xi_s = xi + s.x * cc;
      const T rate = advance - s.x * r * sc - c;
      const T f = (s.width * s.added_mass * omega * k * std::exp(-k * s.mean_depth)) * a * rate *
                  cos(k * xi_s);
      out[0] += f;
      out[1] -= s.x * f;
    }
  };
  add(manoeuvring_.wave_number(), zeta, xi_g);
  for (const WaveTrain& w : sea) add(w.wave_number, T(0.0 * xi_g + w.amplitude), T(xi_g + w.shift));
  return out;
}

template <class S>
std::array<S, 2> SixDof::diffraction_force(const S& xi_g, const S& chi, const S& u, const S& v,
                                           const S& r, const S& zeta,
                                           std::span<const WaveTrain> sea) const {
  if (diffraction_strips_.empty()) return {S(0.0 * xi_g), S(0.0 * xi_g)};
  if constexpr (std::is_arithmetic_v<S>) {
    return diffraction_direct(xi_g, chi, u, v, r, zeta, sea);
  } else {
    using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
    const S* in[6] = {&xi_g, &chi, &u, &v, &r, &zeta};
    std::array<Inner, 6> a;
    Eigen::Index width = 0;
    for (int j = 0; j < 6; ++j) {
      a[static_cast<std::size_t>(j)] = Inner(in[j]->value(), 6, j);
      width = std::max(width, in[j]->derivatives().size());
    }
    const std::array<Inner, 2> w = diffraction_direct(a[0], a[1], a[2], a[3], a[4], a[5], sea);
    std::array<S, 2> out;
    for (std::size_t i = 0; i < 2; ++i) {
      typename S::DerType d = S::DerType::Zero(width);
      for (int j = 0; j < 6; ++j)
        if (in[j]->derivatives().size() == width) d += w[i].derivatives()[j] * in[j]->derivatives();
      out[i] = S(w[i].value(), d);
    }
    return out;
  }
}

template <class S>
void SixDof::evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                      Eigen::Matrix<S, -1, 1>& f) const {
  using std::cos;
  using std::sin;
  const FourDofForces<S> q4 = manoeuvring_.generalized_forces(x, p, t, dim() - 1);
  std::vector<WaveTrain> sea;  // the irregular sea's trains at t (none in regular waves)
  if (!manoeuvring_.autonomous()) manoeuvring_.sea_trains(t, sea);
  const S& u = x[kSurge];
  const S& v = x[kSway];
  const S& chi = x[kHeading];
  const S& r = x[kYawRate];
  const S& pr = x[kRollRate];
  const S& theta = x[kPitch];
  const S& q = x[kPitchRate];
  const double lambda = manoeuvring_.wavelength();

  const Wrench6<S> hull = wetted_hull_wrench(x[kHeave], x[kRoll], theta, S(x[kPosition] * lambda),
                                             chi, S(0.5 * p[kSteepness] * lambda), sea);

  // Radiation memory: y = C s, the convolution of the kernel with the velocity; the coupling's
  // first copy is driven by q (into the heave force), its second by w (into the pitch moment).
  const int nh = heave_.memory.order(), np = pitch_.memory.order(), nc = coupling_.memory.order();
  const int kc = kMemory + nh + np;  // first coupling state
  S memory_heave(0.0), memory_pitch(0.0);
  for (int i = 0; i < nh; ++i) memory_heave += heave_.memory.C[i] * x[kMemory + i];
  for (int i = 0; i < np; ++i) memory_pitch += pitch_.memory.C[i] * x[kMemory + nh + i];
  for (int i = 0; i < nc; ++i) {
    memory_heave += coupling_.memory.C[i] * x[kc + i];
    memory_pitch += coupling_.memory.C[i] * x[kc + nc + i];
  }

  const S s2 = sin(2.0 * theta), c2 = cos(2.0 * theta);
  const S ct = cos(theta), st = sin(theta);

  const std::array<S, 2> diffraction = diffraction_force(S(x[kPosition] * lambda), chi, u, v, r,
                                                         S(0.5 * p[kSteepness] * lambda), sea);

  // Heave and pitch: [m + A33, A35; A35, I_yy + A55] (w', q')^T = (Z, M)^T.
  const S z_force = hull[2] + mass_ * kGravity - memory_heave + diffraction[0];
  const S m_moment = hull[4] + diffraction[1] - memory_pitch - 0.5 * (iyy_ - ixx_) * s2 * r * r -
                     (ixx_ * ct * ct + iyy_ * st * st) * r * pr;
  const double m33 = mass_ + heave_.added_mass_infinity, m55 = iyy_ + pitch_.added_mass_infinity;
  const double det_v = m33 * m55 - a35_ * a35_;
  // Roll and yaw: [I'_xx, (I_yy - I_xx) s2/2; -(I_xx - I_zz) s2/2, I'_zz] (p', r')^T = (K, N)^T.
  const S roll_hydrostatic = options_.roll_restoring == RollRestoring::WettedHull
                                 ? S(hull[3] - q4.roll_wave - q4.roll_restoring)
                                 : S(0.0 * hull[3]);
  const S k_moment =
      q4.roll + roll_hydrostatic - (iyy_ - ixx_) * (s2 * q * pr + c2 * q * r) + iyy_ * r * q;
  const S n_moment = q4.yaw - (ixx_ - izz_) * (s2 * q * r - c2 * q * pr);
  const S m44 = ixx_ * ct * ct + iyy_ * st * st + jxx_;
  const S m66 = ixx_ * st * st + izz_ * ct * ct + jzz_;
  const S m46 = 0.5 * (iyy_ - ixx_) * s2, m64 = -0.5 * (ixx_ - izz_) * s2;
  const S det_h = m44 * m66 - m46 * m64;

  f[kPosition] = (u * cos(chi) - v * sin(chi) - manoeuvring_.celerity()) / lambda;
  f[kSurge] = q4.surge / manoeuvring_.surge_virtual_mass();
  f[kSway] = q4.sway / manoeuvring_.sway_virtual_mass();
  if (manoeuvring_.yaw_fixed()) {  // r' = 0 imposed: the roll row alone, chi held (above)
    f[kHeading] = S(0.0);
    f[kYawRate] = S(0.0);
    f[kRollRate] = k_moment / m44;
  } else {
    f[kHeading] = r + pr * st / ct;
    f[kYawRate] = (m44 * n_moment - m64 * k_moment) / det_h;
    f[kRollRate] = (m66 * k_moment - m46 * n_moment) / det_h;
  }
  f[kRoll] = pr / ct;
  f[kRudder] = q4.rudder_rate;
  f[kHeave] = x[kHeaveRate];
  f[kHeaveRate] = (m55 * z_force - a35_ * m_moment) / det_v;
  f[kPitch] = q;
  f[kPitchRate] = (m33 * m_moment - a35_ * z_force) / det_v;
  for (int i = 0; i < nh; ++i) {
    S d = heave_.memory.B[i] * x[kHeaveRate];
    for (int j = 0; j < nh; ++j) d += heave_.memory.A(i, j) * x[kMemory + j];
    f[kMemory + i] = d;
  }
  for (int i = 0; i < np; ++i) {
    S d = pitch_.memory.B[i] * q;
    for (int j = 0; j < np; ++j) d += pitch_.memory.A(i, j) * x[kMemory + nh + j];
    f[kMemory + nh + i] = d;
  }
  for (int i = 0; i < nc; ++i) {
    S by_pitch = coupling_.memory.B[i] * q, by_heave = coupling_.memory.B[i] * x[kHeaveRate];
    for (int j = 0; j < nc; ++j) {
      by_pitch += coupling_.memory.A(i, j) * x[kc + j];
      by_heave += coupling_.memory.A(i, j) * x[kc + nc + j];
    }
    f[kc + i] = by_pitch;
    f[kc + nc + i] = by_heave;
  }
  if (manoeuvring_.pid()) f[dim() - 1] = q4.integral_rate;  // the autopilot's integral, last
}

}  // namespace ship

// Its AutoDiff code is compiled once, in six_dof.cpp (see cont/core/autodiff_vector_field.hpp).
extern template class cont::AutoDiffVectorField<ship::SixDof>;
