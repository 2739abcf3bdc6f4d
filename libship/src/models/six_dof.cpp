#include "ship/models/six_dof.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "cont/core/errors.hpp"
#include "ship/hydro/strip_theory.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"

namespace ship {

namespace {

FourDofOptions checked(const FourDofOptions& o) {
  if (o.rudder != RudderMode::Autopilot)
    throw cont::InputError("SixDofOptions", "manoeuvring.rudder",
                           "the 6-DOF model needs the autopilot");
  if (o.restoring != Restoring::CalmWater)
    throw cont::InputError("SixDofOptions", "manoeuvring.restoring",
                           "the 6-DOF model integrates the restoring over the wetted hull itself");
  return o;
}

// A kernel fitted from the sampled coefficients, or NumericalError naming the mode.
RadiationMemory fitted(const char* mode, const RadiationModel& r, const SixDofOptions& o) {
  RadiationMemory m = fit_radiation_memory(r.omega, r.added_mass, r.damping, r.added_mass_infinity,
                                           o.memory_fit_error, o.memory_max_order);
  if (!m.stable() || !m.passive || !(m.fit_error <= o.memory_fit_error))
    throw cont::NumericalError(
        "six-dof radiation memory",
        std::string("no stable passive fit of the ") + mode + " kernel within " +
            std::to_string(o.memory_fit_error) + " up to order " +
            std::to_string(o.memory_max_order) + " (best: order " + std::to_string(m.order()) +
            ", error " + std::to_string(m.fit_error) + (m.passive ? "" : ", not passive") + ")");
  return m;
}

}  // namespace

SixDof::SixDof(const Ship& ship, const SixDofOptions& options)
    : options_(options), manoeuvring_(ship, checked(options.manoeuvring)), pressure_([&ship] {
        const ShipHydrostatics h(ship);
        return WettedHullPressure(h.integrator(), h.loading());
      }()) {
  const ShipHydrostatics hydrostatics(ship);
  calm_ = hydrostatics.upright().attitude;
  const Loading& g = hydrostatics.loading();
  const Inertia& in = ship.inertia();
  mass_ = ship.mass();
  ixx_ = mass_ * in.roll_radius * in.roll_radius;
  izz_ = mass_ * in.yaw_radius * in.yaw_radius;
  iyy_ = izz_;  // seed 001 eq. 8-11
  jxx_ = in.roll_added_inertia;
  jzz_ = in.yaw_added_inertia;
  if (options.strips < 4) throw cont::InputError("SixDofOptions", "strips", "must be >= 4");
  if (options.segments < 4) throw cont::InputError("SixDofOptions", "segments", "must be >= 4");
  if (options.memory && options.memory_frequencies < 2 * options.memory_max_order + 4)
    throw cont::InputError("SixDofOptions", "memory_frequencies",
                           "must be at least 2 memory_max_order + 4");

  // Zero-speed strip theory of the vertical modes about G (x from G): a section at x moves
  // down by z - x theta, so heave sees a33, pitch x^2 a33 and their coupling -x a33.
  StripTheorySettings settings;
  settings.strips = options.strips;
  settings.segments = options.segments;
  settings.section.water_density = ship.water_density();
  const StripTheory strips(ship, settings);
  const double dx = strips.strip_width();
  const auto integrate = [&](const std::vector<SectionHydrodynamics>& s, bool damping, int power) {
    double sum = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double x = strips.stations()[i] - g.lcg;
      const double c = damping ? s[i].damping(1, 1) : s[i].added_mass(1, 1);
      sum += std::pow(x, power) * c * dx;
    }
    return sum;
  };
  const auto infinite = strips.sectional(std::numeric_limits<double>::infinity());
  heave_.added_mass_infinity = integrate(infinite, false, 0);
  a35_ = -integrate(infinite, false, 1);
  pitch_.added_mass_infinity = integrate(infinite, false, 2);
  if (options.diffraction) {
    for (std::size_t i = 0; i < infinite.size(); ++i) {
      const SectionContour& c = strips.sections()[i];
      if (c.size() < 2) continue;  // dry
      // The half section's area (shoelace over the contour closed along the waterline and
      // the centreline) over its half breadth: the mean depth S / B.
      double area = 0.0;
      for (std::size_t j = 0; j + 1 < c.size(); ++j)
        area += 0.5 * (c[j].x() * c[j + 1].y() - c[j + 1].x() * c[j].y());
      const double half_breadth = c.back().x();
      if (!(half_breadth > 0.0)) continue;
      diffraction_strips_.push_back({strips.stations()[i] - g.lcg, dx, infinite[i].added_mass(1, 1),
                                     std::abs(area) / half_breadth});
    }
  }
  if (!options.memory) return;

