// FourDof (surge-sway-yaw-roll in regular waves): exact Jacobian against finite differences,
// mirror symmetry, surf-riding fixed points and their fold against Surge1Dof (closed form), and
// the calm-water limit against linear manoeuvring theory (eigenvalues at straight running,
// steady turning for a small rudder angle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <memory>
#include <random>

#include "cont/arclength/settings.hpp"
#include "cont/bifurcation/fold_system.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/finite_difference.hpp"
#include "cont/equilibrium/equilibrium_problem.hpp"
#include "cont/integrate/integrator.hpp"
#include "cont/newton/newton.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/hull/lewis_section.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/models/surge_1dof.hpp"

namespace {

using ship::FourDof;
using ship::kPi;

constexpr double kLambdaOverL = 1.5;
constexpr double kSteepness = 0.03;

// One ship; each model variant is built on first use and kept for the process (the
// hydrostatic tables cost most of the construction; coarser grids than the defaults are enough
// for identities that hold for any grid).
class Models {
 public:
  ship::Ship ship = ship::load_ship("son-nomoto-container");
  double surf_steepness = 0.0;

  Models() {
    surge_ = std::make_unique<ship::Surge1Dof>(ship);
    // The steepness whose surf-riding fold (T(c; n) - R(c) = -f) is at Fn = 0.3: f is
    // proportional to H.
    cont::Vec ps(3);
    ps << 0.3, kLambdaOverL, 1.0;
    const double c = surge_->celerity(ps);
    const double n = surge_->propeller_rate(ps);
    surf_steepness =
        (surge_->resistance()(c) - surge_->thrust()(c, n)) / surge_->surge_force_amplitude_at(ps);
  }
  const ship::Surge1Dof* surge() const { return surge_.get(); }
  const FourDof* smooth() const {
    return get(smooth_, [](ship::FourDofOptions&) {});
  }
  const FourDof* clamp() const {
    return get(clamp_, [](ship::FourDofOptions& o) { o.rudder_limit = ship::RudderLimit::Clamp; });
  }
  const FourDof* frozen() const {
    return get(frozen_, [](ship::FourDofOptions& o) { o.rudder = ship::RudderMode::Frozen; });
  }
  const FourDof* decoupled() const {
    return get(decoupled_, [](ship::FourDofOptions& o) { o.lateral_coupling = false; });
  }
  const FourDof* lift() const {
    return get(lift_, [](ship::FourDofOptions& o) { o.wave_particle_lift = true; });
  }
  // GZ varying along the wave, its table at H/lambda = kOnWaveSteepness (30 deg headings).
  static constexpr double kOnWaveSteepness = 0.05;
  const FourDof* on_wave() const {
    return get(on_wave_, [](ship::FourDofOptions& o) {
      o.restoring = ship::Restoring::OnTheWave;
      o.restoring_steepness = kOnWaveSteepness;
      o.restoring_heels = 36;
      o.restoring_positions = 8;
      o.restoring_headings = 12;
    });
  }

 private:
  template <class Edit>
  const FourDof* get(std::unique_ptr<FourDof>& slot, Edit edit) const {
    if (!slot) {
      ship::FourDofOptions o;
      o.lambda_over_l = kLambdaOverL;
      o.righting_lever_heels = 36;
      o.wave_force_headings = 36;
      edit(o);
      slot = std::make_unique<FourDof>(ship, o);
    }
    return slot.get();
  }
  std::unique_ptr<ship::Surge1Dof> surge_;
  mutable std::unique_ptr<FourDof> smooth_, clamp_, frozen_, decoupled_, on_wave_, lift_;
};

const Models& models() {
  static const Models m;
  return m;
}

cont::Vec params(const FourDof& model, double fn, double course, double steepness,
                 double delta = 0.0) {
  cont::Vec p(model.parameters().size());
  p[FourDof::kFn] = fn;
  p[FourDof::kCourse] = course;
  p[FourDof::kSteepness] = steepness;
  if (model.frozen_rudder()) p[FourDof::kRudderAngle] = delta;
  return p;
}

cont::Vec random_state(const FourDof& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  cont::Vec x(model.dim());
  x[FourDof::kPosition] = 0.5 * uni(rng);
  x[FourDof::kSurge] = model.celerity() * (0.8 + 0.2 * uni(rng));
  x[FourDof::kSway] = 1.5 * uni(rng);
  x[FourDof::kHeading] = 0.5 * uni(rng);
  x[FourDof::kYawRate] = 0.02 * uni(rng);
  x[FourDof::kRoll] = 0.4 * uni(rng);
  x[FourDof::kRollRate] = 0.05 * uni(rng);
  if (!model.frozen_rudder()) x[FourDof::kRudder] = 0.4 * uni(rng);
  return x;
}

// The mirror S: (v, chi, r, phi, p, delta) -> minus themselves, chi_c (and frozen delta) too.
cont::Vec mirror_state(const FourDof& model, cont::Vec x) {
  for (int i :
       {FourDof::kSway, FourDof::kHeading, FourDof::kYawRate, FourDof::kRoll, FourDof::kRollRate})
    x[i] = -x[i];
  if (!model.frozen_rudder()) x[FourDof::kRudder] = -x[FourDof::kRudder];
  return x;
}
cont::Vec mirror_parameters(const FourDof& model, cont::Vec p) {
  p[FourDof::kCourse] = -p[FourDof::kCourse];
  if (model.frozen_rudder()) p[FourDof::kRudderAngle] = -p[FourDof::kRudderAngle];
  return p;
}

// Surge1Dof's fold: T(c; n) - R(c) = -f (the trough-side and crest-side equilibria meet at
// cos(k xi) = 0), n from the quadratic tau0 n^2 + tau1 c n + tau2 c^2 = R(c) - f, then
// Fn = u0(n)/sqrt(gL) with T(u0; n) = R(u0).
double surge_fold_froude_number(const Models& m, double steepness) {
  const ship::Surge1Dof& s = *m.surge();
  cont::Vec ps(3);
  ps << 0.3, kLambdaOverL, steepness;
  const double c = s.celerity(ps);
  const double f = s.surge_force_amplitude_at(ps);
  const ship::ThrustPolynomial& t = s.thrust();
  const double a = t.tau0, b = t.tau1 * c, cc = t.tau2 * c * c - (s.resistance()(c) - f);
  const double n = (-b + std::sqrt(b * b - 4.0 * a * cc)) / (2.0 * a);
  return ship::nominal_froude_number(m.ship, n);
}

double wrap(double x) {
  return x - std::round(x);
}

TEST(FourDof, StatesParametersAndOptions) {
  const Models& m = models();
  EXPECT_EQ(m.smooth()->dim(), 8);
  EXPECT_EQ(m.frozen()->dim(), 7);
  EXPECT_EQ(m.smooth()->parameters().index("chi_c"), FourDof::kCourse);
  EXPECT_EQ(m.frozen()->parameters().index("delta"), FourDof::kRudderAngle);
  EXPECT_EQ(m.smooth()->state_names().back(), "delta");
  ASSERT_EQ(m.frozen()->periodic_coordinates().size(), 2u);
  EXPECT_EQ(m.smooth()->periodic_coordinates().at(0).period, 1.0);
  // Roll damping: the ship's (given, or estimated by Ikeda's method), or the override.
  ship::FourDofOptions damped;
  damped.roll_damping = ship::RollDamping{0.05, 0.0, 0.2};
  damped.righting_lever_heels = 8;
  damped.wave_force_headings = 8;
  const FourDof overridden(m.ship, damped);
  // At zero speed only the linear extinction term damps: -dK/dp = 2 alpha (I_xx + J_xx).
  EXPECT_NEAR(overridden.roll_damping_slope(0.0), 2.0 * 0.05 * overridden.roll_virtual_inertia(),
              1e-12 * overridden.roll_virtual_inertia());
  // No roll damping at all (zero given in the options, no K_p < 0 in the A-2's file; its own
  // roll damping is estimated by Ikeda's method): rejected, naming the missing table.
  ship::FourDofOptions undamped;
  undamped.roll_damping = ship::RollDamping{0.0, 0.0, 1.0};
  try {
    FourDof bad(ship::load_ship("a2-purse-seiner"), undamped);
    FAIL() << "no InputError";
  } catch (const cont::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("roll_damping"), std::string::npos) << e.what();
  }
}

