// capsize models [--json]
// The models `capsize continue` accepts: the engine's textbook models and the ship models,
// with their state, parameters (default, unit, meaning) and default continuation parameter.
#include <algorithm>
#include <iomanip>
#include <iostream>

#include "analyses/models/model_catalogue.hpp"
#include "command.hpp"
#include "common.hpp"

namespace capsize_cli {

namespace {

class ModelsCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_flag("--json", json_, "Print the models as one JSON object on stdout");
  }

  int run(const Invocation& invocation) override {
    nlohmann::json testbed = nlohmann::json::array(), ship_models = nlohmann::json::array();
    for (const auto& info : analyses::model_catalogue()) {
      // Build each model once (ship models on the default ship) to read its interface.
      const analyses::ModelInstance instance =
          analyses::instantiate_model(info.name, info.needs_ship ? "a2-purse-seiner" : "", "");
      const cont::VectorField& field = *instance.field;
      nlohmann::json parameters = nlohmann::json::array();
      for (const auto& p : field.parameters())
        parameters.push_back({{"name", p.name},
                              {"default", p.value},
                              {"unit", p.unit},
                              {"description", p.description}});
      nlohmann::json model{
          {"name", info.name},        {"description", info.description},
          {"dimension", field.dim()}, {"state", field.state_names()},
          {"parameters", parameters}, {"default_parameter", info.default_parameter}};
      if (info.sized) model["default_size"] = info.default_size;
      if (info.needs_ship) model["needs_ship"] = true;
      (info.needs_ship ? ship_models : testbed).push_back(model);
    }
    if (json_) {
      print_json(invocation.out, {{"testbed_models", testbed}, {"ship_models", ship_models}});
      return kExitOk;
    }
    auto& os = invocation.out;
    std::size_t width = 0;
    for (const auto* list : {&testbed, &ship_models})
      for (const auto& m : *list) width = std::max(width, m["name"].get<std::string>().size());
    const auto print = [&](const nlohmann::json& models) {
      for (const auto& m : models) {
        os << "  " << std::left << std::setw(static_cast<int>(width))
           << m["name"].get<std::string>() << ' ' << m["description"].get<std::string>() << '\n';
        os << "      state (" << m["dimension"].get<int>() << "): ";
        const auto& state = m["state"];
        for (std::size_t i = 0; i < state.size() && i < 6; ++i)
          os << (i ? ", " : "") << state[i].get<std::string>();
        if (state.size() > 6) os << ", ...";
        if (m.contains("default_size"))
          os << "  (size N = --size, default " << m["default_size"] << ")";
        os << "\n      parameters:";
        for (const auto& p : m["parameters"]) {
          os << ' ' << p["name"].get<std::string>() << " = "
             << number_text(p["default"].get<double>());
          if (p["unit"] != "-" && p["unit"] != "") os << ' ' << p["unit"].get<std::string>();
          os << (p["name"] == m["default_parameter"] ? " (continued by default);" : ";");
        }
        os << '\n';
      }
    };
    os << "Testbed models (capsize continue MODEL --param P --from A --to B):\n";
    print(testbed);
    os << "Ship models (capsize continue MODEL --ship SHIP ...):\n";
    print(ship_models);
    return kExitOk;
  }

 private:
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_models_command() {
  return std::make_unique<ModelsCommand>();
}

}  // namespace capsize_cli
