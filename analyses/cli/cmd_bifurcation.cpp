// capsize bifurcation SHIP --model 4dof|6dof --param wave-height|steepness|heading --from A --to B
//                     --fn F --lambda-over-l R [--heading-deg CHI] [--steepness S]
//                     [--restoring calm|wave] [--wave-lift] [--max-orbits N] [--json] [--out DIR]
// The bifurcation diagram of the overtaken periodic motion (analyses/bifurcation/
// overtaken_bifurcation_diagram.hpp): the motion continued in the wave height H [m] (or the
// steepness H/lambda, or the autopilot course [deg]) with its Floquet multipliers, period
// doublings located and switched to, and the Poincare section at each wave passage. --out DIR:
// families.csv (every orbit: family, parent, parameter, period, waves per period, unstable
// multipliers, type), poincare.csv (every wave passage: family, parameter, the state, stable),
// metadata.json and bifurcation.png (roll at each wave passage against the parameter).
// --model 6dof: the same for ship::SixDof (heave, pitch and radiation memory; the Poincare
// section then also holds z, w, theta, q).
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <tuple>

#include "analyses/bifurcation/overtaken_bifurcation_diagram.hpp"
#include "analyses/io/csv.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/models/six_dof.hpp"

namespace capsize_cli {

namespace {

using ship::FourDof;
using ship::kDeg;

class BifurcationCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Ship (built-in name or file)")->required();
    loading_.add_to(app);
    app.add_option("--model", model_,
                   "4dof (the surge-sway-yaw-roll model) or 6dof (with heave, pitch and memory)")
        ->required();
    app.add_option("--param", param_, "wave-height [m], steepness or heading [deg]")->required();
    app.add_option("--from", from_, "Start value of the parameter")->required();
    app.add_option("--to", to_, "End value of the parameter")->required();
    app.add_option("--fn", fn_, "Nominal Froude number")->required();
    app.add_option("--lambda-over-l", lambda_over_l_, "Wavelength over L_bp, in [0.2, 10]")
        ->required();
    app.add_option("--heading-deg", heading_deg_, "Autopilot course [deg] (default 0)");
    app.add_option("--steepness", steepness_,
                   "Wave steepness H/lambda while the heading is continued");
    app.add_option("--max-orbits", max_orbits_, "Orbits per family (default 300)");
    model_flags_.add_to(app);
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    if (model_ != "4dof" && model_ != "6dof")
      throw cont::InputError("--model", model_, "expected 4dof or 6dof");
    const double lambda_over_l = lambda_over_l_flag(lambda_over_l_);
    const double fn = positive_number(fn_, "--fn");
    const double from = analyses::parse_number(from_, "--from");
    const double to = analyses::parse_number(to_, "--to");
    if (!std::isfinite(from) || !std::isfinite(to) || from == to)
      throw cont::InputError("--to", to_, "must differ from --from (both finite)");
    double heading_deg =
        heading_deg_.empty() ? 0.0 : analyses::parse_number(heading_deg_, "--heading-deg");
    if (!(std::abs(heading_deg) < 90.0))
      throw cont::InputError("--heading-deg", heading_deg_, "must lie within (-90, 90)");
    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    const double lambda = lambda_over_l * ship.length();

    int parameter = 0;
    double scale = 1.0;  // CLI value -> model parameter
    std::string name = param_;
    if (param_ == "wave-height") {
      parameter = FourDof::kSteepness;
      scale = 1.0 / lambda;
    } else if (param_ == "steepness") {
      parameter = FourDof::kSteepness;
    } else if (param_ == "heading") {
      parameter = FourDof::kCourse;
      scale = kDeg;
    } else {
      throw cont::InputError("--param", param_, "expected wave-height, steepness or heading");
    }
    const double p_from = from * scale, p_to = to * scale;
    double steepness = 0.0;
    if (parameter == FourDof::kSteepness) {
      if (!steepness_.empty())
        throw cont::InputError("--steepness", steepness_, "not with --param " + param_);
      for (const auto& [flag, text, v] : {std::tuple{"--from", from_, p_from}, {"--to", to_, p_to}})
        if (!(v > 0.0 && v < 1.0 / 7.0))
          throw cont::InputError(
              flag, text,
              "gives H/lambda " + number_text(v) + ", outside (0, 1/7) (1/7: the breaking limit)");
      steepness = std::max(p_from, p_to);
    } else {
      if (steepness_.empty())
        throw cont::InputError("--steepness", "", "is required with --param heading");
      steepness = analyses::parse_number(steepness_, "--steepness");
      if (!(steepness > 0.0 && steepness < 1.0 / 7.0))
        throw cont::InputError("--steepness", steepness_, "must be in (0, 1/7)");
      if (!(std::abs(from) < 90.0 && std::abs(to) < 90.0))
        throw cont::InputError("--from", from_, "headings must lie within (-90, 90) deg");
      if (!heading_deg_.empty())
        throw cont::InputError("--heading-deg", heading_deg_, "not with --param heading");
    }
    analyses::OvertakenBifurcationSettings settings;
    if (!max_orbits_.empty())
      settings.max_orbits = analyses::parse_integer(max_orbits_, "--max-orbits", 2, 100000);
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    ship::FourDofOptions options;
    options.lambda_over_l = lambda_over_l;
    // GZ on the wave: its table at the largest steepness of the run.
    model_flags_.apply(steepness, options);
    if (model_ == "6dof" && options.restoring != ship::Restoring::CalmWater)
      throw cont::InputError("--restoring", "wave",
                             "not with --model 6dof (its restoring is integrated over the "
                             "instantaneous wetted hull)");
    std::unique_ptr<FourDof> four;
    std::unique_ptr<ship::SixDof> six;
    analyses::OvertakenBifurcationDiagram d;
    if (model_ == "6dof") {
      ship::SixDofOptions six_options;
      six_options.manoeuvring = options;
      six = std::make_unique<ship::SixDof>(ship, six_options);
      d = analyses::overtaken_bifurcation_diagram(*six, fn, heading_deg * kDeg, steepness,
                                                  parameter, p_from, p_to, settings);
    } else {
      four = std::make_unique<FourDof>(ship, options);
      d = analyses::overtaken_bifurcation_diagram(*four, fn, heading_deg * kDeg, steepness,
                                                  parameter, p_from, p_to, settings);
    }
    const cont::VectorField& model = six ? static_cast<const cont::VectorField&>(*six) : *four;
    const double compute_s = clock.seconds();

