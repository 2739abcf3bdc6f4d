// SixDof (FourDof plus heave, pitch and radiation memory): exact Jacobian against finite
// differences, mirror symmetry, the calm-water floating position at rest, the roll restoring of
// the wetted hull against the GZ curve of the hydrostatics (free sinkage and trim), and the
// heave mode of the linearised model against the frequency-domain equation of motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <memory>
#include <random>

#include "cont/core/finite_difference.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/hydrostatics/floating_equilibrium.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"
#include "ship/models/six_dof.hpp"

namespace {

using ship::kPi;
using ship::SixDof;

const ship::Ship& seiner() {
  static const ship::Ship s = ship::load_ship("a2-purse-seiner");
  return s;
}
const SixDof& model() {
  static const SixDof m(seiner());
  return m;
}

cont::Vec parameters(double fn, double course, double steepness) {
  cont::Vec p = model().parameters().defaults();
  p[SixDof::kFn] = fn;
  p[SixDof::kCourse] = course;
  p[SixDof::kSteepness] = steepness;
  return p;
}

cont::Vec generic_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const SixDof& m = model();
  cont::Vec x4(8);
  x4 << 0.3 + 0.2 * unit(rng), 7.0 + unit(rng), 0.3 * unit(rng), 0.2 * unit(rng), 0.02 * unit(rng),
      0.3 * unit(rng), 0.1 * unit(rng), 0.2 * unit(rng);
  cont::Vec x = m.state_from(x4);
  x[SixDof::kHeave] += 0.2 * unit(rng);
  x[SixDof::kHeaveRate] = 0.3 * unit(rng);
  x[SixDof::kPitch] += 0.03 * unit(rng);
  x[SixDof::kPitchRate] = 0.02 * unit(rng);
  for (int i = SixDof::kMemory; i < m.dim(); ++i) x[i] = 1e-2 * unit(rng);
  return x;
}

TEST(SixDof, StateAndRadiation) {
  const SixDof& m = model();
  EXPECT_EQ(m.dim(), 12 + m.heave_radiation().memory.order() + m.pitch_radiation().memory.order() +
                         2 * m.heave_pitch_radiation().memory.order());
  EXPECT_EQ(static_cast<int>(m.state_names().size()), m.dim());
  for (const ship::RadiationModel* r : {&m.heave_radiation(), &m.pitch_radiation()}) {
    EXPECT_GT(r->added_mass_infinity, 0.0);
    EXPECT_TRUE(r->memory.stable());
    EXPECT_TRUE(r->memory.passive);
    EXPECT_LE(r->memory.fit_error, m.options().memory_fit_error);
  }
  std::cout << "a2-purse-seiner: A33(inf) " << m.heave_radiation().added_mass_infinity / 1e3
            << " t (m " << seiner().mass() / 1e3 << " t), A55(inf) "
            << m.pitch_radiation().added_mass_infinity << " kg m^2, A35 "
            << m.heave_pitch_added_mass() << " kg m; memory orders "
            << m.heave_radiation().memory.order() << " + " << m.pitch_radiation().memory.order()
            << " (fit errors " << m.heave_radiation().memory.fit_error << ", "
            << m.pitch_radiation().memory.fit_error << "; samples up to "
            << m.heave_radiation().omega.back() << " rad/s)\n";
}

