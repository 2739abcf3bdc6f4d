#pragma once
// Wave energy spectra S(omega) [m^2 s/rad] of long-crested seas, one-sided (omega > 0), with
// m_n = int_0^inf omega^n S(omega) d omega, H_s = 4 sqrt(m0), T_1 = 2 pi m0/m1,
// T_z = T_2 = 2 pi sqrt(m0/m2).
//
// All are built on the form S = A omega^-5 exp(-B omega^-4), whose moments are closed:
// m_n = (A/4) B^{(n-4)/4} Gamma((4 - n)/4), so m0 = A/(4B), omega_p = (4B/5)^{1/4}.
//   Pierson-Moskowitz (W.J. Pierson & L. Moskowitz, J. Geophys. Res. 69, 1964):
//     A = alpha g^2, alpha = 8.1e-3; B = beta (g/U)^4, beta = 0.74, U the wind speed at 19.5 m;
//     with H_s given instead, B = 4 alpha g^2 / H_s^2 (so m0 = H_s^2/16 and
//     omega_p = (16 alpha/5)^{1/4} sqrt(g/H_s) = 0.401 sqrt(g/H_s)).
//   Bretschneider / ITTC two-parameter (15th ITTC, 1978): H_s and the mean period T_1:
//     B = (2 pi / (Gamma(3/4) T_1))^4 = 691.2/T_1^4, A = B H_s^2/4 = 172.8 H_s^2/T_1^4 (ITTC
//     rounds these to 691 and 173). Equivalent periods T_1/T_z = pi^{1/4}/Gamma(3/4) = 1.0864,
//     T_p = 2 pi / omega_p.
//   JONSWAP (K. Hasselmann et al., Dt. Hydrogr. Z. A8(12), 1973): the Bretschneider form of the
//     same H_s and T_p times gamma^r, r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
//     sigma = 0.07 (omega <= omega_p) or 0.09, scaled so that m0 = H_s^2/16 exactly (numerical
//     normalisation; the common approximation 1 - 0.287 ln(gamma) of DNV-RP-C205 agrees within
//     about 1 % for 1 <= gamma <= 5).
// Moments of JONSWAP are computed by composite Gauss-Legendre quadrature on [0, omega_p] and,
// after omega = omega_p / t, on t in (0, 1] (the omega^-5 tail becomes a polynomial-like
// integrand); for the others the closed forms are used, and the quadrature is their test.

#include <string>

namespace ship {

class WaveSpectrum {
 public:
  enum class Kind { PiersonMoskowitz, Bretschneider, Jonswap };

  static WaveSpectrum pierson_moskowitz(double significant_height);
  static WaveSpectrum pierson_moskowitz_wind(double wind_speed_19_5m);
  static WaveSpectrum bretschneider(double significant_height, double mean_period);
  /// Bretschneider with the zero-crossing period T_z (T_1 = 1.0864 T_z).
  static WaveSpectrum bretschneider_zero_crossing(double significant_height, double tz);
  static WaveSpectrum jonswap(double significant_height, double peak_period, double gamma = 3.3,
                              double sigma_a = 0.07, double sigma_b = 0.09);

  /// S(omega) [m^2 s / rad] for omega > 0 (0 at omega <= 0).
  double operator()(double omega) const;
  /// m_n [m^2 (rad/s)^n], n in [-1, 3] (m_4 diverges for the omega^-5 tail).
  double moment(int n) const;
  /// m_n by quadrature (the method used for JONSWAP; exposed for tests).
  double moment_by_quadrature(int n) const;

  Kind kind() const { return kind_; }
  std::string name() const;
  double peak_frequency() const;        // omega_p [rad/s]
  double peak_period() const;           // T_p [s]
  double significant_height() const;    // 4 sqrt(m0) [m]
  double mean_period() const;           // T_1 [s]
  double zero_crossing_period() const;  // T_2 [s]
  double gamma() const { return gamma_; }
  double normalisation() const { return normalisation_; }  // JONSWAP scale (1 otherwise)

 private:
  WaveSpectrum(Kind kind, double a, double b) : kind_(kind), a_(a), b_(b) {}
  Kind kind_;
  double a_, b_;  // A, B of A omega^-5 exp(-B omega^-4)
  double gamma_ = 1.0, sigma_a_ = 0.07, sigma_b_ = 0.09, normalisation_ = 1.0;
};

}  // namespace ship
