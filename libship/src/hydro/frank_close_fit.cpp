#include "ship/hydro/frank_close_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include "cont/periodic/collocation_mesh.hpp"
#include "ship/hydro/free_surface_green.hpp"
#include "ship/math/constants.hpp"

namespace ship {

namespace {

using cd = std::complex<double>;
using Vec2 = Eigen::Vector2d;

struct Segment {
  Vec2 p1, p2, mid, tangent, normal;  // normal out of the body, into the fluid
  double length = 0.0;
};

// int_segment ln|x - xi| ds_xi and its gradient in x, exactly. `self`: x is the segment's own
// midpoint, where the normal component is the principal value 0 (the jump pi sigma is added
// by the caller).
struct LogIntegral {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
};

LogIntegral segment_log(const Vec2& p1, const Vec2& p2, const Vec2& x, bool self) {
  const Vec2 d = p2 - p1;
  const double L = d.norm();
  const Vec2 t = d / L;
  const Vec2 ns(-t.y(), t.x());  // t turned by +90 degrees
  const double u = (x - p1).dot(t), v = self ? 0.0 : (x - p1).dot(ns);
  // F(tau) = int ln sqrt(tau^2 + v^2) dtau = tau/2 ln(tau^2 + v^2) - tau + v atan(tau / v).
  const auto F = [v](double tau) {
    const double q = tau * tau + v * v;
    const double log_part = tau == 0.0 ? 0.0 : 0.5 * tau * std::log(q);
    return log_part - tau + (v == 0.0 ? 0.0 : v * std::atan(tau / v));
  };
  LogIntegral out;
  out.value = F(L - u) - F(-u);
  const double r1 = u * u + v * v, r2 = (u - L) * (u - L) + v * v;
  const double along = 0.5 * std::log(r1 / r2);
  const double across = self ? 0.0 : std::atan2(v, u - L) - std::atan2(v, u);
  out.gradient = along * t + across * ns;
  return out;
}

Vec2 mirrored(const Vec2& p) {
  return {-p.x(), p.y()};
}  // port side
Vec2 image(const Vec2& p) {
  return {p.x(), -p.y()};
}  // above the free surface

// Potential and normal-derivative influence of segment j (and its mirror with parity s) on the
// field point x with normal n, for a source distribution of unit density.
struct Influence {
  cd potential, normal_derivative;
};

class CloseFitSystem {
 public:
  CloseFitSystem(const SectionContour& contour, double omega, const CloseFitSettings& settings)
      : settings_(settings), gauss_(settings.gauss_points) {
    infinite_ = std::isinf(omega);
    nu_ = infinite_ ? 0.0 : omega * omega / settings.gravity;
    for (std::size_t k = 0; k + 1 < contour.size(); ++k) {
      Segment s;
      s.p1 = contour[k];
      s.p2 = contour[k + 1];
      const Vec2 d = s.p2 - s.p1;
      s.length = d.norm();
      if (!(s.length > 0.0)) throw std::invalid_argument("frank_close_fit: repeated offset point");
      s.tangent = d / s.length;
      s.normal = Vec2(s.tangent.y(), -s.tangent.x());
      s.mid = 0.5 * (s.p1 + s.p2);
      segments_.push_back(s);
    }
  }

  int size() const { return static_cast<int>(segments_.size()); }
  const std::vector<Segment>& segments() const { return segments_; }
  double nu() const { return nu_; }
  bool infinite() const { return infinite_; }

  // Influence of segment j (+ parity s times its mirror) at point x with normal n.
  Influence influence(const Segment& j, double parity, const Vec2& x, const Vec2& n,
                      bool self) const {
    Influence out{0.0, 0.0};
    const double image_sign = infinite_ ? -1.0 : 1.0;  // G = ln r -+ ln r2 (+ S)
    for (int side = 0; side < 2; ++side) {
      const double w = side == 0 ? 1.0 : parity;
      const Vec2 a = side == 0 ? j.p1 : mirrored(j.p1);
      const Vec2 b = side == 0 ? j.p2 : mirrored(j.p2);
      const LogIntegral direct = segment_log(a, b, x, self && side == 0);
      const LogIntegral img = segment_log(image(a), image(b), x, false);
      out.potential += w * (direct.value + image_sign * img.value);
      out.normal_derivative += w * (direct.gradient + image_sign * img.gradient).dot(n);
      if (infinite_) continue;
      const double L = (b - a).norm();
      for (int g = 0; g < gauss_.nodes.size(); ++g) {
        const Vec2 xi = a + gauss_.nodes[g] * (b - a);
        const GreenValue s = free_surface_green_regular(x.x(), x.y(), xi.x(), xi.y(), nu_);
        const double weight = w * gauss_.weights[g] * L;
        out.potential += weight * s.value;
        out.normal_derivative += weight * (s.dy * n.x() + s.dz * n.y());
      }
    }
    return out;
  }

  // Source densities for the right-hand sides (normal velocities at the midpoints, columns),
  // the potentials at the midpoints, and the reciprocal condition number of the system.
  double solve(double parity, const Eigen::MatrixXd& rhs, Eigen::MatrixXcd& sigma,
               Eigen::MatrixXcd& potential) const {
    const int n = size();
    Eigen::MatrixXcd A(n, n), P(n, n);
    for (int i = 0; i < n; ++i) {
      const Segment& si = segments_[i];
      for (int j = 0; j < n; ++j) {
        const Influence f = influence(segments_[j], parity, si.mid, si.normal, i == j);
        A(i, j) = f.normal_derivative + (i == j ? kPi : 0.0);
        P(i, j) = f.potential;
      }
    }
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
    sigma = lu.solve(rhs.cast<cd>());
    potential = P * sigma;
    return lu.rcond();
  }