// The heave-pitch coupling kernel K35 = K53 of the (fore-aft asymmetric) seiner: a stable fit
// within the target, and the matrix [K33 K35; K35 K55] passive on the sampled band both in the
// strip-theory samples and in the fits. (Its place in the equations is checked by
// HeaveAndPitchModesOfTheLinearisedModel, where s K35(s) enters det D(s). K35(t) is not compared
// with the cosine transform of B35: the samples stop at the first irregular frequency, 2.04
// rad/s, where B35 is still at its largest.)
TEST(SixDof, HeavePitchCouplingMemory) {
  const SixDof& m = model();
  const ship::RadiationModel &rh = m.heave_radiation(), &rp = m.pitch_radiation(),
                             &rc = m.heave_pitch_radiation();
  ASSERT_GT(rc.memory.order(), 0);
  EXPECT_TRUE(rc.memory.stable());
  EXPECT_LE(rc.memory.fit_error, m.options().memory_fit_error);
  EXPECT_EQ(rc.added_mass_infinity, m.heave_pitch_added_mass());
  double worst_samples = 1e300, worst_fit = 1e300;
  for (std::size_t k = 0; k < rc.omega.size(); ++k) {
    worst_samples =
        std::min(worst_samples, rh.damping[k] * rp.damping[k] - rc.damping[k] * rc.damping[k]);
    const double w = rc.omega[k];
    const double a = rh.memory.transfer(w).real(), d = rp.memory.transfer(w).real(),
                 b = rc.memory.transfer(w).real();
    worst_fit = std::min(worst_fit, (a * d - b * b) / (rh.damping[k] * rp.damping[k] + 1e-300));
  }
  EXPECT_GE(worst_samples, 0.0);  // Cauchy-Schwarz on int b33 [1, -x; -x, x^2] dx
  EXPECT_GT(worst_fit, -0.05);
  std::cout << "a2-purse-seiner K35: order " << rc.memory.order() << ", fit error "
            << rc.memory.fit_error << " (samples to " << rc.omega.back()
            << " rad/s); min over the band of det Re K (samples) " << worst_samples
            << ", of the fits relative to B33 B55 " << worst_fit << "\n";
}