    const auto cli_value = [&](double v) { return v / scale; };
    nlohmann::json families = nlohmann::json::array();
    for (std::size_t f = 0; f < d.families.size(); ++f) {
      const cont::OrbitBranch& b = d.families[f];
      nlohmann::json special = nlohmann::json::array();
      for (const auto& sp : b.special_points)
        special.push_back({{"type", sp.label}, {param_, cli_value(sp.point(b).p[parameter])}});
      families.push_back(
          {{"parent", d.parent[f]},
           {"orbits", b.orbits.size()},
           {"period_start", b.orbits.front().period},
           {"unstable_start", b.points.front().unstable},
           {"waves_per_period", std::lround(-b.orbits.front().shift[FourDof::kPosition])},
           {"stop_reason", b.stop_reason},
           {"special_points", special}});
    }
    const nlohmann::json inputs{{"ship", ship.name()},
                                {"model", model.name()},
                                {"forces", model_flags_.describe()},
                                {"param", param_},
                                {"from", from},
                                {"to", to},
                                {"fn", fn},
                                {"lambda_over_l", lambda_over_l},
                                {"heading_deg", heading_deg},
                                {"steepness", parameter == FourDof::kCourse ? steepness : NAN}};
    const nlohmann::json results{{"families", families},
                                 {"wave_passages", d.section.size()},
                                 {"start", d.start_method},
                                 {"seconds", compute_s}};

    if (out) {
      const std::vector<std::string> names = model.state_names();
      {
        analyses::CsvWriter csv(out->file("families.csv"),
                                {"family", "parent", name, "period", "waves_per_period",
                                 "unstable_multipliers", "type"});
        for (std::size_t f = 0; f < d.families.size(); ++f) {
          const cont::OrbitBranch& b = d.families[f];
          for (std::size_t k = 0; k < b.orbits.size(); ++k) {
            csv << static_cast<int>(f) << d.parent[f] << cli_value(b.points[k].p[parameter])
                << b.orbits[k].period
                << static_cast<int>(std::lround(-b.orbits[k].shift[FourDof::kPosition]))
                << b.points[k].unstable << cont::to_label(b.points[k].type);
            csv.end_row();
          }
        }
        csv.close();
      }
      {
        std::vector<std::string> header{"family", name, "passage"};
        header.insert(header.end(), names.begin(), names.end());
        header.push_back("stable");
        analyses::CsvWriter csv(out->file("poincare.csv"), header);
        for (const analyses::WavePassage& w : d.section) {
          csv << w.family << cli_value(w.parameter) << w.passage;
          for (int i = 0; i < w.x.size(); ++i) csv << w.x[i];
          csv << static_cast<int>(w.stable);
          csv.end_row();
        }
        csv.close();
      }
      nlohmann::json meta = analyses::run_metadata("bifurcation", invocation.arguments);
      meta["inputs"] = inputs;
      meta["results"] = results;
      nlohmann::json files = {"families.csv", "poincare.csv", "metadata.json"};
      analyses::write_json(out->file("metadata.json"), meta);
      analyses::PlotRunner plots(invocation.err);
      if (plots.run("plot_bifurcation.py", {"--dir", out->staging().string(), "--png",
                                            out->file("bifurcation.png").string()}))
        files.push_back("bifurcation.png");
      meta["outputs"] = files;
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (output_.json) {
      print_json(invocation.out, nlohmann::json{{"inputs", inputs}, {"results", results}});
    } else {
      std::ostringstream os;
      os << std::setprecision(8) << ship.name() << " " << model_ << ", Fn " << number_text(fn)
         << ", lambda/L " << number_text(lambda_over_l) << ": overtaken motion continued in "
         << param_ << " from " << number_text(from) << " to " << number_text(to) << " ("
         << d.families.size() << " families, " << d.section.size() << " wave passages, "
         << std::setprecision(3) << compute_s << " s)\n"
         << std::setprecision(8);
      for (std::size_t f = 0; f < d.families.size(); ++f) {
        const cont::OrbitBranch& b = d.families[f];
        os << "  family " << f;
        if (d.parent[f] >= 0) os << " (doubled from " << d.parent[f] << ")";
        os << ": " << b.orbits.size() << " orbits over "
           << std::lround(-b.orbits.front().shift[FourDof::kPosition]) << " wave(s); "
           << b.stop_reason;
        for (const auto& sp : b.special_points)
          if (sp.type != cont::PointType::Start && sp.type != cont::PointType::End)
            os << "; " << sp.label << " at " << param_ << " = "
               << cli_value(sp.point(b).p[parameter]);
        os << '\n';
      }
      if (out) os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    return kExitOk;
  }

 private:
  LoadingFlags loading_;
  std::string ship_, model_, param_, from_, to_, fn_, lambda_over_l_, heading_deg_, steepness_,
      max_orbits_;
  FourDofModelFlags model_flags_;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_bifurcation_command() {
  return std::make_unique<BifurcationCommand>();
}

}  // namespace capsize_cli
