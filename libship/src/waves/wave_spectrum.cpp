#include "ship/waves/wave_spectrum.hpp"

#include <cmath>
#include <stdexcept>

#include "cont/periodic/collocation_mesh.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

namespace {
constexpr double kAlpha = 8.1e-3, kBeta = 0.74;  // Pierson & Moskowitz (1964)

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("wave spectrum: ") + what);
}
}  // namespace

WaveSpectrum WaveSpectrum::pierson_moskowitz(double hs) {
  require(hs > 0.0, "H_s must be positive");
  return {Kind::PiersonMoskowitz, kAlpha * kGravity * kGravity,
          4.0 * kAlpha * kGravity * kGravity / (hs * hs)};
}

WaveSpectrum WaveSpectrum::pierson_moskowitz_wind(double u) {
  require(u > 0.0, "the wind speed must be positive");
  return {Kind::PiersonMoskowitz, kAlpha * kGravity * kGravity, kBeta * std::pow(kGravity / u, 4)};
}

WaveSpectrum WaveSpectrum::bretschneider(double hs, double t1) {
  require(hs > 0.0 && t1 > 0.0, "H_s and T_1 must be positive");
  const double b = std::pow(2.0 * kPi / (std::tgamma(0.75) * t1), 4);
  return {Kind::Bretschneider, 0.25 * b * hs * hs, b};
}

WaveSpectrum WaveSpectrum::bretschneider_zero_crossing(double hs, double tz) {
  return bretschneider(hs, tz * std::pow(kPi, 0.25) / std::tgamma(0.75));
}

WaveSpectrum WaveSpectrum::jonswap(double hs, double tp, double gamma, double sa, double sb) {
  require(hs > 0.0 && tp > 0.0, "H_s and T_p must be positive");
  require(gamma >= 1.0 && gamma <= 20.0, "gamma must lie in [1, 20]");
  require(sa > 0.0 && sb > 0.0, "the peak widths must be positive");
  const double wp = 2.0 * kPi / tp;
  const double b = 1.25 * std::pow(wp, 4);
  WaveSpectrum s(Kind::Jonswap, 0.25 * b * hs * hs, b);
  s.gamma_ = gamma;
  s.sigma_a_ = sa;
  s.sigma_b_ = sb;
  s.normalisation_ = (hs * hs / 16.0) / s.moment_by_quadrature(0);
  return s;
}

double WaveSpectrum::operator()(double w) const {
  if (!(w > 0.0)) return 0.0;
  const double w4 = w * w * w * w;
  double s = a_ / (w4 * w) * std::exp(-b_ / w4);
  if (kind_ == Kind::Jonswap) {
    const double wp = peak_frequency();
    const double sigma = w <= wp ? sigma_a_ : sigma_b_;
    const double r = std::exp(-0.5 * std::pow((w - wp) / (sigma * wp), 2));
    s *= normalisation_ * std::pow(gamma_, r);
  }
  return s;
}

double WaveSpectrum::moment_by_quadrature(int n) const {
  require(n >= -1 && n <= 3, "moments m_n need -1 <= n <= 3");
  static const cont::GaussLegendre gauss(8);
  const double wp = peak_frequency();
  const int panels = 64;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (Eigen::Index q = 0; q < gauss.nodes.size(); ++q) {
      const double t = (p + gauss.nodes[q]) / panels, w = gauss.weights[q] / panels;
      const double omega = wp * t;  // [0, omega_p]
      sum += w * wp * std::pow(omega, n) * (*this)(omega);
      const double tail = wp / t;  // [omega_p, inf)
      sum += w * (wp / (t * t)) * std::pow(tail, n) * (*this)(tail);
    }
  return sum;
}

double WaveSpectrum::moment(int n) const {
  require(n >= -1 && n <= 3, "moments m_n need -1 <= n <= 3");
  if (kind_ == Kind::Jonswap) return moment_by_quadrature(n);
  return 0.25 * a_ * std::pow(b_, (n - 4) / 4.0) * std::tgamma((4.0 - n) / 4.0);
}

std::string WaveSpectrum::name() const {
  switch (kind_) {
    case Kind::PiersonMoskowitz:
      return "pierson-moskowitz";
    case Kind::Bretschneider:
      return "bretschneider";
    case Kind::Jonswap:
      return "jonswap";
  }
  return "?";
}

double WaveSpectrum::peak_frequency() const {
  return std::pow(0.8 * b_, 0.25);
}
double WaveSpectrum::peak_period() const {
  return 2.0 * kPi / peak_frequency();
}
double WaveSpectrum::significant_height() const {
  return 4.0 * std::sqrt(moment(0));
}
double WaveSpectrum::mean_period() const {
  return 2.0 * kPi * moment(0) / moment(1);
}
double WaveSpectrum::zero_crossing_period() const {
  return 2.0 * kPi * std::sqrt(moment(0) / moment(2));
}

}  // namespace ship