  // Far-field potential amplitude A of psi -> A e^{nu z} e^{-i nu y} for y -> +inf.
  cd far_field(double parity, const Eigen::VectorXcd& sigma) const {
    cd sum = 0.0;
    for (int j = 0; j < size(); ++j) {
      const Segment& s = segments_[j];
      for (int g = 0; g < gauss_.nodes.size(); ++g) {
        const Vec2 xi = s.p1 + gauss_.nodes[g] * (s.p2 - s.p1);
        const double decay = std::exp(nu_ * xi.y());
        const cd phase =
            std::exp(cd(0.0, nu_ * xi.x())) + parity * std::exp(cd(0.0, -nu_ * xi.x()));
        sum += sigma[j] * gauss_.weights[g] * s.length * decay * phase;
      }
    }
    return cd(0.0, 2.0 * kPi) * sum;
  }

 private:
  CloseFitSettings settings_;
  cont::GaussLegendre gauss_;
  std::vector<Segment> segments_;
  double nu_ = 0.0;
  bool infinite_ = false;
};

}  // namespace

SectionHydrodynamics frank_close_fit(const SectionContour& contour, double omega,
                                     const CloseFitSettings& settings) {
  if (contour.size() < 2)
    throw std::invalid_argument("frank_close_fit: the contour needs at least two points");
  if (contour.front().x() != 0.0 || !(contour.front().y() < 0.0))
    throw std::invalid_argument(
        "frank_close_fit: the contour must start on the centreline "
        "below the waterline (0, -d)");
  if (contour.back().y() != 0.0 || !(contour.back().x() > 0.0))
    throw std::invalid_argument("frank_close_fit: the contour must end on the waterline (b, 0)");
  for (const auto& p : contour)
    if (p.x() < 0.0 || p.y() > 0.0)
      throw std::invalid_argument("frank_close_fit: offsets must have y >= 0 and z <= 0");
  if (!(omega > 0.0)) throw std::invalid_argument("frank_close_fit: omega must be positive");

  const CloseFitSystem system(contour, omega, settings);
  const int n = system.size();
  const auto& seg = system.segments();
  // Generalised normals at the midpoints: sway, heave (down), roll (starboard down).
  Eigen::MatrixXd normals(n, 3);
  Eigen::VectorXd length(n);
  for (int i = 0; i < n; ++i) {
    const Vec2& m = seg[i].mid;
    const Vec2& nn = seg[i].normal;
    normals(i, 0) = nn.x();
    normals(i, 1) = -nn.y();
    normals(i, 2) = m.y() * nn.x() - m.x() * nn.y();
    length[i] = seg[i].length;
  }
  Eigen::MatrixXcd sigma_odd, psi_odd, sigma_even, psi_even;
  Eigen::MatrixXd rhs_odd(n, 2);
  rhs_odd << normals.col(0), normals.col(2);
  const double rcond_odd = system.solve(-1.0, rhs_odd, sigma_odd, psi_odd);
  const double rcond_even = system.solve(+1.0, normals.col(1), sigma_even, psi_even);

  Eigen::MatrixXcd psi(n, 3);
  psi << psi_odd.col(0), psi_even.col(0), psi_odd.col(1);
  const bool odd[3] = {true, false, true};
  SectionHydrodynamics out;
  out.frequency = omega;
  out.reciprocal_condition = Eigen::Vector3d(rcond_odd, rcond_even, rcond_odd);
  out.added_mass.setZero();
  out.damping.setZero();
  const double rho = settings.water_density;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      if (odd[j] != odd[k]) continue;  // heave does not couple with sway and roll
      cd c = 0.0;
      for (int i = 0; i < n; ++i) c += psi(i, j) * normals(i, k) * length[i];
      c *= -2.0 * rho;  // both halves
      out.added_mass(k, j) = c.real();
      out.damping(k, j) = system.infinite() ? 0.0 : -omega * c.imag();
    }
  out.midpoints.resize(n, 2);
  for (int i = 0; i < n; ++i) out.midpoints.row(i) = seg[i].mid.transpose();
  out.lengths = length;
  out.normals = normals;
  out.potentials = psi;
  out.wave_amplitude_ratio.setZero();
  out.energy_damping.setZero();
  if (!system.infinite()) {
    const cd far[3] = {system.far_field(-1.0, sigma_odd.col(0)),
                       system.far_field(+1.0, sigma_even.col(0)),
                       system.far_field(-1.0, sigma_odd.col(1))};
    const double g = settings.gravity;
    for (int j = 0; j < 3; ++j) {
      out.wave_amplitude_ratio[j] = system.nu() * std::abs(far[j]);
      out.energy_damping[j] =
          rho * g * g * std::pow(out.wave_amplitude_ratio[j], 2) / std::pow(omega, 3);
    }
  }
  return out;
}

SectionContour semicircle_contour(double radius, int segments) {
  SectionContour c;
  for (int k = 0; k <= segments; ++k) {
    const double theta = 0.5 * kPi * k / segments;  // from the keel
    c.emplace_back(k == segments ? radius : radius * std::sin(theta),
                   k == segments ? 0.0 : -radius * std::cos(theta));
  }
  c.front().x() = 0.0;
  return c;
}

}  // namespace ship