TEST(FourDof, JacobianMatchesFiniteDifferences) {
  const Models& m = models();
  std::mt19937 rng(7);
  double worst = 0.0;
  for (const FourDof* model :
       {m.smooth(), m.clamp(), m.frozen(), m.decoupled(), m.on_wave(), m.lift()})
    for (int trial = 0; trial < 3; ++trial) {
      const cont::Vec x = random_state(*model, rng);
      const cont::Vec p = params(*model, 0.35 + 0.02 * trial, -0.2, kSteepness, 0.1);
      cont::Mat fx, fp, fx_fd, fp_fd;
      model->jacobian(0.0, x, p, fx, &fp);
      cont::finite_difference_jacobian(*model, 0.0, x, p, fx_fd, &fp_fd);
      // Column by column against the scale of the column (the entries span many decades).
      for (int j = 0; j < fx.cols(); ++j) {
        const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
        const double err = (fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale;
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-6) << model->name() << " column " << j;
      }
      for (int j = 0; j < fp.cols(); ++j) {
        const double scale = fp.col(j).cwiseAbs().maxCoeff();
        if (scale == 0.0) continue;
        EXPECT_LT((fp.col(j) - fp_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6)
            << model->name() << " parameter " << j;
      }
    }
  std::cout << "[ FourDof  ] AutoDiff vs central differences: worst relative column error " << worst
            << '\n';
}

TEST(FourDof, MirrorSymmetryMapsTheFieldOntoItself) {
  const Models& m = models();
  std::mt19937 rng(11);
  double worst = 0.0;
  for (const FourDof* model : {m.smooth(), m.clamp(), m.frozen(), m.on_wave(), m.lift()})
    for (int trial = 0; trial < 5; ++trial) {
      cont::Vec x = random_state(*model, rng);
      // The clamp is exercised: a command beyond the rudder limit on every second trial.
      if (trial % 2 == 1) x[FourDof::kHeading] = 1.2;
      const cont::Vec p = params(*model, 0.38, 0.15, 0.05, 0.2);
      const cont::Vec f = (*model)(0.0, x, p);
      const cont::Vec fs = (*model)(0.0, mirror_state(*model, x), mirror_parameters(*model, p));
      const cont::Vec sf = mirror_state(*model, f);
      for (int i = 0; i < model->dim(); ++i) {
        const double err = std::abs(fs[i] - sf[i]) / std::max(std::abs(f[i]), 1e-12);
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-9) << model->name() << " component " << i << ": " << fs[i] << " vs "
                             << sf[i];
      }
    }
  std::cout << "[ FourDof  ] mirror symmetry F(Sx; Sp) = S F(x; p): worst relative error " << worst
            << '\n';
}

// Surf-riding at chi_c = 0: the fixed points of the 4-DOF model (coupled, and with the coupling
// off) are Surge1Dof's, shifted by the hull's Froude-Krylov phase, and so is their fold in Fn.
TEST(FourDof, SurfRidingAtZeroCourseIsSurge1Dof) {
  const Models& m = models();
  const double steepness = m.surf_steepness;
  const double fn_fold = surge_fold_froude_number(m, steepness);
  EXPECT_NEAR(fn_fold, 0.3, 1e-9);
  const double fn = fn_fold + 0.01;
  cont::Vec ps(3);
  ps << fn, kLambdaOverL, steepness;
  const auto surge_points = m.surge()->surf_riding_equilibria(ps);
  ASSERT_EQ(surge_points.size(), 2u);
  // xi_S (Surge1Dof, midship origin, phase absorbed) = xi_G - LCG + theta / k.
  const double k = m.smooth()->wave_number();
  const auto fk = ship::froude_krylov_integrals(m.ship.hull(), k);
  const double theta = std::atan2(fk.sine, fk.cosine);
  const double shift = (-m.ship.loading().lcg + theta / k) / m.smooth()->wavelength();

  cont::NewtonSettings newton;
  newton.residual_tolerance = 1e-12;
  for (const FourDof* model : {m.smooth(), m.decoupled()}) {
    const cont::Vec p = params(*model, fn, 0.0, steepness);
    for (const cont::Vec& xs : surge_points) {
      cont::Vec x0 = cont::Vec::Zero(model->dim());
      x0[FourDof::kPosition] = xs[0] - shift + 1e-3;  // a perturbed start
      x0[FourDof::kSurge] = xs[1] * 1.001;
      const cont::EquilibriumProblem problem(*model, p, {});
      const cont::NewtonResult r = cont::newton_solve(problem, problem.pack(x0, p), newton);
      ASSERT_TRUE(r.converged) << r.diagnostics();
      const cont::Vec x = problem.state(r.u);
      const double residual = (*model)(0.0, x, p).cwiseAbs().maxCoeff();
      std::cout << "[ FourDof  ] " << (model->options().lateral_coupling ? "coupled" : "decoupled")
                << " surf-riding point xi/lambda = " << x[0] << ", u - c = " << x[1] - xs[1]
                << ", |F| = " << residual << '\n';
      EXPECT_LT(residual, 1e-10);
      EXPECT_LT(std::abs(wrap(x[0] + shift - xs[0])), 1e-10);
      EXPECT_LT(std::abs(x[1] - xs[1]), 1e-10 * xs[1]);
      EXPECT_LT(x.tail(6).cwiseAbs().maxCoeff(), 1e-12);
    }
  }

  // The fold in Fn by the minimally augmented system of cont, from a perturbed start near it
  // (Fn + 1e-3, xi/lambda + 1e-3 off the closed form; the borders are the null vectors there).
  for (const FourDof* model : {m.smooth(), m.decoupled()}) {
    const cont::Vec p = params(*model, fn_fold + 1e-3, 0.0, steepness);
    cont::Vec x0 = cont::Vec::Zero(model->dim());
    x0[FourDof::kPosition] = -0.25 - shift + 1e-3;
    x0[FourDof::kSurge] = surge_points[0][1];
    cont::FoldSystem fold(*model, p, {FourDof::kFn}, x0);
    const cont::Vec u0 = fold.equilibria().pack(x0, p);
    const cont::NewtonResult r = cont::newton_solve(fold, u0, newton);
    ASSERT_TRUE(r.converged) << r.diagnostics();
    const double fn_found = r.u[model->dim()];
    std::cout << "[ FourDof  ] fold at chi_c = 0: Fn = " << fn_found << " (Surge1Dof closed form "
              << fn_fold << ", difference " << fn_found - fn_fold << ")\n";
    EXPECT_LT(std::abs(fn_found - fn_fold), 1e-10);
    EXPECT_LT(std::abs(wrap(r.u[0] + shift + 0.25)), 1e-6);  // cos(k xi) = 0, downslope
  }
}

