#pragma once
// Low cycle resonance of Roll1Dof by first-order averaging (seed 002 eq. 4.2-4.4, appendix A;
// Sadakane 1986), in two forms.
//
// Roll1DofSlowForm: eq. (4.1) rewritten exactly (variation of parameters, no approximation) in
// the slow variables (a, b) of
//
//   phi = a cos(w t) + b sin(w t),  phi' = -a w sin(w t) + b w cos(w t),  w = w_e / 2 = nu omega,
//
//   a' = -G sin(w t) / w,   b' = G cos(w t) / w,
//   G = w^2 phi - 2 alpha phi' - c2 phi'|phi'| - omega^2 (1 + M cos 2wt) phi - omega^2 beta phi^3
//       + omega^2 e sin 2wt,
//
// a periodically forced system of period 2 pi / w (two encounter periods) in standard form:
// its right-hand side is small when alpha, M, beta A^2 and nu - 1 are. cont::AveragedVectorField
// of it is Roll1DofAveraged (checked in the tests).
//
// Roll1DofAveraged: the average of the slow form over 2 pi / w in closed form, Cartesian and
// regular at A = 0 (digest 4.5, [DERIVED]; every average re-derived in the comments of
// roll_1dof_averaged.cpp). With A^2 = a^2 + b^2 (phi = A cos(w t - eps), a = A cos eps,
// b = A sin eps):
//
//   a' = -alpha_A a - (Delta + m) b,     b' = -alpha_A b + (Delta - m) a,
//   Delta = w / 2 - (omega^2 / (2 w)) (1 + (3/4) beta A^2),   m = omega^2 M / (4 w),
//   alpha_A = alpha + (4 / (3 pi)) c2 w A        (quadratic damping, <|sin|^3> = 4 / (3 pi)).
//
// In polar form (c2 = 0) this is seed 002 (4.3)-(4.4): A' = -alpha A - m A sin 2 eps,
// eps' = Delta - m cos 2 eps (the OCR's "A' = -alpha - ..." lacks the factor A). The excitation
// e averages out (<sin 2wt sin wt> = <sin 2wt cos wt> = 0): existence and stability of low cycle
// resonance do not depend on it, and heading enters only through M (seed 002 sec. 4).
// Same parameters as Roll1Dof (roll_excitation is accepted and unused).
//
// Closed forms (c2 = 0; nu = w / omega): the upright state a = b = 0 has eigenvalues
// -alpha +- sqrt(m^2 - Delta_0^2), Delta_0 = w/2 - omega^2/(2w), so it is unstable iff
// m^2 > alpha^2 + Delta_0^2 (at nu = 1: M > 4 alpha / omega); non-trivial steady states have
//   sin 2 eps = -4 nu alpha / (omega M),   (3/2) beta A^2 = 2 (nu^2 - 1) -+ sqrt(M^2 - (4 nu alpha
//   / omega)^2).

#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <vector>

#include "cont/core/autodiff_vector_field.hpp"
#include "ship/detail/scalar.hpp"
#include "ship/models/roll_1dof.hpp"

namespace ship {

class Roll1DofSlowForm : public cont::AutoDiffVectorField<Roll1DofSlowForm> {
 public:
  enum Index { kCosine = 0, kSine = 1 };
  using ParameterIndex = Roll1Dof::ParameterIndex;

  explicit Roll1DofSlowForm(const RollCoefficients& coefficients);

