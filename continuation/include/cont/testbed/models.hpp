#pragma once
// The textbook models of the testbed (see testbed.hpp), as concrete VectorFields so tests and
// users can construct them directly. All are templated over the scalar type: exact Jacobians.

#include <cmath>

#include "cont/core/autodiff_vector_field.hpp"

namespace cont::testbed {

/// Cusp normal form x' = mu + lambda x - x^3. Folds at mu = +-2 (lambda/3)^(3/2), meeting in
/// the cusp point (mu, lambda) = (0, 0).
class Cusp final : public AutoDiffVectorField<Cusp> {
 public:
  std::string name() const override { return "cusp"; }
  int dim() const override { return 1; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = p[0] + p[1] * x[0] - x[0] * x[0] * x[0];
  }

 private:
  Parameters parameters_{{"mu", -1.0, "-", "unfolding parameter (constant term)"},
                         {"lambda", 1.0, "-", "unfolding parameter (linear term)"}};
};

/// Stuart-Landau oscillator (Hopf normal form) x' = mu x - omega y - x r^2,
/// y' = omega x + mu y - y r^2, r^2 = x^2 + y^2: supercritical Hopf at mu = 0; for mu > 0 the
/// circle r = sqrt(mu) with period 2 pi / omega and Floquet multipliers 1, exp(-2 mu T).
class StuartLandau final : public AutoDiffVectorField<StuartLandau> {
 public:
  std::string name() const override { return "stuart-landau"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "y"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    const S r2 = x[0] * x[0] + x[1] * x[1];
    f[0] = p[0] * x[0] - p[1] * x[1] - x[0] * r2;
    f[1] = p[1] * x[0] + p[0] * x[1] - x[1] * r2;
  }

 private:
  Parameters parameters_{{"mu", -0.5, "1/s", "growth rate (distance from the Hopf point)"},
                         {"omega", 1.0, "rad/s", "angular frequency"}};
};

/// Generalised Hopf (Bautin) normal form: x' = mu x - omega y + x (ell r^2 - r^4),
/// y' = omega x + mu y + y (ell r^2 - r^4). Circles r^2 = (ell +- sqrt(ell^2 + 4 mu)) / 2 with
/// period 2 pi / omega; for ell > 0 the Hopf point mu = 0 is subcritical and the two circles
/// merge in a fold of cycles on mu = -ell^2 / 4, r^2 = ell / 2.
class Bautin final : public AutoDiffVectorField<Bautin> {
 public:
  std::string name() const override { return "bautin"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "y"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    const S r2 = x[0] * x[0] + x[1] * x[1];
    const S g = p[1] * r2 - r2 * r2;
    f[0] = p[0] * x[0] - p[2] * x[1] + x[0] * g;
    f[1] = p[2] * x[0] + p[0] * x[1] + x[1] * g;
  }

 private:
  Parameters parameters_{{"mu", -0.5, "1/s", "linear growth rate"},
                         {"ell", 1.0, "-", "first Lyapunov coefficient (cubic term)"},
                         {"omega", 1.0, "rad/s", "angular frequency"}};
};

/// Damped Mathieu-Duffing oscillator x'' + 2 zeta x' + (a - 2 q cos 2t) x + beta x^3 = 0 in the
/// standard Mathieu form (forcing period pi). The upright solution x = 0 flips (period
/// doubling, 2 pi-antiperiodic Floquet solutions) on the boundaries of the Ince-Strutt tongues;
/// for zeta = 0 the first tongue is bounded by a = 1 -+ q - q^2/8 +- q^3/64 - q^4/1536 + ...
class Mathieu final : public AutoDiffVectorField<Mathieu> {
 public:
  std::string name() const override { return "mathieu"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "v"}; }
  std::optional<double> forcing_period(const Vec&) const override { return 3.14159265358979323846; }
  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::cos;
    f[0] = x[1];
    f[1] =
        -2.0 * p[2] * x[1] - (p[0] - 2.0 * p[1] * cos(2.0 * t)) * x[0] - p[3] * x[0] * x[0] * x[0];
  }

 private:
  Parameters parameters_{{"a", 1.0, "-", "squared natural frequency (Mathieu a)"},
                         {"q", 0.1, "-", "parametric excitation (Mathieu q)"},
                         {"zeta", 0.0, "-", "damping ratio"},
                         {"beta", 1.0, "-", "cubic stiffness"}};
};