// A surf-riding equilibrium off the symmetry plane (chi_c = -5 deg): Newton converges to a
// fixed point with drift, heel and rudder, residual below 1e-10, delta = -K_P (chi - chi_c).
TEST(FourDof, QuarteringSurfRidingFixedPoint) {
  const Models& m = models();
  const FourDof& model = *m.smooth();
  const double steepness = m.surf_steepness;
  const double fn = surge_fold_froude_number(m, steepness) + 0.03;
  const cont::NewtonSettings newton;
  cont::Vec x = cont::Vec::Zero(8);
  cont::Vec ps(3);
  ps << fn, kLambdaOverL, steepness;
  const auto surge_points = m.surge()->surf_riding_equilibria(ps);
  const auto fk = ship::froude_krylov_integrals(m.ship.hull(), model.wave_number());
  const double shift =
      (-m.ship.loading().lcg + std::atan2(fk.sine, fk.cosine) / model.wave_number()) /
      model.wavelength();
  x[FourDof::kPosition] = surge_points[0][0] - shift;
  x[FourDof::kSurge] = surge_points[0][1];
  // Walk the course out in small steps (natural continuation), Newton at each.
  double course = 0.0;
  for (int step = 1; step <= 5; ++step) {
    course = -step * kPi / 180.0;
    const cont::Vec p = params(model, fn, course, steepness);
    const cont::EquilibriumProblem problem(model, p, {});
    const cont::NewtonResult r = cont::newton_solve(problem, problem.pack(x, p), newton);
    ASSERT_TRUE(r.converged) << "chi_c = " << course << ": " << r.diagnostics();
    x = problem.state(r.u);
  }
  const cont::Vec p = params(model, fn, course, steepness);
  const cont::Vec f = model(0.0, x, p);
  std::cout << "[ FourDof  ] surf-riding at chi_c = -5 deg, Fn " << fn << ": xi/lambda " << x[0]
            << ", v " << x[2] << ", chi " << x[3] * 180 / kPi << " deg, phi " << x[5] * 180 / kPi
            << " deg, delta " << x[7] * 180 / kPi << " deg, |F| " << f.cwiseAbs().maxCoeff()
            << '\n';
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-10);
  // Consequences of F = 0 in closed form: r = p = 0, u cos chi - v sin chi = c, and the
  // rudder at its (smoothly limited) command.
  EXPECT_LT(std::abs(x[FourDof::kYawRate]), 1e-14);
  EXPECT_LT(std::abs(x[FourDof::kRollRate]), 1e-14);
  EXPECT_NEAR(x[1] * std::cos(x[3]) - x[2] * std::sin(x[3]), model.celerity(), 1e-9);
  const double dmax = model.max_rudder_angle();
  EXPECT_NEAR(x[7], dmax * std::tanh(model.rudder_command(x[3], 0.0, course) / dmax), 1e-12);
  EXPECT_GT(std::abs(x[FourDof::kSway]), 1e-4);  // really coupled: the wave pushes sideways
}

