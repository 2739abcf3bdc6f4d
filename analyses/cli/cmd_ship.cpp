// capsize ship check SHIP [--json]
// Loads and validates a ship definition (built-in name or TOML file), then prints its
// particulars, the values derived from them and where every number comes from (provenance).
#include <iomanip>
#include <iostream>
#include <sstream>

#include "analyses/surf_riding/surge_balance.hpp"
#include "command.hpp"
#include "common.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/propulsion/calm_water_speed.hpp"
#include "ship_check.hpp"

namespace capsize_cli {

std::unique_ptr<Command> make_ship_hydrostatics_command();  // cmd_ship_hydrostatics.cpp

namespace {

nlohmann::json coefficient_json(const ship::Coefficient& c) {
  return {{"key", c.key},
          {"value", c.value},
          {"unit", c.unit},
          {"provenance", ship::to_string(c.provenance)},
          {"method", c.method}};
}

// Values the analyses use that are not stored in the file: the thrust polynomial, the
// virtual mass of surge and what the propeller can reach.
nlohmann::json derived_json(const ship::Ship& s) {
  const analyses::SurgeForceBalance balance = analyses::surge_force_balance(s);
  nlohmann::json out{{"thrust_polynomial",
                      {{"tau0", balance.thrust.tau0},
                       {"tau1", balance.thrust.tau1},
                       {"tau2", balance.thrust.tau2},
                       {"units", "N s^2, N s^2/m, N s^2/m^2"},
                       {"formula", "T(u; n) = tau0 n^2 + tau1 u n + tau2 u^2"}}},
                     {"virtual_mass_surge", balance.virtual_mass},
                     {"resistance_polynomial", s.resistance().coefficients()}};
  if (const auto& max_rate = s.propeller().max_rate()) {
    const double u = ship::calm_water_speed(s, *max_rate);
    out["max_propeller_rate"] = *max_rate;
    out["max_calm_water_speed"] = u;
    out["max_nominal_froude_number"] = balance.froude_number(u);
  }
  return out;
}

void print_table(std::ostream& os, const ship::Ship& s) {
  os << s.name() << " (" << s.source() << ")\n";
  if (!s.description().empty()) os << "  " << s.description() << '\n';
  std::size_t key_width = 3;
  for (const auto& c : s.coefficients()) key_width = std::max(key_width, c.key.size());
  os << '\n'
     << "  " << std::left << std::setw(static_cast<int>(key_width)) << "key"
     << "  " << std::setw(14) << "value" << std::setw(12) << "unit" << std::setw(11) << "provenance"
     << "method / source\n";
  for (const auto& c : s.coefficients()) {
    std::ostringstream value;
    value << std::setprecision(8) << c.value;
    os << "  " << std::left << std::setw(static_cast<int>(key_width)) << c.key << "  "
       << std::setw(14) << value.str() << std::setw(12) << c.unit << std::setw(11)
       << ship::to_string(c.provenance) << c.method << '\n';
  }
  const auto derived = derived_json(s);
  const auto& t = derived["thrust_polynomial"];
  os << std::setprecision(8) << '\n'
     << "  derived for the analyses\n"
     << "    thrust T(u; n) = tau0 n^2 + tau1 u n + tau2 u^2:  tau0 = " << t["tau0"].get<double>()
     << " N s^2, tau1 = " << t["tau1"].get<double>()
     << " N s^2/m, tau2 = " << t["tau2"].get<double>() << " N s^2/m^2\n"
     << "    virtual mass in surge m + m_x = " << derived["virtual_mass_surge"].get<double>()
     << " kg\n";
  if (derived.contains("max_propeller_rate"))
    os << "    at the maximum propeller rate " << derived["max_propeller_rate"].get<double>()
       << " 1/s: calm-water speed " << derived["max_calm_water_speed"].get<double>()
       << " m/s, Fn = " << derived["max_nominal_froude_number"].get<double>() << '\n';
  os << "  valid\n";
}

}  // namespace

nlohmann::json ship_check_json(const ship::Ship& s) {
  nlohmann::json coefficients = nlohmann::json::array();
  for (const auto& c : s.coefficients()) coefficients.push_back(coefficient_json(c));
  return {{"name", s.name()},
          {"source", s.source()},
          {"description", s.description()},
          {"valid", true},
          {"length", s.length()},
          {"mass", s.mass()},
          {"surge_added_mass", s.surge_added_mass()},
          {"water_density", s.water_density()},
          {"coefficients", coefficients},
          {"warnings", s.warnings()},
          {"derived", derived_json(s)}};
}

namespace {

class ShipCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.require_subcommand(1);
    check_ = app.add_subcommand("check", "Validate a ship and print particulars and provenance");
    check_->add_option("SHIP", ship_, "Built-in ship name or ship file (TOML)")->required();
    loading_.add_to(*check_);
    check_->add_flag("--json", json_, "Print the ship as one JSON object on stdout");
    hydrostatics_app_ = app.add_subcommand(
        "hydrostatics", "Hydrostatics and GZ curves in calm water and on a wave (tables, PNG)");
    hydrostatics_->declare(*hydrostatics_app_);
  }

  int run(const Invocation& invocation) override {
    if (hydrostatics_app_->parsed()) return hydrostatics_->run(invocation);
    const ship::Ship s = ship::load_ship(ship_, loading_.loading());
    for (const auto& w : s.warnings())
      invocation.err << "capsize: warning: " << s.source() << ": " << w << '\n';
    if (json_) {
      print_json(invocation.out, ship_check_json(s));
    } else {
      print_table(invocation.out, s);
    }
    return kExitOk;
  }

 private:
  CLI::App* check_ = nullptr;
  CLI::App* hydrostatics_app_ = nullptr;
  std::unique_ptr<Command> hydrostatics_ = make_ship_hydrostatics_command();
  LoadingFlags loading_;
  std::string ship_;
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_ship_command() {
  return std::make_unique<ShipCommand>();
}

}  // namespace capsize_cli