/// Roessler (1976): x' = -y - z, y' = x + a y, z' = b + z (x - c). For a = b = 0.2 the
/// periodic orbit born at a Hopf point undergoes a period-doubling cascade as c grows (first
/// doubling near c = 2.83).
class Roessler final : public AutoDiffVectorField<Roessler> {
 public:
  std::string name() const override { return "roessler"; }
  int dim() const override { return 3; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "y", "z"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = -x[1] - x[2];
    f[1] = x[0] + p[0] * x[1];
    f[2] = p[1] + x[2] * (x[0] - p[2]);
  }

 private:
  Parameters parameters_{{"a", 0.2, "-", "linear feedback in y"},
                         {"b", 0.2, "-", "constant injection in z"},
                         {"c", 2.0, "-", "threshold of the z-nonlinearity"}};
};

/// Bogdanov-Takens normal form x' = y, y' = beta1 + beta2 y + x^2 - x y (Kuznetsov 2004,
/// sec. 8.4, s = -1). Fold curve beta1 = 0; Hopf curve beta1 = -beta2^2, beta2 < 0; they meet
/// tangentially at the Bogdanov-Takens point beta1 = beta2 = 0.
class BogdanovTakens final : public AutoDiffVectorField<BogdanovTakens> {
 public:
  std::string name() const override { return "bogdanov-takens"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "y"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = x[1];
    f[1] = p[0] + p[1] * x[1] + x[0] * x[0] - x[0] * x[1];
  }

 private:
  Parameters parameters_{{"beta1", -1.0, "-", "unfolding parameter"},
                         {"beta2", -0.5, "-", "unfolding parameter"}};
};

/// AUTO-07p demo `ab` (Uppal, Ray & Poore 1974): a first-order exothermic reaction A -> B in a
/// continuous stirred tank reactor,
///   u1' = -u1 + D (1 - u1) exp(u2),
///   u2' = -u2 + B D (1 - u1) exp(u2) - alpha u2,
/// u1 conversion, u2 temperature, D Damkoehler number, B heat of reaction, alpha heat transfer.
class ExothermicReaction final : public AutoDiffVectorField<ExothermicReaction> {
 public:
  std::string name() const override { return "ab"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"u1", "u2"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::exp;
    const S reaction = p[0] * (1.0 - x[0]) * exp(x[1]);
    f[0] = -x[0] + reaction;
    f[1] = -x[1] + p[1] * reaction - p[2] * x[1];
  }

 private:
  Parameters parameters_{{"D", 0.0, "-", "Damkoehler number"},
                         {"B", 14.0, "-", "dimensionless heat of reaction"},
                         {"alpha", 2.0, "-", "dimensionless heat-transfer coefficient"}};
};

/// Lorenz (1963): x' = sigma (y - x), y' = rho x - y - x z, z' = x y - beta z.
/// Pitchfork of the origin at rho = 1; Hopf of the nontrivial equilibria at
/// rho = sigma (sigma + beta + 3) / (sigma - beta - 1) (= 470/19 for the classical values).
class Lorenz final : public AutoDiffVectorField<Lorenz> {
 public:
  std::string name() const override { return "lorenz"; }
  int dim() const override { return 3; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "y", "z"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = p[0] * (x[1] - x[0]);
    f[1] = p[1] * x[0] - x[1] - x[0] * x[2];
    f[2] = x[0] * x[1] - p[2] * x[2];
  }

 private:
  Parameters parameters_{{"sigma", 10.0, "-", "Prandtl number"},
                         {"rho", 0.5, "-", "reduced Rayleigh number"},
                         {"beta", 8.0 / 3.0, "-", "aspect-ratio parameter"}};
};

/// Brusselator (Prigogine & Lefever 1968): x' = A - (B + 1) x + x^2 y, y' = B x - x^2 y.
/// Unique equilibrium (A, B/A); Hopf at B = 1 + A^2.
class Brusselator final : public AutoDiffVectorField<Brusselator> {
 public:
  std::string name() const override { return "brusselator"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "y"}; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = p[0] - (p[1] + 1.0) * x[0] + x[0] * x[0] * x[1];
    f[1] = p[1] * x[0] - x[0] * x[0] * x[1];
  }

 private:
  Parameters parameters_{{"A", 1.0, "-", "feed concentration"},
                         {"B", 1.0, "-", "second reactant concentration"}};
};