// Calm water (H = 0), straight running at the calm-water speed u0 = Fn sqrt(gL): the Jacobian
// splits into (xi, u) and the lateral block, whose eigenvalues are those of the linear
// sway-yaw-roll-rudder system built here from the same derivatives.
TEST(FourDof, CalmWaterCourseStabilityIsLinearTheory) {
  const Models& m = models();
  const FourDof& model = *m.smooth();
  const double fn = 0.25;
  const double u0 = fn * std::sqrt(ship::kGravity * model.length());
  const cont::Vec p = params(model, fn, 0.0, 0.0);
  cont::Vec x = cont::Vec::Zero(8);
  x[FourDof::kSurge] = u0;
  cont::Mat fx;
  model.jacobian(0.0, x, p, fx, nullptr);
  EXPECT_LT(std::abs(model(0.0, x, p)[FourDof::kSurge]), 1e-12);  // T(u0) = R(u0)
  EXPECT_EQ(fx.block(0, 2, 2, 6).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(fx.block(2, 0, 6, 2).cwiseAbs().maxCoeff(), 0.0);

  // Linear theory, dimensional: M dz/dt = A z for z = (v, chi, r, phi, p, delta).
  const double L = model.length(), rho = m.ship.water_density();
  const double q = 0.5 * rho * L * L * u0 * u0;  // (rho/2) L^2 U^2 at U = u0
  const auto D = [&](const char* key) { return model.derivative(key); };
  const double cr = model.rudder_force_coefficient() * u0 * u0;  // dF_N/d delta at 0
  const double gm = model.righting_lever().slope(0.0);
  const ship::Autopilot& ap = m.ship.autopilot();
  cont::Mat A = cont::Mat::Zero(6, 6);
  // sway
  A(0, 0) = q * D("Y_v") / u0;
  A(0, 2) = q * D("Y_r") * L / u0 - model.surge_virtual_mass() * u0;
  A(0, 3) = q * D("Y_phi");
  A(0, 4) = q * D("Y_p") * L / u0;
  A(0, 5) = -cr;
  // yaw angle
  A(1, 2) = 1.0;
  // yaw
  A(2, 0) = q * L * D("N_v") / u0;
  A(2, 2) = q * L * D("N_r") * L / u0;
  A(2, 3) = q * L * D("N_phi");
  A(2, 4) = q * L * D("N_p") * L / u0;
  A(2, 5) = -model.rudder_x() * cr;
  // roll angle
  A(3, 4) = 1.0;
  // roll
  const double mx = model.surge_virtual_mass() - m.ship.mass();
  A(4, 0) = q * L * D("K_v") / u0;
  A(4, 2) = q * L * D("K_r") * L / u0 + mx * model.lateral_force_depth() * u0;
  A(4, 3) = q * L * D("K_phi") - model.weight() * gm;
  const double alpha = m.ship.roll_damping() ? m.ship.roll_damping()->alpha : 0.0;
  A(4, 4) = q * L * D("K_p") * L / u0 - 2.0 * model.roll_virtual_inertia() * alpha;
  A(4, 5) = model.rudder_depth() * cr;
  // steering gear: T_E delta' = -K_P chi - K_D r - delta (tanh'(0) = 1)
  A(5, 1) = -ap.proportional_gain;
  A(5, 2) = -ap.derivative_gain;
  A(5, 5) = -1.0;
  cont::Vec mass(6);
  mass << model.sway_virtual_mass(), 1.0, model.yaw_virtual_inertia(), 1.0,
      model.roll_virtual_inertia(), ap.time_constant;
  const cont::Mat linear = mass.cwiseInverse().asDiagonal() * A;

  const auto sorted_eigenvalues = [](const cont::Mat& a) {
    Eigen::EigenSolver<cont::Mat> es(a);
    std::vector<std::complex<double>> ev(es.eigenvalues().data(),
                                         es.eigenvalues().data() + a.rows());
    std::sort(ev.begin(), ev.end(), [](auto e1, auto e2) {
      return e1.real() < e2.real() || (e1.real() == e2.real() && e1.imag() < e2.imag());
    });
    return ev;
  };
  const auto model_ev = sorted_eigenvalues(fx.block(2, 2, 6, 6));
  const auto linear_ev = sorted_eigenvalues(linear);
  std::cout << "[ FourDof  ] calm-water straight running, Fn 0.25, lateral eigenvalues:";
  double largest = 0.0;
  for (const auto& e : linear_ev) largest = std::max(largest, std::abs(e));
  for (std::size_t i = 0; i < model_ev.size(); ++i) {
    std::cout << ' ' << model_ev[i];
    EXPECT_LT(std::abs(model_ev[i] - linear_ev[i]), 1e-10 * largest) << i;
  }
  std::cout << '\n';
  // With the autopilot the ship keeps its course: every lateral eigenvalue is stable.
  EXPECT_LT(model_ev.back().real(), 0.0);
}

// Calm water, frozen rudder delta: the steady turn (u, v, r, phi constant, p = 0) tends to the
// solution of the linear 3x3 system as delta -> 0, with relative error O(delta^2).
TEST(FourDof, CalmWaterSteadyTurningIsLinearTheory) {
  const Models& m = models();
  const FourDof& model = *m.frozen();
  const double fn = 0.25;
  const double u0 = fn * std::sqrt(ship::kGravity * model.length());
  const double L = model.length(), rho = m.ship.water_density();
  const double q = 0.5 * rho * L * L * u0 * u0;
  const auto D = [&](const char* key) { return model.derivative(key); };
  const double cr = model.rudder_force_coefficient() * u0 * u0;
  const double gm = model.righting_lever().slope(0.0);
  const double mx = model.surge_virtual_mass() - m.ship.mass();
  // Steady linear equations for (v, r, phi): A z = b delta.
  Eigen::Matrix3d A;
  A << q * D("Y_v") / u0, q * D("Y_r") * L / u0 - model.surge_virtual_mass() * u0, q * D("Y_phi"),
      q * L * D("N_v") / u0, q * L * D("N_r") * L / u0, q * L * D("N_phi"), q * L * D("K_v") / u0,
      q * L * D("K_r") * L / u0 + mx * model.lateral_force_depth() * u0,
      q * L * D("K_phi") - model.weight() * gm;
  const Eigen::Vector3d b(cr, model.rudder_x() * cr, -model.rudder_depth() * cr);
  const Eigen::Vector3d per_delta = A.fullPivLu().solve(b);

  // The model's steady turn: Newton on the u, v, r, p equations for (u, v, r, phi).
  const std::array<int, 4> rows{FourDof::kSurge, FourDof::kSway, FourDof::kYawRate,
                                FourDof::kRollRate};
  const std::array<int, 4> cols{FourDof::kSurge, FourDof::kSway, FourDof::kYawRate, FourDof::kRoll};
  std::array<double, 2> errors{};
  const std::array<double, 2> deltas{1e-3, 5e-4};
  for (std::size_t c = 0; c < 2; ++c) {
    const double delta = deltas[c];
    const cont::Vec p = params(model, fn, 0.0, 0.0, delta);
    cont::Vec x = cont::Vec::Zero(7);
    x[FourDof::kSurge] = u0;
    x[FourDof::kSway] = per_delta[0] * delta;
    x[FourDof::kYawRate] = per_delta[1] * delta;
    x[FourDof::kRoll] = per_delta[2] * delta;
    double residual = 1.0;
    for (int it = 0; it < 20 && residual > 1e-14; ++it) {
      cont::Mat fx;
      model.jacobian(0.0, x, p, fx, nullptr);
      const cont::Vec f = model(0.0, x, p);
      Eigen::Matrix4d J;
      Eigen::Vector4d g;
      for (int i = 0; i < 4; ++i) {
        g[i] = f[rows[i]];
        for (int j = 0; j < 4; ++j) J(i, j) = fx(rows[i], cols[j]);
      }
      const Eigen::Vector4d dx = J.fullPivLu().solve(-g);
      for (int j = 0; j < 4; ++j) x[cols[j]] += dx[j];
      residual = dx.cwiseAbs().maxCoeff();
    }
    const cont::Vec f = model(0.0, x, p);
    for (int i : rows) EXPECT_LT(std::abs(f[i]), 1e-12) << i;
    const double r_linear = per_delta[1] * delta;
    errors[c] = std::abs(x[FourDof::kYawRate] / r_linear - 1.0);
    std::cout << "[ FourDof  ] steady turn, delta " << delta << " rad: r = " << x[4]
              << " rad/s (linear " << r_linear << "), v = " << x[2] << " (" << per_delta[0] * delta
              << "), phi = " << x[5] << " (" << per_delta[2] * delta << ")\n";
    EXPECT_GT(x[FourDof::kYawRate], 0.0);  // delta > 0 turns to starboard
  }
  // Second order: halving delta divides the relative error by 4.
  const double ratio = errors[0] / errors[1];
  std::cout << "[ FourDof  ] steady-turn relative error " << errors[0] << " -> " << errors[1]
            << " (ratio " << ratio << ", 4 expected)\n";
  EXPECT_LT(errors[1], 3e-3);
  EXPECT_NEAR(ratio, 4.0, 0.4);
}

}  // namespace