  // Frequencies up to nu T = omega^2 T / g = 6 (the heave damping of ship sections has decayed
  // to a few per cent of its peak there), cut before the first irregular frequency of any
  // section: where its damping from pressures and from radiated energy part by more than 5 %.
  const double omega_max = std::sqrt(6.0 * kGravity / ship.draught());
  for (int k = 1; k <= options.memory_frequencies; ++k) {
    const double omega = omega_max * k / options.memory_frequencies;
    const auto s = strips.sectional(omega);
    bool irregular = false;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (strips.sections()[i].size() > 1 && s[i].damping(1, 1) > 0.0 &&
          s[i].energy_mismatch(1) > 0.05)
        irregular = true;
    if (irregular) {
      if (!heave_.omega.empty()) {  // its neighbour too: the spike has a width
        heave_.omega.pop_back(), heave_.added_mass.pop_back(), heave_.damping.pop_back();
        pitch_.omega.pop_back(), pitch_.added_mass.pop_back(), pitch_.damping.pop_back();
        coupling_.omega.pop_back(), coupling_.added_mass.pop_back(), coupling_.damping.pop_back();
      }
      break;
    }
    heave_.omega.push_back(omega);
    heave_.added_mass.push_back(integrate(s, false, 0));
    heave_.damping.push_back(integrate(s, true, 0));
    pitch_.omega.push_back(omega);
    pitch_.added_mass.push_back(integrate(s, false, 2));
    pitch_.damping.push_back(integrate(s, true, 2));
    coupling_.omega.push_back(omega);
    coupling_.added_mass.push_back(-integrate(s, false, 1));
    coupling_.damping.push_back(-integrate(s, true, 1));
  }
  if (heave_.omega.size() < static_cast<std::size_t>(2 * options.memory_max_order + 1))
    throw cont::NumericalError(
        "six-dof radiation memory",
        "an irregular frequency of the sections at omega " +
            std::to_string(heave_.omega.empty() ? 0.0 : heave_.omega.back()) +
            " rad/s leaves too few samples for the fit");
  heave_.memory = fitted("heave", heave_, options);
  pitch_.memory = fitted("pitch", pitch_, options);
  coupling_.added_mass_infinity = a35_;
  if (options.memory_coupling) fit_coupling(options);
}

// K35 = K53: left out below 1e-3 of the diagonal kernels' geometric mean (a fore-aft symmetric
// hull), else a stable fit within the target whose 2 x 2 matrix with K33, K55 is passive.
void SixDof::fit_coupling(const SixDofOptions& o) {
  const auto samples = [](const RadiationModel& r) {
    std::vector<std::complex<double>> k;
    for (std::size_t i = 0; i < r.omega.size(); ++i)
      k.emplace_back(r.damping[i], r.omega[i] * (r.added_mass[i] - r.added_mass_infinity));
    return k;
  };
  const auto largest = [](const std::vector<std::complex<double>>& k) {
    double m = 0.0;
    for (const auto& v : k) m = std::max(m, std::abs(v));
    return m;
  };
  const double k33 = largest(samples(heave_)), k55 = largest(samples(pitch_));
  const double k35 = largest(samples(coupling_));
  if (!(k35 > 1e-3 * std::sqrt(k33 * k55))) return;
  RadiationMemory m =
      fit_radiation_memory(coupling_.omega, coupling_.added_mass, coupling_.damping,
                           coupling_.added_mass_infinity, o.memory_fit_error, o.memory_max_order,
                           /*require_passive=*/false);
  if (!m.stable() || !(m.fit_error <= o.memory_fit_error))
    throw cont::NumericalError("six-dof radiation memory",
                               "no stable fit of the heave-pitch coupling kernel K35 within " +
                                   std::to_string(o.memory_fit_error) + " up to order " +
                                   std::to_string(o.memory_max_order) + " (best: order " +
                                   std::to_string(m.order()) + ", error " +
                                   std::to_string(m.fit_error) + ")");
  // Passivity of [K33 K35; K35 K55]: Re K^ positive semi-definite over the sampled band, with
  // the slack of the scalar check (1e-3 of the largest samples). Above the band the three fits
  // are extrapolations that decay at their own rates (the coupling slowest), and the matrix
  // can lose definiteness there (a2-purse-seiner: above 1.8 w_max, by 1e-3 of K33 K55) while
  // each diagonal kernel stays passive; the linearised heave-pitch block is checked stable in
  // the tests (SixDof.HeaveAndPitchModesOfTheLinearisedModel).
  const double w_max = coupling_.omega.back();
  for (int j = 1; j <= 1000; ++j) {
    const double w = w_max * j / 1000.0;
    const double a = heave_.memory.transfer(w).real(), d = pitch_.memory.transfer(w).real();
    const double b = m.transfer(w).real();
    if (a * d - b * b < -1e-3 * k33 * k55)
      throw cont::NumericalError(
          "six-dof radiation memory",
          "the fitted heave-pitch kernels are not passive at omega " + std::to_string(w) +
              " rad/s (Re K33 Re K55 - Re K35^2 = " + std::to_string(a * d - b * b) + ")");
  }
  coupling_.memory = std::move(m);
}

std::vector<std::string> SixDof::state_names() const {
  std::vector<std::string> names = manoeuvring_.state_names();
  for (const char* n : {"z", "w", "theta", "q"}) names.push_back(n);
  for (int i = 0; i < heave_.memory.order(); ++i)
    names.push_back("s_heave_" + std::to_string(i + 1));
  for (int i = 0; i < pitch_.memory.order(); ++i)
    names.push_back("s_pitch_" + std::to_string(i + 1));
  for (int i = 0; i < coupling_.memory.order(); ++i)
    names.push_back("s_heave_by_pitch_" + std::to_string(i + 1));
  for (int i = 0; i < coupling_.memory.order(); ++i)
    names.push_back("s_pitch_by_heave_" + std::to_string(i + 1));
  if (manoeuvring_.pid()) names.push_back("chi_error_integral");
  return names;
}

cont::Vec SixDof::state_from(const cont::Vec& x4) const {
  cont::Vec x = cont::Vec::Zero(dim());
  x.head(8) = x4.head(8);
  x[kHeave] = calm_.heave;
  x[kPitch] = calm_.trim;
  return x;
}

}  // namespace ship

template class cont::AutoDiffVectorField<ship::SixDof>;