/// The Bratu (Gelfand) problem -u'' = lambda exp(u) on (0, 1), u(0) = u(1) = 0, by second-order
/// central differences on N interior points, h = 1/(N+1):
///   f_i = (u_{i-1} - 2 u_i + u_{i+1}) / h^2 + lambda exp(u_i).
/// The continuous problem has a fold at lambda* = 3.51383071912516...; the discrete fold
/// converges to it as O(h^2). Tridiagonal Jacobian: sparse path with 3-colour AutoDiff.
class Bratu final : public AutoDiffVectorField<Bratu> {
 public:
  explicit Bratu(int interior_points);
  std::string name() const override { return "bratu"; }
  int dim() const override { return n_; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override;
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::exp;
    const double inv_h2 = (n_ + 1.0) * (n_ + 1.0);
    for (int i = 0; i < n_; ++i) {
      const S left = i > 0 ? x[i - 1] : S(0.0);
      const S right = i + 1 < n_ ? x[i + 1] : S(0.0);
      f[i] = (left - 2.0 * x[i] + right) * inv_h2 + p[0] * exp(x[i]);
    }
  }

 private:
  int n_;
  Parameters parameters_{{"lambda", 0.0, "-", "Frank-Kamenetskii / Bratu parameter"}};
};

// --- Periodically forced and rotating test systems (periodic orbits by shooting and
// collocation). ---

/// Forced damped Duffing oscillator x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t),
/// state (x, v = x'). Periodically forced: forcing period 2 pi / omega. For alpha < 0 < beta a
/// double well (equilibria x = +-sqrt(-alpha / beta) at gamma = 0); the in-well period-1 orbit
/// period-doubles as gamma grows (Holmes 1979; Guckenheimer & Holmes 1983, sec. 2.2).
/// Defaults: delta = 0.3, alpha = -1, beta = 1, gamma = 0, omega = 1.2.
class Duffing final : public AutoDiffVectorField<Duffing> {
 public:
  std::string name() const override { return "duffing"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "v"}; }
  std::optional<double> forcing_period(const Vec& p) const override {
    return 2.0 * 3.14159265358979323846 / p[4];
  }
  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::cos;
    f[0] = x[1];
    f[1] = -p[0] * x[1] - p[1] * x[0] - p[2] * x[0] * x[0] * x[0] + p[3] * cos(p[4] * t);
  }

 private:
  Parameters parameters_{{"delta", 0.3, "-", "linear damping coefficient"},
                         {"alpha", -1.0, "-", "linear stiffness (negative: double well)"},
                         {"beta", 1.0, "-", "cubic stiffness"},
                         {"gamma", 0.0, "-", "forcing amplitude"},
                         {"omega", 1.2, "rad/s", "forcing angular frequency"}};
};

/// Damped pendulum driven by a constant torque x'' + a x' + sin x = g, state (x, v = x'), x an
/// angle (periodic coordinate of period 2 pi). Equilibria sin x = g for |g| < 1 (saddle-node at
/// g = 1). Rotations x(T) = x(0) + 2 pi exist for g above the heteroclinic threshold g_c(a),
/// where the period blows up; for small a, g_c ~ 4 a / pi (Melnikov; energy balance on the
/// undamped separatrix v = 2 cos(x / 2)). Every rotation satisfies 2 pi g = a int_0^T v^2 dt.
class Pendulum final : public AutoDiffVectorField<Pendulum> {
 public:
  std::string name() const override { return "pendulum"; }
  int dim() const override { return 2; }
  const Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"x", "v"}; }
  std::vector<PeriodicCoordinate> periodic_coordinates() const override {
    return {{0, 2.0 * 3.14159265358979323846}};
  }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::sin;
    f[0] = x[1];
    f[1] = p[1] - p[0] * x[1] - sin(x[0]);
  }

 private:
  Parameters parameters_{{"a", 0.1, "1/s", "damping coefficient"},
                         {"g", 0.5, "1/s^2", "constant torque (per unit inertia)"}};
};

}  // namespace cont::testbed