// GZ varying along the wave (Restoring::OnTheWave): at grid nodes the model's GZ is the
// quasi-static GZ on the wave of its reference height computed directly (WaveRightingLeverTable,
// its own equilibria), between heading nodes the tensor spline's error is that of the grid;
// at H = 0 it is the calm-water GZ; the heights between scale the change linearly. And the
// physics: on a crest amidships the ship's righting lever is smaller than in calm water, in a
// trough larger (seed 002 sec. 4, Kerwin 1955).
TEST(FourDof, RestoringOnTheWave) {
  const Models& m = models();
  const FourDof& model = *m.on_wave();
  const ship::ShipHydrostatics h(m.ship);
  const double ref = Models::kOnWaveSteepness;
  const ship::RegularWave wave = ship::RegularWave::from_ratios(m.ship.length(), kLambdaOverL, ref);
  const ship::Attitude upright = h.upright().attitude;
  double node_error = 0.0, between_error = 0.0, gz_scale = 0.0;
  for (double chi_deg : {0.0, -60.0, 15.0, -45.0}) {
    const double chi = chi_deg * kPi / 180.0;
    const ship::WaveRightingLeverTable direct(h.integrator(), h.loading(), wave, chi, 36, 4,
                                              upright, h.equilibrium_options());
    const bool node = std::fmod(std::abs(chi_deg), 30.0) == 0.0;
    for (int i : {3, 18, 20, 24, 30})
      for (int j = 0; j < 4; ++j) {
        const double phi = direct.heels()[static_cast<std::size_t>(i)];
        const double xi = direct.positions()[static_cast<std::size_t>(j)];
        const double err =
            std::abs(model.righting_lever(phi, xi, chi, ref) - direct.values()(i, j));
        gz_scale = std::max(gz_scale, std::abs(direct.values()(i, j)));
        (node ? node_error : between_error) = std::max(node ? node_error : between_error, err);
        // Calm water at H = 0, the change halved at H_ref / 2.
        EXPECT_DOUBLE_EQ(model.righting_lever(phi, xi, chi, 0.0), model.righting_lever()(phi));
        const double calm = model.righting_lever()(phi);
        EXPECT_NEAR(model.righting_lever(phi, xi, chi, 0.5 * ref) - calm,
                    0.5 * (model.righting_lever(phi, xi, chi, ref) - calm), 1e-12);
      }
  }
  std::cout << "[ FourDof  ] GZ on the wave (H/lambda " << ref << "): at grid nodes |error| "
            << node_error << " m, between heading nodes (30 deg grid) " << between_error
            << " m, max |GZ| " << gz_scale << " m\n";
  EXPECT_LT(node_error, 1e-4);  // the coarser waterline cuts of the model's table
  EXPECT_LT(between_error, 0.02 * gz_scale);

  // The largest righting lever over 0-60 deg heel (0.5 deg steps of the spline): lower with a
  // crest amidships, higher with a trough (`capsize ship hydrostatics son-nomoto-container
  // --lambda-over-l 1.5 --steepness 0.05` prints GZmax 0.286, 0.386, 0.443 m for crest, calm
  // and trough from its own equilibria).
  const auto gz_max = [&](double xi, double steepness) {
    double g = 0.0;
    for (int i = 0; i <= 120; ++i)
      g = std::max(g, model.righting_lever(0.5 * i * kPi / 180.0, xi, 0.0, steepness));
    return g;
  };
  const double crest = gz_max(0.5, ref), calm = gz_max(0.0, 0.0), trough = gz_max(0.0, ref);
  std::cout << "[ FourDof  ] GZmax: crest amidships " << crest << " m, calm " << calm
            << " m, trough " << trough << " m\n";
  EXPECT_LT(crest, calm);
  EXPECT_GT(trough, calm);
  EXPECT_NEAR(crest, 0.286, 0.01);
  EXPECT_NEAR(calm, 0.386, 0.01);
  EXPECT_NEAR(trough, 0.443, 0.01);
  // Following sea: the upright ship stays upright (Delta GZ odd in phi at chi = 0).
  for (double xi : {0.1, 0.3, 0.7})
    EXPECT_NEAR(model.righting_lever(0.0, xi, 0.0, ref), 0.0, 1e-12);

  ship::FourDofOptions bad;
  bad.restoring = ship::Restoring::OnTheWave;
  EXPECT_THROW(FourDof(m.ship, bad), cont::InputError);  // no reference steepness
}

// The lift due to the wave particle velocity (slender-body theory) of a box barge: m(x) is
// constant (one Lewis section) along the hull, so the integrals of FourDof's formula have closed
// forms: with A = omega zeta_w sin(chi) e^{-kT/2}, phase(x) = k xi_G + k cos(chi) x,
//   Y_L = A m [-k xi' int sin(phase) dx + u cos(phase(x_A))],
//   N_L = A m [-k xi' int x sin(phase) dx + u int cos(phase) dx + u x_A cos(phase(x_A))],
// xi' = d xi_G/dt, K_L = -z_H Y_L. The model's (the field with the lift minus without, times
// the virtual inertias) against them; zero at chi = 0, linear in H.
TEST(FourDof, WaveParticleLiftOfABoxBarge) {
  const ship::Ship barge = ship::load_ship("box-barge");
  ship::FourDofOptions o;
  o.lambda_over_l = 1.5;
  o.righting_lever_heels = 36;
  o.wave_force_headings = 36;
  const FourDof plain(barge, o);
  o.wave_particle_lift = true;
  const FourDof lifted(barge, o);

  const double length = 50.0, breadth = 10.0, draught = 2.5, rho = barge.water_density();
  const double k = lifted.wave_number(), omega = k * lifted.celerity();
  const double m = ship::lewis_section(0.5 * breadth, draught, 1.0).sway_added_mass(rho);
  double worst = 0.0;
  for (double chi : {-0.3, 0.2, 1.0}) {
    cont::Vec x = cont::Vec::Zero(8);
    x[FourDof::kPosition] = 0.13;
    x[FourDof::kSurge] = 0.9 * lifted.celerity();
    x[FourDof::kSway] = 0.4;
    x[FourDof::kHeading] = chi;
    const double steepness = 0.04;
    const cont::Vec p = params(lifted, 0.3, chi, steepness);
    const cont::Vec df = lifted(0.0, x, p) - plain(0.0, x, p);
    const double y = df[FourDof::kSway] * lifted.sway_virtual_mass();
    const double n = df[FourDof::kYawRate] * lifted.yaw_virtual_inertia();
    const double kk = df[FourDof::kRollRate] * lifted.roll_virtual_inertia();

    const double zeta = 0.5 * steepness * lifted.wavelength(), u = x[FourDof::kSurge];
    const double xi_g = x[FourDof::kPosition] * lifted.wavelength();
    const double xi_rate =
        u * std::cos(chi) - x[FourDof::kSway] * std::sin(chi) - lifted.celerity();
    const double a = omega * zeta * std::sin(chi) * std::exp(-0.5 * k * draught);
    const double kx = k * std::cos(chi), xa = -0.5 * length, xf = 0.5 * length;  // LCG 0
    const auto phase = [&](double xx) { return k * xi_g + kx * xx; };
    const double int_sin = (std::cos(phase(xa)) - std::cos(phase(xf))) / kx;
    const double int_cos = (std::sin(phase(xf)) - std::sin(phase(xa))) / kx;
    const auto x_sin = [&](double xx) {
      return -xx * std::cos(phase(xx)) / kx + std::sin(phase(xx)) / (kx * kx);
    };
    const double int_x_sin = x_sin(xf) - x_sin(xa);
    const double y_exact = a * m * (-k * xi_rate * int_sin + u * std::cos(phase(xa)));
    const double n_exact =
        a * m * (-k * xi_rate * int_x_sin + u * int_cos + u * xa * std::cos(phase(xa)));
    const double y_err = std::abs(y - y_exact) / std::abs(y_exact);
    const double n_err = std::abs(n - n_exact) / std::abs(n_exact);
    worst = std::max({worst, y_err, n_err});
    EXPECT_LT(y_err, 2e-3) << "chi " << chi << ": Y_L " << y << " vs " << y_exact;
    EXPECT_LT(n_err, 2e-3) << "chi " << chi << ": N_L " << n << " vs " << n_exact;
    EXPECT_NEAR(kk, -lifted.lateral_force_depth() * y, 1e-9 * std::abs(kk) + 1e-12);
    // Linear in the wave height, absent in following seas.
    const cont::Vec p2 = params(lifted, 0.3, chi, 2.0 * steepness);
    const cont::Vec df2 = lifted(0.0, x, p2) - plain(0.0, x, p2);
    EXPECT_NEAR(df2[FourDof::kSway], 2.0 * df[FourDof::kSway], 1e-9 * std::abs(df[FourDof::kSway]));
    x[FourDof::kHeading] = 0.0;
    const cont::Vec d0 = lifted(0.0, x, p) - plain(0.0, x, p);
    EXPECT_EQ(d0[FourDof::kSway], 0.0);
    EXPECT_EQ(d0[FourDof::kYawRate], 0.0);
  }
  std::cout << "[ FourDof  ] slender-body wave lift of the box barge against the closed form: "
               "worst relative error "
            << worst << " (m = " << m << " kg/m)\n";
}

