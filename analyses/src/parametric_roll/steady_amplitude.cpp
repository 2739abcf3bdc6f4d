#include "analyses/parametric_roll/steady_amplitude.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "analyses/parametric_roll/mathieu_monodromy.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "ship/models/roll_1dof.hpp"
#include "ship/models/roll_1dof_averaged.hpp"

namespace analyses {

namespace {

using cont::kPi;
using ship::Roll1Dof;

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// max |phi| and |first harmonic| of an orbit of period 2 T_e (its fundamental is nu omega).
void orbit_amplitudes(const cont::PeriodicOrbit& orbit, double& max_abs, double& harmonic) {
  constexpr int K = 512;
  max_abs = 0.0;
  std::complex<double> c = 0.0;
  for (int k = 0; k < K; ++k) {
    const double tau = static_cast<double>(k) / K;
    const double phi = orbit(tau)[Roll1Dof::kRoll];
    max_abs = std::max(max_abs, std::abs(phi));
    c += phi * std::exp(std::complex<double>(0.0, -2.0 * kPi * tau));
  }
  harmonic = 2.0 * std::abs(c) / K;
}

// Appends `points` (in order) to `curve`, stopping after the first point that leaves
// [min_amplitude, max_amplitude] once the curve has started; returns true if it stopped there.
template <class Get>
bool append_until_out(AmplitudeCurve& curve, std::size_t count, Get&& get, double lo, double hi,
                      bool skip_first) {
  for (std::size_t i = skip_first ? 1 : 0; i < count; ++i) {
    double parameter, amplitude, harmonic;
    int unstable;
    std::string label;
    get(i, parameter, amplitude, harmonic, unstable, label);
    curve.parameter.push_back(parameter);
    curve.amplitude.push_back(amplitude);
    curve.first_harmonic.push_back(harmonic);
    curve.unstable.push_back(unstable);
    curve.label.push_back(label);
    if (i > 0 && (amplitude < lo || amplitude > hi)) return true;
  }
  return false;
}

void reverse(AmplitudeCurve& c) {
  std::reverse(c.parameter.begin(), c.parameter.end());
  std::reverse(c.amplitude.begin(), c.amplitude.end());
  std::reverse(c.first_harmonic.begin(), c.first_harmonic.end());
  std::reverse(c.unstable.begin(), c.unstable.end());
  std::reverse(c.label.begin(), c.label.end());
}

// backward (reversed, start point included) + forward (start point skipped).
AmplitudeCurve join(AmplitudeCurve backward, const AmplitudeCurve& forward) {
  reverse(backward);
  AmplitudeCurve c = backward;
  const std::ptrdiff_t skip = forward.parameter.empty() ? 0 : 1;  // the shared start point
  const auto tail = [skip](auto& to, const auto& from) {
    to.insert(to.end(), from.begin() + skip, from.end());
  };
  tail(c.parameter, forward.parameter);
  tail(c.amplitude, forward.amplitude);
  tail(c.first_harmonic, forward.first_harmonic);
  tail(c.unstable, forward.unstable);
  tail(c.label, forward.label);
  c.stop_reason = backward.stop_reason + "; " + forward.stop_reason;
  return c;
}

bool covers(const AmplitudeCurve& c, double parameter, double amplitude) {
  for (std::size_t i = 0; i + 1 < c.parameter.size(); ++i) {
    const double p0 = c.parameter[i], p1 = c.parameter[i + 1];
    if ((parameter - p0) * (parameter - p1) > 0.0) continue;
    const double t = p1 == p0 ? 0.0 : (parameter - p0) / (p1 - p0);
    const double a = c.amplitude[i] + t * (c.amplitude[i + 1] - c.amplitude[i]);
    if (std::abs(a - amplitude) <= 0.05 * amplitude + 1e-3) return true;
  }
  return false;
}

}  // namespace

SteadyAmplitudeCurves steady_amplitude_curves(const ship::RollCoefficients& coefficients,
                                              const cont::Vec& p, int free_parameter,
                                              const SteadyAmplitudeSettings& settings) {
  if (free_parameter != Roll1Dof::kTuning && free_parameter != Roll1Dof::kGmVariation)
    throw cont::InputError("parametric roll", "free parameter",
                           "amplitude curves are continued in tuning or gm_variation");
  const bool in_tuning = free_parameter == Roll1Dof::kTuning;
  const double lower_limit = in_tuning ? 0.0 : -1.0;
  if (!(settings.parameter_min > lower_limit) || !(settings.parameter_max > settings.parameter_min))
    throw cont::InputError("parametric roll", in_tuning ? "tuning range" : "gm_variation range",
                           "need " + std::string(in_tuning ? "0 < " : "0 <= ") + "min < max, got " +
                               number(settings.parameter_min) + " .. " +
                               number(settings.parameter_max));
  const ship::Roll1DofAveraged averaged(coefficients);
  const Roll1Dof exact(coefficients);

  SteadyAmplitudeCurves out;
  out.free_parameter = free_parameter;
  out.parameter_name = averaged.parameters()[free_parameter].name;
  out.parameters = p;

  cont::EquilibriumSettings es;
  es.arclength.parameter_min = settings.parameter_min;
  es.arclength.parameter_max = settings.parameter_max;
  es.arclength.max_step = settings.max_step;
  es.arclength.initial_step = 0.25 * settings.max_step;
  es.arclength.max_points = settings.max_points;
  es.detect_hopf = false;  // trace -2 alpha < 0: the averaged field has no Hopf points
  const double lo2 = settings.min_amplitude * settings.min_amplitude;
  const double hi2 = settings.max_amplitude * settings.max_amplitude;
  es.events = {{"amplitude floor",
                [lo2](const cont::Vec& x, const cont::Vec&) { return x.squaredNorm() - lo2; }},
               {"amplitude ceiling",
                [hi2](const cont::Vec& x, const cont::Vec&) { return x.squaredNorm() - hi2; }}};

  // Upright state, averaged: its branch points are the averaged tongue boundaries.
  {
    cont::Vec p0 = p;
    p0[free_parameter] = settings.parameter_min;
    cont::EquilibriumSettings ts = es;
    ts.events.clear();
    const cont::Branch b =
        cont::continue_equilibria(averaged, cont::Vec::Zero(2), p0, free_parameter, ts);
    AmplitudeCurve& c = out.upright_averaged;
    c.method = "averaging";
    for (const auto& pt : b.points) {
      c.parameter.push_back(pt.p[free_parameter]);
      c.amplitude.push_back(0.0);
      c.first_harmonic.push_back(0.0);
      c.unstable.push_back(pt.unstable);
      c.label.push_back(cont::to_label(pt.type));
    }
    c.stop_reason = b.stop_reason;
  }
  // Upright state, exact (Mathieu monodromy).
  for (int k = 0; k < settings.upright_samples; ++k) {
    const double v = settings.parameter_min + (settings.parameter_max - settings.parameter_min) *
                                                  k / std::max(1, settings.upright_samples - 1);
    cont::Vec q = p;
    q[free_parameter] = v;
    const auto s = upright_stability(q[Roll1Dof::kTuning], q[Roll1Dof::kGmVariation],
                                     q[Roll1Dof::kNaturalFrequency], q[Roll1Dof::kDamping]);
    out.upright_parameter.push_back(v);
    out.upright_growth_rate.push_back(s.growth_rate);
    out.upright_unstable.push_back(s.unstable ? 1 : 0);
  }

  // Non-trivial steady states: seeds from the closed form, each connected curve traced once.
  struct Seed {
    double value;
    ship::AveragedSteadyState state;
  };
  std::vector<Seed> seeds;
  for (int k = 0; k < settings.scan_points; ++k) {
    const double v = settings.parameter_min + (settings.parameter_max - settings.parameter_min) *
                                                  (k + 0.5) / settings.scan_points;
    cont::Vec q = p;
    q[free_parameter] = v;
    for (const auto& s : averaged.steady_states(q))
      if (s.amplitude > settings.min_amplitude && s.amplitude < settings.max_amplitude)
        seeds.push_back({v, s});
  }
  // Stable seeds first, large amplitudes first: the exact orbit is started from the averaged
  // state farthest from the upright one (near a tongue boundary Newton could fall onto phi = 0).
  std::stable_sort(seeds.begin(), seeds.end(), [](const Seed& x, const Seed& y) {
    if (x.state.stable() != y.state.stable()) return x.state.stable();
    return x.state.amplitude > y.state.amplitude;
  });

  const auto averaged_run = [&](const cont::Vec& y0, const cont::Vec& q, int direction) {
    cont::EquilibriumSettings rs = es;
    rs.arclength.direction = direction;
    const cont::Branch b = cont::continue_equilibria(averaged, y0, q, free_parameter, rs);
    AmplitudeCurve c;
    c.method = "averaging";
    c.stop_reason = b.stop_reason;
    const bool cut = append_until_out(
        c, b.points.size(),
        [&](std::size_t i, double& par, double& amp, double& har, int& un, std::string& lab) {
          const auto& pt = b.points[i];
          par = pt.p[free_parameter];
          amp = har = pt.x.norm();
          un = pt.unstable;
          lab = pt.type == cont::PointType::UserEvent ? "" : cont::to_label(pt.type);
          if (pt.type == cont::PointType::Start || pt.type == cont::PointType::End) lab = "";
        },
        settings.min_amplitude * (1.0 - 1e-9), settings.max_amplitude * (1.0 + 1e-9), false);
    if (cut) c.stop_reason = "amplitude left [min_amplitude, max_amplitude]";
    return c;
  };
  // The orbit family is continued in chunks of kChunk points so that it stops soon after it
  // leaves [min_amplitude, max_amplitude] (the engine has no amplitude bound); each chunk starts
  // from the last orbit, in the direction the parameter was moving.
  const auto exact_run = [&](const cont::PeriodicOrbit& start, int direction) {
    constexpr int kChunk = 12;
    AmplitudeCurve c;
    c.method = "collocation";
    cont::PeriodicOrbit from = start;
    double step = 0.25 * settings.max_step;
    int total = 0;
    bool first = true;
    while (total < settings.max_points) {
      cont::OrbitSettings os;
      os.subharmonic = 2;
      os.arclength.parameter_min = settings.parameter_min;
      os.arclength.parameter_max = settings.parameter_max;
      os.arclength.max_step = settings.max_step;
      os.arclength.initial_step = step;
      os.arclength.max_points = kChunk;
      os.arclength.direction = direction;
      const cont::OrbitBranch b = cont::continue_periodic_orbits(exact, from, free_parameter, os);
      c.stop_reason = b.stop_reason;
      const bool cut = append_until_out(
          c, b.orbits.size(),
          [&](std::size_t i, double& par, double& amp, double& har, int& un, std::string& lab) {
            const auto& pt = b.points[i];
            par = pt.p[free_parameter];
            orbit_amplitudes(b.orbits[i], amp, har);
            un = pt.unstable;
            lab = cont::to_label(pt.type);
            if (pt.type == cont::PointType::Start || pt.type == cont::PointType::End) lab = "";
          },
          settings.min_amplitude, settings.max_amplitude, !first);
      total += static_cast<int>(b.orbits.size());
      if (cut) {
        c.stop_reason = "amplitude left [min_amplitude, max_amplitude]";
        break;
      }
      // Stopped for another reason than the chunk's point budget (bound, failure): done.
      if (b.failed || static_cast<int>(b.orbits.size()) < kChunk || b.orbits.size() < 2) break;
      const std::size_t last = b.points.size() - 1;
      direction =
          b.points[last].p[free_parameter] >= b.points[last - 1].p[free_parameter] ? +1 : -1;
      step = std::max(b.points[last].step, 1e-3 * settings.max_step);
      from = b.orbits.back();
      first = false;
    }
    return c;
  };

  for (const Seed& seed : seeds) {
    bool covered = false;
    for (const auto& c : out.averaged)
      covered = covered || covers(c, seed.value, seed.state.amplitude);
    if (covered) continue;
    if (out.averaged.size() >= 4) break;
    cont::Vec q = p;
    q[free_parameter] = seed.value;
    cont::Vec y0(2);
    y0 << seed.state.a, seed.state.b;
    out.averaged.push_back(join(averaged_run(y0, q, -1), averaged_run(y0, q, +1)));

    if (!settings.exact) continue;
    // The averaged orbit phi = a cos(w t) + b sin(w t), w = nu omega, over 2 T_e = 2 pi / w.
    const double w = q[Roll1Dof::kTuning] * q[Roll1Dof::kNaturalFrequency];
    cont::PeriodicOrbit guess;
    guess.mesh = cont::CollocationMesh(settings.ntst, settings.ncol);
    guess.values.resize(2, guess.mesh.points());
    guess.period = 2.0 * kPi / w;
    for (int k = 0; k < guess.mesh.points(); ++k) {
      const double t = guess.period * guess.mesh.time(k);
      guess.values(0, k) = y0[0] * std::cos(w * t) + y0[1] * std::sin(w * t);
      guess.values(1, k) = w * (-y0[0] * std::sin(w * t) + y0[1] * std::cos(w * t));
    }
    guess.parameters = q;
    guess.shift = cont::Vec::Zero(2);
    try {
      const cont::PeriodicOrbit start = cont::correct_periodic_orbit(exact, guess, {}, 2);
      double amplitude = 0.0, harmonic = 0.0;
      orbit_amplitudes(start, amplitude, harmonic);
      if (!(amplitude > settings.min_amplitude)) {
        out.warnings.push_back("the exact orbit at " + out.parameter_name + " = " +
                               number(seed.value) + " converged to the upright state");
        continue;
      }
      out.exact.push_back(join(exact_run(start, -1), exact_run(start, +1)));
    } catch (const cont::NumericalError& e) {
      out.warnings.push_back("the exact orbit at " + out.parameter_name + " = " +
                             number(seed.value) +
                             " did not converge from the averaged one: " + e.what());
    }
  }
  // Where a resonance curve reaches the upright state the parameter turns (the pitchfork at a
  // tongue boundary, a = b = 0): the engines call that a fold; it is the birth of the roll.
  for (auto* curves : {&out.averaged, &out.exact})
    for (auto& c : *curves)
      for (std::size_t i = 0; i < c.label.size(); ++i)
        if ((c.label[i] == "LP" || c.label[i] == "BP") &&
            c.amplitude[i] < 2.0 * settings.min_amplitude)
          c.label[i] = "BP";
  return out;
}

}  // namespace analyses