  std::string name() const override { return "roll-1dof-slow-form"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"a", "b"}; }
  /// 2 pi / w = two encounter periods.
  std::optional<double> forcing_period(const cont::Vec& p) const override {
    return 2.0 * kPi / (p[Roll1Dof::kTuning] * p[Roll1Dof::kNaturalFrequency]);
  }

  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::abs;
    using std::cos;
    using std::sin;
    const S& omega = p[Roll1Dof::kNaturalFrequency];
    const S w = p[Roll1Dof::kTuning] * omega;
    const S theta = w * t;
    const S c = cos(theta), s = sin(theta), c2 = cos(2.0 * theta), s2 = sin(2.0 * theta);
    const S phi = x[kCosine] * c + x[kSine] * s;
    const S rate = w * (-x[kCosine] * s + x[kSine] * c);
    const S w2 = omega * omega;
    const S G = w * w * phi - 2.0 * p[Roll1Dof::kDamping] * rate -
                p[Roll1Dof::kQuadraticDamping] * rate * abs(rate) -
                w2 * (1.0 + p[Roll1Dof::kGmVariation] * c2) * phi -
                w2 * p[Roll1Dof::kGzCubic] * phi * phi * phi +
                w2 * p[Roll1Dof::kRollExcitation] * s2;
    f[kCosine] = -G * s / w;
    f[kSine] = G * c / w;
  }

 private:
  cont::Parameters parameters_;
};

/// One steady state of the averaged equations: (a, b), the amplitude A = sqrt(a^2 + b^2) and
/// the phase eps (phi = A cos(w t - eps)), with the eigenvalues of the averaged Jacobian.
struct AveragedSteadyState {
  double a = 0.0, b = 0.0, amplitude = 0.0, phase = 0.0;
  std::array<std::complex<double>, 2> eigenvalues{};
  bool stable() const { return eigenvalues[0].real() < 0.0 && eigenvalues[1].real() < 0.0; }
};

class Roll1DofAveraged : public cont::AutoDiffVectorField<Roll1DofAveraged> {
 public:
  enum Index { kCosine = 0, kSine = 1 };
  using ParameterIndex = Roll1Dof::ParameterIndex;

  explicit Roll1DofAveraged(const RollCoefficients& coefficients);

  std::string name() const override { return "roll-1dof-averaged"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"a", "b"}; }

  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::sqrt;
    const S& omega = p[Roll1Dof::kNaturalFrequency];
    const S w = p[Roll1Dof::kTuning] * omega;
    const S w2 = omega * omega;
    const S r2 = x[kCosine] * x[kCosine] + x[kSine] * x[kSine];
    const S delta = 0.5 * w - (w2 / (2.0 * w)) * (1.0 + 0.75 * p[Roll1Dof::kGzCubic] * r2);
    const S m = w2 * p[Roll1Dof::kGmVariation] / (4.0 * w);
    // A = sqrt(r2) enters only as A a and A b, which are C^1 with zero derivative at A = 0;
    // sqrt'(0) is infinite, so the origin takes A = 0 with no derivative (exact there).
    const S A = detail::scalar_value(r2) > 0.0 ? S(sqrt(r2)) : S(0.0 * r2);
    const S alpha =
        p[Roll1Dof::kDamping] + (4.0 / (3.0 * kPi)) * p[Roll1Dof::kQuadraticDamping] * w * A;
    f[kCosine] = -alpha * x[kCosine] - (delta + m) * x[kSine];
    f[kSine] = -alpha * x[kSine] + (delta - m) * x[kCosine];
  }

  /// Eigenvalues -alpha +- sqrt(m^2 - Delta_0^2) of the upright state a = b = 0 (closed form).
  static std::array<std::complex<double>, 2> upright_eigenvalues(const cont::Vec& p);

  /// Every non-trivial steady state at p. Closed form: with k = 3 omega^2 beta / (8 w) and
  /// q = 4 c2 w / (3 pi), A' = eps' = 0 give Delta(A)^2 + alpha_A^2 = m^2, i.e. the quartic
  /// (Delta_0 - k A^2)^2 + (alpha + q A)^2 = m^2 in A > 0 (roots of its companion matrix, polished
  /// by Newton), then cos 2 eps = Delta(A) / m, sin 2 eps = -alpha_A / m. Of each symmetric pair
  /// (a, b), (-a, -b) (eps and eps + pi: the same motion one encounter period later) the one with
  /// eps in (-pi/2, pi/2] is returned. Sorted by
  /// amplitude; eigenvalues from the exact Jacobian. Empty if beta = c2 = 0 (then the
  /// amplitude is not limited: there is no isolated steady state).
  std::vector<AveragedSteadyState> steady_states(const cont::Vec& p) const;

 private:
  cont::Parameters parameters_;
};

}  // namespace ship