// Irregular seas: the wave forces are linear in the elevation, so a sea of one component is the
// regular-wave model of that component's wavelength with G at the component's xi_i = xi_G +
// (c - omega_i/k_i) t + (eps_i - pi)/k_i; this checks the superposition's kinematics (drift and
// phase) against the autonomous model built independently at the other wavelength.
TEST(FourDofIrregularSea, OneComponentIsTheRegularWaveModelOfItsWavelength) {
  const Models& m = models();
  const double length = m.ship.length();
  ship::FourDofOptions o;
  o.lambda_over_l = kLambdaOverL;
  o.righting_lever_heels = 36;
  o.wave_force_headings = 36;
  double worst = 0.0;
  for (const double lambda_i_over_l : {kLambdaOverL, 0.8}) {
    const ship::RegularWave wave{lambda_i_over_l * length, 0.0};
    ship::WaveComponent w;
    w.wave_number = wave.wave_number();
    w.frequency = wave.frequency();
    w.amplitude = 1.7;  // [m]
    w.phase = 2.3;
    ship::FourDofOptions oi = o;
    oi.sea = ship::LongCrestedSea({w});
    const FourDof irregular(m.ship, oi);
    EXPECT_FALSE(irregular.autonomous());
    ship::FourDofOptions orr = o;
    orr.lambda_over_l = lambda_i_over_l;
    const FourDof regular(m.ship, orr);
    EXPECT_TRUE(regular.autonomous());
    std::mt19937 rng(11);
    for (const double t : {0.0, 37.0, 613.5}) {
      const cont::Vec x = random_state(irregular, rng);
      cont::Vec xr = x;
      const double xi_i = x[FourDof::kPosition] * irregular.wavelength() +
                          (irregular.celerity() - w.frequency / w.wave_number) * t +
                          (w.phase - kPi) / w.wave_number;
      xr[FourDof::kPosition] = xi_i / regular.wavelength();
      const cont::Vec pi = params(irregular, 0.3, -0.3, 0.0);
      const cont::Vec pr = params(regular, 0.3, -0.3, 2.0 * w.amplitude / regular.wavelength());
      cont::Vec fi(irregular.dim()), fr(regular.dim());
      irregular.rhs(t, x, pi, fi);
      regular.rhs(0.0, xr, pr, fr);
      // All but d xi/dt (the frames move at different celerities).
      for (int j = 1; j < fi.size(); ++j) {
        const double err = std::abs(fi[j] - fr[j]) / std::max(std::abs(fr[j]), 1e-3);
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-9) << "lambda_i/L " << lambda_i_over_l << " t " << t << " state " << j;
      }
      // The wave force does act: at zero amplitude the accelerations differ.
      cont::Vec f0(regular.dim());
      regular.rhs(0.0, xr, params(regular, 0.3, -0.3, 0.0), f0);
      EXPECT_GT(std::abs(f0[FourDof::kSurge] - fr[FourDof::kSurge]), 1e-3);
    }
  }
  std::cout << "[ FourDof  ] one-component sea against the regular-wave model of its wavelength: "
               "worst relative difference "
            << worst << '\n';
}

TEST(FourDofIrregularSea, JacobianAndSuperpositionAtAnyTime) {
  const Models& m = models();
  ship::FourDofOptions o;
  o.lambda_over_l = kLambdaOverL;
  o.righting_lever_heels = 36;
  o.wave_force_headings = 36;
  ship::IrregularWaveOptions wo;
  wo.components = 12;
  wo.seed = 5;
  const ship::LongCrestedSea sea(ship::WaveSpectrum::jonswap(4.0, 11.0), wo);
  ship::FourDofOptions oi = o;
  oi.sea = sea;
  const FourDof irregular(m.ship, oi);
  EXPECT_EQ(irregular.sea_components(), 12);
  std::mt19937 rng(3);
  // Exact Jacobian at t != 0.
  for (const double t : {12.5, 400.0}) {
    const cont::Vec x = random_state(irregular, rng);
    const cont::Vec p = params(irregular, 0.3, -0.2, kSteepness);
    cont::Mat fx, fp, fx_fd, fp_fd;
    irregular.jacobian(t, x, p, fx, &fp);
    cont::finite_difference_jacobian(irregular, t, x, p, fx_fd, &fp_fd);
    for (int j = 0; j < fx.cols(); ++j) {
      const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
      EXPECT_LT((fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6) << "column " << j;
    }
  }
  // Superposition: the accelerations of regular wave + sea minus those of the regular wave
  // alone are the sum over the components of the one-component seas' minus calm water.
  const cont::Vec x = random_state(irregular, rng);
  const double t = 91.0;
  const cont::Vec p = params(irregular, 0.3, -0.2, kSteepness);
  const FourDof& regular = *m.smooth();
  cont::Vec f(8), f_regular(8), f_calm(8), sum = cont::Vec::Zero(8);
  irregular.rhs(t, x, p, f);
  regular.rhs(t, x, p, f_regular);
  regular.rhs(t, x, params(regular, 0.3, -0.2, 0.0), f_calm);
  for (const ship::WaveComponent& w : sea.components()) {
    ship::FourDofOptions o1 = o;
    o1.sea = ship::LongCrestedSea({w});
    const FourDof one(m.ship, o1);
    cont::Vec f1(8);
    one.rhs(t, x, params(one, 0.3, -0.2, 0.0), f1);
    sum += f1 - f_calm;
  }
  for (int j = 1; j < 8; ++j)
    EXPECT_NEAR(f[j] - f_regular[j], sum[j], 1e-10 * std::max(std::abs(sum[j]), 1e-3))
        << "state " << j;
}

TEST(FourDofIrregularSea, RejectsWhatItCannotModel) {
  const Models& m = models();
  ship::FourDofOptions o;
  o.sea = ship::LongCrestedSea(ship::WaveSpectrum::jonswap(3.0, 10.0));
  o.wave_particle_lift = true;
  EXPECT_THROW(FourDof(m.ship, o), cont::InputError);
  ship::IrregularWaveOptions shallow;
  shallow.depth = 20.0;
  shallow.components = 5;
  ship::FourDofOptions o2;
  o2.sea = ship::LongCrestedSea(ship::WaveSpectrum::jonswap(3.0, 10.0), shallow);
  EXPECT_THROW(FourDof(m.ship, o2), cont::InputError);
}

// PID autopilot: exact Jacobian and the mirror symmetry with the integral state (odd), and the
// point of the integral action: at a quartering surf-riding equilibrium the PD autopilot keeps
// a steady heading error (the wave's yaw moment needs a steady rudder angle, K_P e = -delta),
// the PID autopilot none (its integral holds the rudder).
TEST(FourDofPid, JacobianSymmetryAndNoSteadyHeadingError) {
  const Models& m = models();
  ship::FourDofOptions o;
  o.lambda_over_l = kLambdaOverL;
  o.righting_lever_heels = 36;
  o.wave_force_headings = 36;
  o.integral_gain = 0.05;
  const FourDof pid(m.ship, o);
  ASSERT_EQ(pid.dim(), 9);
  EXPECT_EQ(pid.state_names().back(), "chi_error_integral");
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    cont::Vec x = cont::Vec::Zero(9);
    x.head(8) = random_state(*m.smooth(), rng);
    x[FourDof::kHeadingErrorIntegral] = 2.0 * (trial - 1);
    const cont::Vec p = params(pid, 0.35, -0.2, kSteepness);
    cont::Mat fx, fp, fx_fd, fp_fd;
    pid.jacobian(0.0, x, p, fx, &fp);
    cont::finite_difference_jacobian(pid, 0.0, x, p, fx_fd, &fp_fd);
    for (int j = 0; j < fx.cols(); ++j) {
      const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
      EXPECT_LT((fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6) << "column " << j;
    }
    // Mirror: the integral is odd like the heading error.
    cont::Vec xm = x;
    xm.head(8) = mirror_state(*m.smooth(), x.head(8));
    xm[8] = -x[8];
    const cont::Vec f = pid(0.0, x, p), fm = pid(0.0, xm, mirror_parameters(pid, p));
    cont::Vec sf = f;
    sf.head(8) = mirror_state(*m.smooth(), f.head(8));
    sf[8] = -f[8];
    EXPECT_LT((fm - sf).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + f.cwiseAbs().maxCoeff()));
  }

  // Surf-riding at chi_c = -5 deg: the PD equilibrium (as in QuarteringSurfRidingFixedPoint),
  // then the PID one from it with I = -delta / K_I, course walked out the same way.
  const FourDof& pd = *m.smooth();
  const double steepness = m.surf_steepness;
  const double fn = surge_fold_froude_number(m, steepness) + 0.03;
  cont::Vec ps(3);
  ps << fn, kLambdaOverL, steepness;
  const auto surge_points = m.surge()->surf_riding_equilibria(ps);
  const auto fk = ship::froude_krylov_integrals(m.ship.hull(), pd.wave_number());
  const double shift =
      (-m.ship.loading().lcg + std::atan2(fk.sine, fk.cosine) / pd.wave_number()) / pd.wavelength();
  cont::Vec x = cont::Vec::Zero(8);
  x[FourDof::kPosition] = surge_points[0][0] - shift;
  x[FourDof::kSurge] = surge_points[0][1];
  cont::Vec xi = cont::Vec::Zero(9);
  xi.head(8) = x;
  const cont::NewtonSettings newton;
  double course = 0.0;
  for (int step = 1; step <= 5; ++step) {
    course = -step * kPi / 180.0;
    const cont::Vec pa = params(pd, fn, course, steepness);  // the problems keep a reference
    const cont::EquilibriumProblem a(pd, pa, {});
    const cont::NewtonResult ra = cont::newton_solve(a, a.pack(x, pa), newton);
    ASSERT_TRUE(ra.converged) << ra.diagnostics();
    x = a.state(ra.u);
    const cont::Vec pb = params(pid, fn, course, steepness);
    const cont::EquilibriumProblem b(pid, pb, {});
    const cont::NewtonResult rb = cont::newton_solve(b, b.pack(xi, pb), newton);
    ASSERT_TRUE(rb.converged) << rb.diagnostics();
    xi = b.state(rb.u);
  }
  const double error_pd = x[FourDof::kHeading] - course;
  const double error_pid = xi[FourDof::kHeading] - course;
  std::cout << "[ FourDof  ] surf-riding at chi_c = -5 deg: heading error PD "
            << error_pd * 180 / kPi << " deg (rudder " << x[FourDof::kRudder] * 180 / kPi
            << " deg), PID " << error_pid * 180 / kPi << " deg (rudder "
            << xi[FourDof::kRudder] * 180 / kPi << " deg, I " << xi[8] << " rad s)\n";
  EXPECT_GT(std::abs(error_pd), 1e-3);
  EXPECT_LT(std::abs(error_pid), 1e-3 * std::abs(error_pd));
  EXPECT_LT(pid(0.0, xi, params(pid, fn, course, steepness)).cwiseAbs().maxCoeff(), 1e-10);
}