TEST(SixDof, JacobianMatchesFiniteDifferences) {
  const SixDof& m = model();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 3; ++trial) {
    const cont::Vec x = generic_state(rng);
    const cont::Vec p = parameters(0.3 + 0.02 * trial, -0.2, 0.06);
    cont::Mat fx, fp, fx_fd, fp_fd;
    m.jacobian(0.0, x, p, fx, &fp);
    cont::finite_difference_jacobian(m, 0.0, x, p, fx_fd, &fp_fd);
    for (int j = 0; j < fx.cols(); ++j) {
      const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
      EXPECT_LT((fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6)
          << "column " << j << " (" << m.state_names()[static_cast<std::size_t>(j)] << ")";
    }
    for (int j = 0; j < fp.cols(); ++j) {
      const double scale = std::max(fp.col(j).cwiseAbs().maxCoeff(), 1e-300);
      EXPECT_LT((fp.col(j) - fp_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6)
          << "parameter " << j;
    }
  }
}

TEST(SixDof, MirrorSymmetry) {
  const SixDof& m = model();
  std::mt19937 rng(11);
  const cont::Vec x = generic_state(rng);
  const cont::Vec p = parameters(0.32, -0.2, 0.06);
  cont::Vec sx = x, sp = p;
  for (int i : {SixDof::kSway, SixDof::kHeading, SixDof::kYawRate, SixDof::kRoll, SixDof::kRollRate,
                SixDof::kRudder})
    sx[i] = -sx[i];
  sp[SixDof::kCourse] = -sp[SixDof::kCourse];
  cont::Vec f(m.dim()), g(m.dim());
  m.rhs(0.0, x, p, f);
  m.rhs(0.0, sx, sp, g);
  for (int i = 0; i < m.dim(); ++i) {
    const bool odd = i == SixDof::kSway || i == SixDof::kHeading || i == SixDof::kYawRate ||
                     i == SixDof::kRoll || i == SixDof::kRollRate || i == SixDof::kRudder;
    EXPECT_NEAR(g[i], odd ? -f[i] : f[i], 1e-9 * (1.0 + std::abs(f[i])))
        << m.state_names()[static_cast<std::size_t>(i)];
  }
}

// In calm water at rest on the calm attitude the vertical modes are in equilibrium, and the
// roll moment of the wetted hull at a heel with the free sinkage and trim of that heel is the
// hydrostatics' -W GZ (HullIntegrator: an independent, non-templated integration).
TEST(SixDof, CalmWaterRestoring) {
  const SixDof& m = model();
  const ship::ShipHydrostatics hs(seiner());
  cont::Vec x4 = cont::Vec::Zero(8);
  x4[SixDof::kSurge] = 0.3 * std::sqrt(ship::kGravity * seiner().length());
  const cont::Vec p = parameters(0.3, 0.0, 0.0);
  cont::Vec f(m.dim());
  m.rhs(0.0, m.state_from(x4), p, f);
  const double g = ship::kGravity;
  EXPECT_LT(std::abs(f[SixDof::kHeaveRate]), 1e-6 * g);
  EXPECT_LT(std::abs(f[SixDof::kPitchRate]), 1e-6 * g / seiner().length());
  EXPECT_NEAR(f[SixDof::kRollRate], 0.0, 1e-12);
  const double weight = seiner().mass() * g;
  for (double heel_deg : {10.0, 30.0, 60.0}) {
    const double heel = heel_deg * kPi / 180.0;
    const auto levers = hs.righting_levers({heel});
    const ship::Attitude& a = levers.front().attitude;
    const ship::Wrench6<double> w =
        m.wetted_hull()(a.heave, a.heel, a.trim, 0.0, 0.0, 0.0, m.manoeuvring().wave_number());
    EXPECT_NEAR(w[3], -weight * levers.front().gz, 1e-6 * weight * 0.1) << heel_deg << " deg";
    EXPECT_NEAR(w[2], -weight, 1e-6 * weight) << heel_deg << " deg";
  }
}

// The heave and pitch modes of the model linearised at rest in calm water. The block of heave,
// pitch and memory decouples from the others there, so its eigenvalues s are the roots of the
// frequency-domain equations of motion with the fitted kernels K^(s) = C (s I - A)^-1 B:
//   det [C33 + s^2 (m + A33) + s K33^(s),  C35 + s^2 A35;
//        C53 + s^2 A35,                    C55 + s^2 (I_yy + A55) + s K55^(s)] = 0,
// C_ij = -dF_i/dx_j of the wetted hull (central differences). The heave root's frequency is
// near the undamped natural frequency of strip theory in heave alone, C33 = w^2 (m + A33(w))
// (shifted by the pitch coupling and the damping).
TEST(SixDof, HeaveAndPitchModesOfTheLinearisedModel) {
  const SixDof& m = model();
  cont::Vec x4 = cont::Vec::Zero(8);
  x4[SixDof::kSurge] = 0.3 * std::sqrt(ship::kGravity * seiner().length());
  const cont::Vec x = m.state_from(x4);
  const cont::Vec p = parameters(0.3, 0.0, 0.0);
  cont::Mat fx;
  m.jacobian(0.0, x, p, fx, nullptr);
  // The vertical block: rows and columns z, w, theta, q and the memory states.
  std::vector<int> block{SixDof::kHeave, SixDof::kHeaveRate, SixDof::kPitch, SixDof::kPitchRate};
  for (int i = SixDof::kMemory; i < m.dim(); ++i) block.push_back(i);
  const int nb = static_cast<int>(block.size());
  cont::Mat sub(nb, nb);
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < m.dim(); ++j) {
      const auto at = std::find(block.begin(), block.end(), j);
      if (at != block.end())
        sub(i, at - block.begin()) = fx(block[i], j);
      else
        EXPECT_LT(std::abs(fx(block[i], j)), 1e-12 * fx.row(block[i]).cwiseAbs().maxCoeff())
            << "row " << block[i] << " column " << j;
    }
  const Eigen::VectorXcd ev = Eigen::EigenSolver<cont::Mat>(sub).eigenvalues();
  const double k = m.manoeuvring().wave_number();
  const auto hull = [&](double dz, double dtheta) {
    return m.wetted_hull()(x[SixDof::kHeave] + dz, 0.0, x[SixDof::kPitch] + dtheta, 0.0, 0.0, 0.0,
                           k);
  };
  const double hz = 1e-4, ht = 1e-5;
  const double c33 = -(hull(hz, 0)[2] - hull(-hz, 0)[2]) / (2 * hz);
  const double c35 = -(hull(0, ht)[2] - hull(0, -ht)[2]) / (2 * ht);
  const double c53 = -(hull(hz, 0)[4] - hull(-hz, 0)[4]) / (2 * hz);
  const double c55 = -(hull(0, ht)[4] - hull(0, -ht)[4]) / (2 * ht);
  const ship::RadiationModel &rh = m.heave_radiation(), &rp = m.pitch_radiation(),
                             &rc = m.heave_pitch_radiation();
  const double mass = seiner().mass(), a35 = m.heave_pitch_added_mass();
  using C = std::complex<double>;
  const auto kernel = [](const ship::RadiationMemory& r, C s) {
    const int n = r.order();
    if (n == 0) return C(0.0, 0.0);
    const Eigen::MatrixXcd resolvent =
        (s * Eigen::MatrixXcd::Identity(n, n) - r.A.cast<C>()).inverse();
    return (r.C.cast<C>() * resolvent * r.B.cast<C>())(0, 0);
  };
  const auto det = [&](C s) {
    const C d33 = c33 + s * s * (mass + rh.added_mass_infinity) + s * kernel(rh.memory, s);
    const C d55 =
        c55 + s * s * (m.pitch_inertia() + rp.added_mass_infinity) + s * kernel(rp.memory, s);
    const C d35 = s * s * a35 + s * kernel(rc.memory, s);  // K35 = K53 (zero speed)
    return d33 * d55 - (c35 + d35) * (c53 + d35);
  };
  // Undamped heave natural frequency from the sampled A33(w) (linear interpolation, bisection).
  const auto a33 = [&](double w) {
    for (std::size_t i = 0; i + 1 < rh.omega.size(); ++i)
      if (w <= rh.omega[i + 1]) {
        const double t = (w - rh.omega[i]) / (rh.omega[i + 1] - rh.omega[i]);
        return (1 - t) * rh.added_mass[i] + t * rh.added_mass[i + 1];
      }
    return rh.added_mass.back();
  };
  double lo = rh.omega.front(), hi = rh.omega.back();
  for (int i = 0; i < 60; ++i) {
    const double w = 0.5 * (lo + hi);
    (c33 - w * w * (mass + a33(w)) > 0 ? lo : hi) = w;
  }
  const double omega_n = 0.5 * (lo + hi);
  // Every eigenvalue of the block is a root of det D(s): its characteristic polynomial is
  // det D(s) times the kernels' denominators (degree 4 + the memory orders).
  const double scale = std::abs(c33 * c55);
  C heave(0.0, 0.0);
  for (int i = 0; i < ev.size(); ++i) {
    const C s = ev[i];
    std::cout << "  eigenvalue " << s << ": |det D(s)| / |C33 C55| " << std::abs(det(s)) / scale
              << "\n";
    EXPECT_LT(s.real(), 0.0);
    EXPECT_LT(std::abs(det(s)) / scale, 1e-6);
    if (std::abs(s.imag() - omega_n) < std::abs(heave.imag() - omega_n)) heave = s;
  }
  std::cout << "heave: " << heave.imag()
            << " rad/s; heave alone, undamped, strip theory: " << omega_n << " rad/s\n";
  EXPECT_LT(std::abs(heave.imag() - omega_n) / omega_n, 0.1);
}

}  // namespace

