#include "analyses/bifurcation/overtaken_bifurcation_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "analyses/broaching/overtaken_motion.hpp"
#include "cont/core/errors.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/models/six_dof.hpp"
#include "ship/waves/breaking.hpp"

namespace analyses {

using ship::FourDof;

std::vector<cont::Vec> wave_passages(const cont::PeriodicOrbit& orbit, int position_index) {
  std::vector<cont::Vec> out{orbit(0.0)};
  const int m = static_cast<int>(std::lround(-orbit.shift[position_index]));
  const double start = orbit.values(position_index, 0);
  for (int k = 1; k < m; ++k) {
    // The first representation point past xi_G/lambda = start - k, then bisection in tau.
    const double target = start - k;
    const int points = orbit.mesh.points();
    int after = -1;
    for (int j = 1; j < points; ++j)
      if (orbit.values(position_index, j) <= target) {
        after = j;
        break;
      }
    if (after < 0) break;
    double lo = orbit.mesh.time(after - 1), hi = orbit.mesh.time(after);
    for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
      const double mid = 0.5 * (lo + hi);
      (orbit(mid)[position_index] > target ? lo : hi) = mid;
    }
    out.push_back(orbit(0.5 * (lo + hi)));
  }
  return out;
}

namespace {

void check_range(int parameter, double from, double to) {
  constexpr const char* kSource = "bifurcation diagram";
  if (parameter != FourDof::kSteepness && parameter != FourDof::kCourse)
    throw cont::InputError(kSource, "parameter", "must be the steepness or the course");
  if (!std::isfinite(from) || !std::isfinite(to) || from == to)
    throw cont::InputError(kSource, "range", "needs two different finite ends");
  const double lo = std::min(from, to), hi = std::max(from, to);
  if (parameter == FourDof::kSteepness && !(lo > 0.0 && hi < ship::kBreakingSteepness))
    throw cont::InputError(kSource, "steepness", "must lie in (0, 1/7)");
  if (parameter == FourDof::kCourse && !(std::abs(lo) < 0.5 * ship::kPi && hi < 0.5 * ship::kPi))
    throw cont::InputError(kSource, "course", "must lie within (-90, 90) deg");
}

// The continuation, the switches at period doublings and the section, for any model whose
// first states are FourDof's (FourDof itself, SixDof) from its start orbit.
OvertakenBifurcationDiagram diagram_from(const cont::VectorField& model,
                                         const ship::FourDof& manoeuvring,
                                         const cont::PeriodicOrbit& start, double fn, double course,
                                         int parameter, double from, double to,
                                         const OvertakenBifurcationSettings& settings,
                                         std::string start_method) {
  const double lo = std::min(from, to), hi = std::max(from, to);
  OvertakenBifurcationDiagram out;
  out.parameter = parameter;
  out.start_method = std::move(start_method);
  const double u0 = fn * std::sqrt(ship::kGravity * manoeuvring.length());
  const double encounter =
      manoeuvring.wavelength() / (manoeuvring.celerity() - u0 * std::cos(course));

  cont::OrbitSettings os;
  os.arclength.parameter_min = lo;
  os.arclength.parameter_max = hi;
  os.arclength.direction = to > from ? +1 : -1;
  os.arclength.max_points = settings.max_orbits;
  os.arclength.initial_step = settings.initial_step;
  os.arclength.max_step = settings.max_step;
  os.max_period = settings.max_period_waves * encounter;
  out.families.push_back(cont::continue_periodic_orbits(model, start, parameter, os));
  out.parent.push_back(-1);

  // Period doublings, family by family, while the budget of families lasts. A doubled family
  // exists on one side of its PD: continued the way its switch leaves, both senses tried.
  for (std::size_t f = 0; f < out.families.size(); ++f) {
    const std::vector<cont::SpecialPoint> pds =
        out.families[f].special(cont::PointType::PeriodDoubling);
    for (const cont::SpecialPoint& pd : pds) {
      if (static_cast<int>(out.families.size()) >= settings.max_branches) break;
      cont::OrbitSettings doubled = os;
      doubled.max_period = 2.0 * os.max_period;
      std::optional<cont::OrbitBranch> best;
      for (int direction : {+1, -1}) {
        doubled.arclength.direction = direction;
        try {
          cont::OrbitBranch b =
              cont::switch_at_period_doubling(model, out.families[f], pd, doubled);
          if (!best || b.orbits.size() > best->orbits.size()) best = std::move(b);
        } catch (const cont::NumericalError&) {
        }
      }
      if (best && best->orbits.size() > 1) {
        out.families.push_back(std::move(*best));
        out.parent.push_back(static_cast<int>(f));
      }
    }
  }

  for (std::size_t f = 0; f < out.families.size(); ++f) {
    const cont::OrbitBranch& b = out.families[f];
    for (std::size_t k = 0; k < b.orbits.size(); ++k) {
      const std::vector<cont::Vec> xs = wave_passages(b.orbits[k], FourDof::kPosition);
      for (std::size_t i = 0; i < xs.size(); ++i)
        out.section.push_back({static_cast<int>(f), k, b.points[k].p[parameter],
                               static_cast<int>(i), xs[i], b.points[k].unstable == 0});
    }
  }
  return out;
}

}  // namespace

OvertakenBifurcationDiagram overtaken_bifurcation_diagram(
    const FourDof& model, double fn, double course, double steepness, int parameter, double from,
    double to, const OvertakenBifurcationSettings& settings) {
  check_range(parameter, from, to);
  (parameter == FourDof::kSteepness ? steepness : course) = from;
  std::string method;
  const cont::PeriodicOrbit start =
      overtaken_orbit(model, fn, course, steepness, settings.mesh, &method);
  return diagram_from(model, model, start, fn, course, parameter, from, to, settings,
                      std::move(method));
}

OvertakenBifurcationDiagram overtaken_bifurcation_diagram(
    const ship::SixDof& model, double fn, double course, double steepness, int parameter,
    double from, double to, const OvertakenBifurcationSettings& settings) {
  check_range(parameter, from, to);
  (parameter == FourDof::kSteepness ? steepness : course) = from;
  std::string method;
  const cont::PeriodicOrbit start =
      overtaken_orbit(model, fn, course, steepness, settings.mesh, &method);
  return diagram_from(model, model.manoeuvring(), start, fn, course, parameter, from, to, settings,
                      std::move(method));
}

}  // namespace analyses
