// The ship models of libship in the CLI's model catalogue. A ship model is built for a ship
// (`--ship`), which the instance keeps alive.
#include <cmath>

#include "analyses/broaching/surf_riding_points.hpp"
#include "analyses/io/csv.hpp"
#include "analyses/models/model_catalogue.hpp"
#include "analyses/surf_riding/existence.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/models/six_dof.hpp"
#include "ship/models/surge_1dof.hpp"
#include "ship/propulsion/calm_water_speed.hpp"

namespace analyses {

std::vector<ModelInfo> ship_model_catalogue() {
  return {{"surge-1dof",
           "uncoupled surge in regular following waves (SGISC surf-riding model); its fold in fn "
           "is the existence boundary of surf-riding",
           "fn", false, 0, true},
          {"surge-sway-yaw-roll",
           "surge, sway, yaw and roll in regular following and quartering waves with the "
           "autopilot (seed 002), lambda/L = 1.5 (the `broaching` and `chart` commands take "
           "others); its equilibria are surf-riding",
           "fn", false, 0, true},
          {"six-dof",
           "surge-sway-yaw-roll with heave, pitch, wetted-hull restoring and radiation memory "
           "(issue 7), lambda/L = 1.5; its equilibria are surf-riding with heave and trim on "
           "the wave",
           "fn", false, 0, true}};
}

namespace {

// The trough-side surf-riding equilibrium at p, or an InputError that says in which Froude
// numbers equilibria exist (closed form, analyses/surf_riding/existence.hpp).
cont::Vec surge_start_state(const cont::VectorField& field, const cont::Vec& p) {
  const auto& model = dynamic_cast<const ship::Surge1Dof&>(field);
  const auto equilibria = model.surf_riding_equilibria(p);
  if (!equilibria.empty()) return equilibria.front();

  const SurgeForceBalance balance{model.thrust(), model.resistance(), model.virtual_mass(),
                                  model.length()};
  const double c = model.celerity(p), f = model.surge_force_amplitude_at(p);
  const double n_low = existence_propeller_rate(balance, c, f);
  const double n_high = balance.propeller_rate_for_thrust(c, balance.resistance(c) + f);
  std::string range = "none";
  if (std::isfinite(n_high))
    range = (std::isfinite(n_low)
                 ? format_number(balance.froude_number(balance.calm_water_speed(n_low)))
                 : std::string("0")) +
            " <= fn <= " + format_number(balance.froude_number(balance.calm_water_speed(n_high)));
  throw cont::InputError("--from", format_number(p[ship::Surge1Dof::kFn]),
                         "no surf-riding equilibrium at this fn (|T(c; n) - R(c)| > f at "
                         "lambda_over_l = " +
                             format_number(p[ship::Surge1Dof::kLambdaOverL]) +
                             ", steepness = " + format_number(p[ship::Surge1Dof::kSteepness]) +
                             "); they exist for " + range);
}

// The trough-side surf-riding equilibrium of the 4-DOF model at p (analyses/broaching), or an
// InputError with the Froude numbers between which the reduced surge balance has equilibria.
cont::Vec four_dof_start_state(const cont::VectorField& field, const cont::Vec& p) {
  const auto& model = dynamic_cast<const ship::FourDof&>(field);
  const auto pair = surf_riding_equilibria(model, p);
  if (pair && pair->trough) return pair->trough->x;
  if (pair && pair->crest) return pair->crest->x;
  const SurfRidingRange range = surf_riding_range(model, p);
  throw cont::InputError(
      "--from", format_number(p[ship::FourDof::kFn]),
      "no surf-riding equilibrium at this fn (chi_c = " + format_number(p[ship::FourDof::kCourse]) +
          " rad, steepness = " + format_number(p[ship::FourDof::kSteepness]) +
          "); the surge balance has them for " +
          (std::isfinite(range.lower) ? format_number(range.lower) : std::string("0")) +
          " <= fn <= " + format_number(range.celerity));
}

// The 4-DOF start lifted (heave and trim at their calm values) and corrected by Newton in the
// whole state: heave and trim settle on their quasi-static values on the wave.
cont::Vec six_dof_start_state(const cont::VectorField& field, const cont::Vec& p) {
  const auto& model = dynamic_cast<const ship::SixDof&>(field);
  return cont::find_equilibrium(model,
                                model.state_from(four_dof_start_state(model.manoeuvring(), p)), p);
}

}  // namespace

std::optional<ModelInstance> instantiate_ship_model(std::string_view name, std::string_view ship,
                                                    std::string_view size) {
  const bool four_dof = name == "surge-sway-yaw-roll", six_dof = name == "six-dof";
  if (name != "surge-1dof" && !four_dof && !six_dof) return std::nullopt;
  const std::string model_name(name);
  if (ship.empty())
    throw cont::InputError("--ship", "missing",
                           "model " + model_name + " needs a ship: --ship NAME (built-in) or FILE");
  if (!size.empty())
    throw cont::InputError("--size", std::string(size), "model " + model_name + " has no size");
  ModelInstance instance;
  instance.ship_definition = std::make_shared<const ship::Ship>(ship::load_ship(ship));
  if (four_dof) {
    instance.field = std::make_unique<ship::FourDof>(*instance.ship_definition);
    instance.start_state = four_dof_start_state;
  } else if (six_dof) {
    instance.field = std::make_unique<ship::SixDof>(*instance.ship_definition);
    instance.start_state = six_dof_start_state;
  } else {
    instance.field = std::make_unique<ship::Surge1Dof>(*instance.ship_definition);
    instance.start_state = surge_start_state;
  }
  instance.default_parameter = "fn";
  instance.ship = instance.ship_definition->name();
  // The propeller must reach every Froude number of the continuation (propeller.max_rate):
  // libship's conversion throws the InputError that names the highest reachable Fn.
  instance.check_parameter = [s = instance.ship_definition](int index, double value) {
    if (index == 0) ship::propeller_rate_for_froude_number(*s, value);  // fn, every model
  };
  return instance;
}

}  // namespace analyses