namespace {

// The yaw-restrained variants of the test models (FourDofOptions::yaw_fixed; seed 000 sec. 6b).
std::unique_ptr<FourDof> fixed_yaw_model(ship::RudderMode rudder, double integral_gain) {
  ship::FourDofOptions o;
  o.lambda_over_l = kLambdaOverL;
  o.righting_lever_heels = 36;
  o.wave_force_headings = 36;
  o.rudder = rudder;
  o.integral_gain = integral_gain;
  o.yaw_fixed = true;
  return std::make_unique<FourDof>(models().ship, o);
}

cont::Vec fixed_yaw_state(const FourDof& model, std::mt19937& rng) {
  cont::Vec x = cont::Vec::Zero(model.dim());
  x.head(model.frozen_rudder() ? 7 : 8) =
      random_state(model.frozen_rudder() ? *models().frozen() : *models().smooth(), rng);
  if (model.pid()) x[FourDof::kHeadingErrorIntegral] = 1.5;
  return x;
}

}  // namespace

// Yaw fixed: the Jacobian is still exact (the held rows are zero), for the autopilot, frozen and
// PID variants, and the mirror symmetry still holds.
TEST(FourDofFixedYaw, JacobianMatchesFiniteDifferencesAndMirrorSymmetry) {
  std::mt19937 rng(17);
  double worst = 0.0;
  for (const auto& [rudder, gain] :
       {std::pair{ship::RudderMode::Autopilot, 0.0}, std::pair{ship::RudderMode::Frozen, 0.0},
        std::pair{ship::RudderMode::Autopilot, 0.05}}) {
    const std::unique_ptr<FourDof> model = fixed_yaw_model(rudder, gain);
    ASSERT_TRUE(model->yaw_fixed());
    EXPECT_EQ(model->dim(), model->frozen_rudder() ? 7 : (gain > 0.0 ? 9 : 8));  // unchanged
    for (int trial = 0; trial < 3; ++trial) {
      const cont::Vec x = fixed_yaw_state(*model, rng);
      const cont::Vec p = params(*model, 0.35 + 0.02 * trial, -0.2, kSteepness, 0.1);
      cont::Mat fx, fp, fx_fd, fp_fd;
      model->jacobian(0.0, x, p, fx, &fp);
      cont::finite_difference_jacobian(*model, 0.0, x, p, fx_fd, &fp_fd);
      for (int j = 0; j < fx.cols(); ++j) {
        const double scale = std::max(fx.col(j).cwiseAbs().maxCoeff(), 1e-300);
        const double err = (fx.col(j) - fx_fd.col(j)).cwiseAbs().maxCoeff() / scale;
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-6) << "column " << j;
      }
      for (int j = 0; j < fp.cols(); ++j) {
        const double scale = fp.col(j).cwiseAbs().maxCoeff();
        if (scale == 0.0) continue;
        EXPECT_LT((fp.col(j) - fp_fd.col(j)).cwiseAbs().maxCoeff() / scale, 1e-6)
            << "parameter " << j;
      }
      // The held rows are exactly zero in the AutoDiff Jacobian.
      for (int i : {FourDof::kHeading, FourDof::kYawRate})
        EXPECT_EQ(fx.row(i).cwiseAbs().maxCoeff(), 0.0) << "row " << i;
      if (!model->frozen_rudder()) {
        EXPECT_EQ(fx.row(FourDof::kRudder).cwiseAbs().maxCoeff(), 0.0);
      }
      // Mirror (FourDof, the integral odd like the heading error).
      const auto mirror = [&](const cont::Vec& v) {
        cont::Vec m = v;
        m.head(model->frozen_rudder() ? 7 : 8) =
            mirror_state(model->frozen_rudder() ? *models().frozen() : *models().smooth(),
                         v.head(model->frozen_rudder() ? 7 : 8));
        if (model->pid()) m[8] = -v[8];
        return m;
      };
      const cont::Vec f = (*model)(0.0, x, p);
      const cont::Vec fm = (*model)(0.0, mirror(x), mirror_parameters(*model, p));
      EXPECT_LT((fm - mirror(f)).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + f.cwiseAbs().maxCoeff()));
    }
  }
  std::cout << "[ FourDof  ] yaw fixed, AutoDiff vs central differences: worst relative column "
               "error "
            << worst << '\n';
}