// Irregular seas. One component in following seas is the regular-wave model of its wavelength
// (FourDof's forces by superposition, the wetted-hull wrench with one train: the same to
// rounding at zero trim, wettedhullpressure tests); a sea of several components has exact
// derivatives at any time.
TEST(SixDofIrregularSea, OneComponentIsTheRegularWaveModelOfItsWavelength) {
  const double length = seiner().length();
  const ship::RegularWave wave{0.9 * length, 0.0};
  ship::WaveComponent w;
  w.wave_number = wave.wave_number();
  w.frequency = wave.frequency();
  w.amplitude = 0.8;
  w.phase = 1.1;
  ship::SixDofOptions oi;
  oi.manoeuvring.sea = ship::LongCrestedSea({w});
  const SixDof irregular(seiner(), oi);
  ship::SixDofOptions orr;
  orr.manoeuvring.lambda_over_l = 0.9;
  const SixDof regular(seiner(), orr);
  EXPECT_FALSE(irregular.autonomous());
  ASSERT_EQ(irregular.dim(), regular.dim());
  std::mt19937 rng(21);
  double worst = 0.0;
  for (const double t : {0.0, 55.5}) {
    cont::Vec x = generic_state(rng);
    x[SixDof::kHeading] = 0.0;
    x[SixDof::kPitch] = 0.0;
    cont::Vec xr = x;
    const double xi_i = x[SixDof::kPosition] * irregular.manoeuvring().wavelength() +
                        (irregular.manoeuvring().celerity() - w.frequency / w.wave_number) * t +
                        (w.phase - kPi) / w.wave_number;
    xr[SixDof::kPosition] = xi_i / regular.manoeuvring().wavelength();
    cont::Vec fi(irregular.dim()), fr(regular.dim());
    irregular.rhs(t, x, parameters(0.25, 0.0, 0.0), fi);
    cont::Vec pr = parameters(0.25, 0.0, 2.0 * w.amplitude / regular.manoeuvring().wavelength());
    regular.rhs(0.0, xr, pr, fr);
    for (int j = 1; j < fi.size(); ++j) {
      const double err = std::abs(fi[j] - fr[j]) / std::max(std::abs(fr[j]), 1e-3);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-9) << "t " << t << " state " << regular.state_names()[std::size_t(j)];
    }
  }
  std::cout << "[ SixDof   ] one-component following sea vs the regular-wave model: worst "
               "relative difference "
            << worst << '\n';
}

TEST(SixDofIrregularSea, JacobianMatchesFiniteDifferencesAtAnyTime) {
  ship::IrregularWaveOptions wo;
  wo.components = 8;
  wo.seed = 9;
  ship::SixDofOptions o;
  o.manoeuvring.sea = ship::LongCrestedSea(ship::WaveSpectrum::jonswap(2.5, 7.0), wo);
  const SixDof m(seiner(), o);
  std::mt19937 rng(4);
  for (const double t : {3.0, 250.0}) {
    const cont::Vec x = generic_state(rng);
    const cont::Vec p = parameters(0.3, -0.3, 0.02);
    cont::Mat fx, fp, fx_fd, fp_fd;
    m.jacobian(t, x, p, fx, &fp);
    cont::finite_difference_jacobian(m, t, x, p, fx_fd, &fp_fd);
    for (int j = 0; j < fx.cols(); ++j) {
      const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
      EXPECT_LT((fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6)
          << "t " << t << " column " << m.state_names()[static_cast<std::size_t>(j)];
    }
  }
}

// Diffraction (relative-motion form): the heave force and pitch moment it adds are those of the
// sections' added mass in the incident flow's vertical acceleration following the section. In
// waves twenty times longer than the ship every section sees the flow at G, so the force is the
// global A33(inf) times d xi/dt a omega k cos(k xi_G) (to O((kL)^2, k T)); it vanishes with
// the ship at rest on the wave and is linear in the speed relative to the wave.
TEST(SixDofDiffraction, LongWaveLimitAndTheSpeedRelativeToTheWave) {
  ship::SixDofOptions on, off;
  on.memory = off.memory = false;
  on.manoeuvring.lambda_over_l = off.manoeuvring.lambda_over_l = 20.0;
  off.diffraction = false;
  const SixDof with(seiner(), on), without(seiner(), off);
  const double lambda = with.manoeuvring().wavelength(), k = with.manoeuvring().wave_number();
  const double c = with.manoeuvring().celerity(), omega = k * c;
  const double steepness = 0.01, a = 0.5 * steepness * lambda;
  const double m33 = seiner().mass() + with.heave_radiation().added_mass_infinity;
  const double m55 = with.pitch_inertia() + with.pitch_radiation().added_mass_infinity;
  const double a35 = with.heave_pitch_added_mass();
  // (Z_D, M_D) from the difference of the two models' heave and pitch accelerations.
  const auto diffraction = [&](const cont::Vec& x) {
    cont::Vec f1(with.dim()), f0(without.dim());
    const cont::Vec p = parameters(0.3, 0.0, steepness);
    with.rhs(0.0, x, p, f1);
    without.rhs(0.0, x, p, f0);
    const double dw = f1[SixDof::kHeaveRate] - f0[SixDof::kHeaveRate];
    const double dq = f1[SixDof::kPitchRate] - f0[SixDof::kPitchRate];
    return std::array<double, 2>{m33 * dw + a35 * dq, a35 * dw + m55 * dq};
  };
  cont::Vec x4 = cont::Vec::Zero(8);
  double worst = 0.0;
  for (const double xi_over_lambda : {0.0, 0.2, 0.45})
    for (const double u : {0.0, 4.0, 9.0}) {
      x4[SixDof::kPosition] = xi_over_lambda;
      x4[SixDof::kSurge] = u;
      const std::array<double, 2> d = diffraction(with.state_from(x4));
      const double expected = with.heave_radiation().added_mass_infinity * (u - c) * a * omega * k *
                              std::cos(k * xi_over_lambda * lambda);
      const double scale = with.heave_radiation().added_mass_infinity * c * a * omega * k;
      worst = std::max(worst, std::abs(d[0] - expected) / scale);
      EXPECT_NEAR(d[0], expected, 0.03 * scale) << "xi/lambda " << xi_over_lambda << " u " << u;
    }
  // At rest on the wave (d xi_G/dt = 0) nothing; linear in the relative speed elsewhere.
  x4[SixDof::kPosition] = 0.1;
  x4[SixDof::kSurge] = c;
  const std::array<double, 2> rest = diffraction(with.state_from(x4));
  EXPECT_LT(std::abs(rest[0]), 1e-9 * seiner().mass());
  EXPECT_LT(std::abs(rest[1]), 1e-9 * seiner().mass() * seiner().length());
  x4[SixDof::kSurge] = c - 1.0;
  const std::array<double, 2> d1 = diffraction(with.state_from(x4));
  x4[SixDof::kSurge] = c - 3.0;
  const std::array<double, 2> d3 = diffraction(with.state_from(x4));
  EXPECT_NEAR(d3[0], 3.0 * d1[0], 1e-6 * std::abs(d3[0]));
  EXPECT_NEAR(d3[1], 3.0 * d1[1], 1e-6 * std::abs(d3[1]) + 1e-9);
  std::cout << "[ SixDof   ] diffraction in waves of 20 L against A33(inf) times the flow's "
               "acceleration at G: worst "
            << worst << " of the amplitude\n";
}

TEST(SixDofPid, TheIntegralIsTheLastStateAndTheJacobianExact) {
  ship::SixDofOptions o;
  o.manoeuvring.integral_gain = 0.05;
  const SixDof m(seiner(), o);
  EXPECT_EQ(m.dim(), model().dim() + 1);
  EXPECT_EQ(m.state_names().back(), "chi_error_integral");
  std::mt19937 rng(8);
  cont::Vec x = cont::Vec::Zero(m.dim());
  x.head(model().dim()) = generic_state(rng);
  x[m.dim() - 1] = 1.5;
  const cont::Vec p = parameters(0.3, -0.2, 0.04);
  cont::Mat fx, fp, fx_fd, fp_fd;
  m.jacobian(0.0, x, p, fx, &fp);
  cont::finite_difference_jacobian(m, 0.0, x, p, fx_fd, &fp_fd);
  for (int j = 0; j < fx.cols(); ++j) {
    const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
    EXPECT_LT((fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6) << "column " << j;
  }
  // dI/dt is the heading error (plus the anti-windup term, zero in value below the limit only
  // to the tanh's cubic: checked against the FourDof inside).
  cont::Vec f(m.dim());
  m.rhs(0.0, x, p, f);
  cont::Vec x9(9);
  x9.head(8) = x.head(8);
  x9[8] = x[m.dim() - 1];
  const cont::Vec f9 = m.manoeuvring()(0.0, x9, p);
  EXPECT_NEAR(f[m.dim() - 1], f9[8], 1e-14);
  EXPECT_NEAR(f[SixDof::kRudder], f9[ship::FourDof::kRudder], 1e-14);
}

namespace {

// Yaw fixed (manoeuvring.yaw_fixed): the roll row of the roll-yaw system with r' = 0 imposed,
// chi, r, delta held; everything else the free model's.
TEST(SixDofFixedYaw, JacobianHeldRatesAndTheRollEquation) {
  ship::SixDofOptions o;
  o.manoeuvring.yaw_fixed = true;
  const SixDof m(seiner(), o);
  const SixDof& free = model();
  ASSERT_EQ(m.dim(), free.dim());
  std::mt19937 rng(13);
  double worst = 0.0;
  for (int trial = 0; trial < 2; ++trial) {
    const cont::Vec x = generic_state(rng);
    const cont::Vec p = parameters(0.3 + 0.02 * trial, -0.2, 0.06);
    cont::Mat fx, fp, fx_fd, fp_fd;
    m.jacobian(0.0, x, p, fx, &fp);
    cont::finite_difference_jacobian(m, 0.0, x, p, fx_fd, &fp_fd);
    for (int j = 0; j < fx.cols(); ++j) {
      const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
      const double err = (fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale;
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-6) << "column " << j << " (" << m.state_names()[static_cast<std::size_t>(j)]
                           << ")";
    }
    for (int j = 0; j < fp.cols(); ++j) {
      const double scale = std::max(fp.col(j).cwiseAbs().maxCoeff(), 1e-300);
      EXPECT_LT((fp.col(j) - fp_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6)
          << "parameter " << j;
    }
    cont::Vec f(m.dim());
    m.rhs(0.0, x, p, f);
    for (int i : {SixDof::kHeading, SixDof::kYawRate, SixDof::kRudder}) {
      EXPECT_EQ(f[i], 0.0) << m.state_names()[static_cast<std::size_t>(i)];
      EXPECT_EQ(fx.row(i).cwiseAbs().maxCoeff(), 0.0);
    }
  }

  // At r = 0: every component but the held ones and p' is the free model's, to the last bit.
  // p' is K / I'_xx: at zero trim (I_46 = I_64 = 0) the free model's p' to rounding; at a trim
  // the free model's p' and r' give K = I'_xx p' + I_46 r' (its roll row), and the restrained
  // p' differs from the free one by I_46 r' / I'_xx.
  const ship::Inertia& in = seiner().inertia();
  const double ixx = seiner().mass() * in.roll_radius * in.roll_radius;
  const double iyy = free.pitch_inertia(), jxx = in.roll_added_inertia;
  double level_error = 0.0, trim_error = 0.0, trim_difference = 0.0;
  for (int trial = 0; trial < 3; ++trial) {
    cont::Vec x = generic_state(rng);
    x[SixDof::kYawRate] = 0.0;
    const cont::Vec p = parameters(0.32, -0.3, 0.05);
    for (const bool level : {true, false}) {
      if (level) x[SixDof::kPitch] = 0.0;
      if (!level) x[SixDof::kPitch] = 0.04 * (trial + 1);
      cont::Vec f(m.dim()), g(m.dim());
      m.rhs(0.0, x, p, f);
      free.rhs(0.0, x, p, g);
      for (int i = 0; i < m.dim(); ++i) {
        if (i == SixDof::kHeading || i == SixDof::kYawRate || i == SixDof::kRudder ||
            i == SixDof::kRollRate)
          continue;
        EXPECT_EQ(f[i], g[i]) << m.state_names()[static_cast<std::size_t>(i)];
      }
      const double scale = std::abs(g[SixDof::kRollRate]) + 1e-12;
      if (level) {
        level_error =
            std::max(level_error, std::abs(f[SixDof::kRollRate] - g[SixDof::kRollRate]) / scale);
        continue;
      }
      const double theta = x[SixDof::kPitch], c = std::cos(theta), s = std::sin(theta);
      const double m44 = ixx * c * c + iyy * s * s + jxx;
      const double m46 = 0.5 * (iyy - ixx) * std::sin(2.0 * theta);
      const double k = m44 * g[SixDof::kRollRate] + m46 * g[SixDof::kYawRate];
      trim_error = std::max(trim_error, std::abs(f[SixDof::kRollRate] - k / m44) / scale);
      trim_difference =
          std::max(trim_difference, std::abs(f[SixDof::kRollRate] - g[SixDof::kRollRate]) / scale);
    }
  }
  std::cout << "[ SixDof   ] yaw fixed: AutoDiff vs central differences worst " << worst
            << "; p' against the free model at theta = 0: " << level_error
            << ", against K / I'_xx rebuilt from it at theta != 0: " << trim_error
            << " (the free p' differs by up to " << trim_difference << " of itself)\n";
  EXPECT_LT(level_error, 1e-13);
  EXPECT_LT(trim_error, 1e-10);
  EXPECT_GT(trim_difference, 1e-6);
}

}  // namespace