// The restraint holds chi, r, delta and I (rates exactly 0 at any state); at r = 0 (the
// restrained ship's yaw rate) surge, sway and roll are the free model's at the same state.
TEST(FourDofFixedYaw, HeldRatesAndTheFreeModelsSurgeSwayAndRoll) {
  std::mt19937 rng(23);
  const std::unique_ptr<FourDof> fixed = fixed_yaw_model(ship::RudderMode::Autopilot, 0.0);
  const std::unique_ptr<FourDof> frozen = fixed_yaw_model(ship::RudderMode::Frozen, 0.0);
  for (const auto& [model, free] :
       {std::pair{fixed.get(), models().smooth()}, std::pair{frozen.get(), models().frozen()}})
    for (int trial = 0; trial < 4; ++trial) {
      cont::Vec x = random_state(*free, rng);
      const cont::Vec p = params(*model, 0.33, 0.4, 0.04, -0.15);
      const cont::Vec f = (*model)(0.0, x, p);
      EXPECT_EQ(f[FourDof::kHeading], 0.0);
      EXPECT_EQ(f[FourDof::kYawRate], 0.0);
      if (!model->frozen_rudder()) {
        EXPECT_EQ(f[FourDof::kRudder], 0.0);
      }
      x[FourDof::kYawRate] = 0.0;
      const cont::Vec g = (*model)(0.0, x, p), h = (*free)(0.0, x, p);
      EXPECT_NE(h[FourDof::kYawRate], 0.0);  // the free ship would turn
      for (int i : {FourDof::kPosition, FourDof::kSurge, FourDof::kSway, FourDof::kRoll,
                    FourDof::kRollRate})
        EXPECT_EQ(g[i], h[i]) << "component " << i;  // the same forces, to the last bit
    }
  // PID: the integral is held too.
  const std::unique_ptr<FourDof> pid = fixed_yaw_model(ship::RudderMode::Autopilot, 0.05);
  const cont::Vec x = fixed_yaw_state(*pid, rng);
  const cont::Vec f = (*pid)(0.0, x, params(*pid, 0.33, 0.4, 0.04));
  EXPECT_EQ(f[FourDof::kRudder], 0.0);
  EXPECT_EQ(f[FourDof::kHeadingErrorIntegral], 0.0);
}

// Rudder held, yaw free (seed 000 sec. 6a): only the rudder (and the PID integral) is held; every
// other rate is the autopilot model's to the last bit, the yaw acceleration included.
TEST(FourDofRudderHeld, HoldsTheRudderAndLeavesTheYawFree) {
  std::mt19937 rng(29);
  for (double gain : {0.0, 0.05}) {
    ship::FourDofOptions o;
    o.lambda_over_l = kLambdaOverL;
    o.righting_lever_heels = 36;
    o.wave_force_headings = 36;
    o.integral_gain = gain;
    const FourDof steered(models().ship, o);
    o.rudder_held = true;
    const FourDof held(models().ship, o);
    for (int trial = 0; trial < 4; ++trial) {
      cont::Vec x = cont::Vec::Zero(held.dim());
      x.head(8) = random_state(*models().smooth(), rng);
      if (held.pid()) x[FourDof::kHeadingErrorIntegral] = 0.7;
      const cont::Vec p = params(held, 0.33, 0.4, 0.04);
      const cont::Vec f = held(0.0, x, p), g = steered(0.0, x, p);
      EXPECT_EQ(f[FourDof::kRudder], 0.0);
      EXPECT_NE(g[FourDof::kRudder], 0.0);  // the autopilot would move it
      if (held.pid()) {
        EXPECT_EQ(f[FourDof::kHeadingErrorIntegral], 0.0);
      }
      for (int i = 0; i < FourDof::kRudder; ++i) EXPECT_EQ(f[i], g[i]) << "component " << i;
      cont::Mat j;
      held.jacobian(0.0, x, p, j, nullptr);
      EXPECT_EQ(j.row(FourDof::kRudder).norm(), 0.0);
      EXPECT_NE(j(FourDof::kYawRate, FourDof::kYawRate), 0.0);
    }
  }
}

// In quartering regular waves (chi_c = 30 deg, H/lambda = 0.03, Fn 0.3) the restrained ship
// keeps its heading exactly while it sways and rolls; the free-running one with its autopilot
// is turned by the wave's yaw moment.
TEST(FourDofFixedYaw, QuarteringWavesHoldTheHeading) {
  const std::unique_ptr<FourDof> fixed = fixed_yaw_model(ship::RudderMode::Autopilot, 0.0);
  const FourDof& free = *models().smooth();
  const double course = 30.0 * kPi / 180.0;
  cont::Vec x0 = cont::Vec::Zero(8);
  x0[FourDof::kPosition] = 0.5;
  x0[FourDof::kSurge] = 0.3 * std::sqrt(ship::kGravity * models().ship.length());
  x0[FourDof::kHeading] = course;
  x0[FourDof::kRoll] = 2.0 * kPi / 180.0;
  cont::IntegrationRequest request;
  for (int i = 1; i <= 200; ++i) request.output_times.push_back(0.5 * i);
  double heading_fixed = 0.0, heading_free = 0.0, roll_fixed = 0.0, sway_fixed = 0.0;
  for (const FourDof* model : {static_cast<const FourDof*>(fixed.get()), &free}) {
    const cont::Integrator integrator(*model, params(*model, 0.3, course, kSteepness));
    const cont::Trajectory run = integrator.run(0.0, x0, 100.0, request);
    ASSERT_EQ(run.outputs.size(), 200u);
    for (const cont::TrajectoryPoint& point : run.outputs) {
      const double deviation = std::abs(point.x[FourDof::kHeading] - course);
      if (model == &free) {
        heading_free = std::max(heading_free, deviation);
        continue;
      }
      heading_fixed = std::max(heading_fixed, deviation);
      EXPECT_EQ(point.x[FourDof::kYawRate], 0.0) << point.t;
      EXPECT_EQ(point.x[FourDof::kRudder], 0.0) << point.t;
      roll_fixed = std::max(roll_fixed, std::abs(point.x[FourDof::kRoll]));
      sway_fixed = std::max(sway_fixed, std::abs(point.x[FourDof::kSway]));
    }
  }
  std::cout << "[ FourDof  ] quartering waves, 100 s: max |chi - chi_c| yaw fixed "
            << heading_fixed * 180 / kPi << " deg (max |phi| " << roll_fixed * 180 / kPi
            << " deg, max |v| " << sway_fixed << " m/s), free " << heading_free * 180 / kPi
            << " deg\n";
  EXPECT_EQ(heading_fixed, 0.0);
  EXPECT_GT(heading_free, 0.1 * kPi / 180.0);
  EXPECT_GT(sway_fixed, 1e-3);  // the other modes move
  EXPECT_GT(roll_fixed, 0.5 * kPi / 180.0);
}
