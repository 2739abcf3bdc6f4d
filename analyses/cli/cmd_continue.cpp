// capsize continue MODEL --param P --from A --to B [--set NAME=VALUE ...] [--size N]
//                  [--ds DS] [--ds-min ..] [--ds-max ..] [--max-points N] [--component C]
//                  [--periodic [--hopf K] [--ntst N] [--ncol M] [--max-period T]]
//                  [--json] [--out DIR]
// Continues the equilibrium branch of a built-in model from its start point at P = A towards
// P = B (cont::continue_equilibria) and reports the special points: type, parameters, state.
// With --periodic it then continues the family of periodic orbits born at the K-th Hopf point
// of that branch (cont::continue_orbits_from_hopf; collocation with NTST intervals of NCOL Gauss
// points), with Floquet multipliers and its folds of cycles (LPC), period doublings (PD) and
// Neimark-Sacker points (TR), within the same parameter interval. For a periodically forced
// model whose start state is a solution at all times (e.g. mathieu's upright x = 0) that
// constant orbit is continued instead.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "analyses/io/branch_writer.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/orbit_writer.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "analyses/models/model_catalogue.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/periodic/orbit_continuation.hpp"

namespace capsize_cli {

namespace {

class ContinueCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("MODEL", model_, "Built-in model (see `capsize models`)")->required();
    app.add_option("--ship", ship_, "Ship (built-in name or file) for ship models");
    app.add_option("--param", parameter_, "Continuation parameter (default: the model's)");
    app.add_option("--from", from_, "Start value of the parameter")->required();
    app.add_option("--to", to_, "End value of the parameter")->required();
    app.add_option("--set", sets_, "Fix another parameter: NAME=VALUE (repeatable)")
        ->allow_extra_args(false);  // one NAME=VALUE per --set, so MODEL may follow it
    app.add_option("--size", size_, "Size N of discretised models (e.g. bratu)");
    app.add_option("--ds", ds_, "Initial arclength step");
    app.add_option("--ds-min", ds_min_, "Minimum arclength step");
    app.add_option("--ds-max", ds_max_, "Maximum arclength step");
    app.add_option("--max-points", max_points_, "Point budget of the branch");
    app.add_option("--component", component_,
                   "State component on the diagram's vertical axis, or `norm` (max norm)");
    app.add_flag("--periodic", periodic_,
                 "Also continue the periodic orbits born at a Hopf point of the branch");
    app.add_option("--hopf", hopf_, "Which Hopf point of the branch starts the orbits (1, 2, ...)");
    app.add_option("--ntst", ntst_, "Collocation mesh intervals of the orbits (default 40)");
    app.add_option("--ncol", ncol_, "Gauss collocation points per interval, 2-7 (default 4)");
    app.add_option("--max-period", max_period_, "Stop the orbit family above this period");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    const analyses::ModelInstance instance = analyses::instantiate_model(model_, ship_, size_);
    const cont::VectorField& field = *instance.field;
    const cont::Parameters& parameters = field.parameters();

    cont::Vec p = parameters_with_sets(sets_, instance);
    const std::string name = parameter_.empty() ? instance.default_parameter : parameter_;
    const int free = parameters.index(name, "--param");
    const double from = analyses::parse_number(from_, "--from");
    const double to = analyses::parse_number(to_, "--to");
    if (from == to) throw cont::InputError("--to", to_, "equals --from; nothing to continue");
    if (instance.check_parameter) {
      instance.check_parameter(free, from);
      instance.check_parameter(free, to);
    }
    p[free] = from;

    cont::EquilibriumSettings settings;
    auto& arclength = settings.arclength;
    arclength.parameter_min = std::min(from, to);
    arclength.parameter_max = std::max(from, to);
    arclength.direction = to > from ? +1 : -1;
    if (!ds_.empty()) arclength.initial_step = positive_number(ds_, "--ds");
    if (!ds_min_.empty()) arclength.min_step = positive_number(ds_min_, "--ds-min");
    if (!ds_max_.empty()) arclength.max_step = positive_number(ds_max_, "--ds-max");
    if (arclength.min_step > arclength.max_step)
      throw cont::InputError("--ds-min",
                             ds_min_.empty() ? number_text(arclength.min_step) : ds_min_,
                             "is larger than the maximum step " + number_text(arclength.max_step));
    arclength.initial_step =
        std::clamp(arclength.initial_step, arclength.min_step, arclength.max_step);
    if (!max_points_.empty())
      arclength.max_points = analyses::parse_integer(max_points_, "--max-points", 2, 10'000'000);
    const std::string component = component_.empty() ? default_component(field) : component_;
    check_component(field, component);
    const OrbitOptions orbit_options = parse_orbit_options();

    // Prepare the output directory before computing, so that a bad --out fails fast.
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    const cont::Vec x0 = instance.start_state(field, p);
    const double setup_s = clock.seconds();
    const cont::Branch branch = cont::continue_equilibria(field, x0, p, free, settings);
    const double continuation_s = clock.seconds() - setup_s;

    // Periodic orbits, after the equilibria so that a failure keeps the branch.
    std::optional<cont::OrbitBranch> family;
    std::string orbit_failure;
    double orbit_s = 0.0;
    if (periodic_) {
      const double orbit_setup = clock.seconds();
      try {
        family = continue_orbits(field, branch, free, settings, orbit_options);
      } catch (const cont::NumericalError& e) {
        orbit_failure = e.what();
      }
      orbit_s = clock.seconds() - orbit_setup;
    }

    nlohmann::json result{{"model", field.name()},
                          {"parameter", name},
                          {"from", from},
                          {"to", to},
                          {"parameters", parameter_json(parameters, p)},
                          {"branch", analyses::branch_json(branch)}};
    if (family) result["orbits"] = analyses::branch_json(*family);
    if (instance.size > 0) result["size"] = instance.size;
    if (!instance.ship.empty()) result["ship"] = instance.ship;

    if (out) {
      nlohmann::json meta = analyses::run_metadata("continue", invocation.arguments);
      meta["inputs"] = result;
      meta["inputs"].erase("branch");
      meta["settings"] = branch.settings;
      meta["settings"]["initial_step"] = arclength.initial_step;
      meta["settings"]["min_step"] = arclength.min_step;
      meta["settings"]["max_step"] = arclength.max_step;
      meta["settings"]["max_points"] = arclength.max_points;
      meta["settings"]["newton_residual_tolerance"] = arclength.newton.residual_tolerance;
      meta["settings"]["newton_step_tolerance"] = arclength.newton.step_tolerance;
      meta["branch"] = analyses::branch_json(branch);
      meta["plot"] = {{"x", name}, {"y", component}};
      analyses::write_branch_csv(branch, out->file("branch.csv"));
      analyses::write_special_points_csv(branch, out->file("special_points.csv"));
      meta["outputs"] = {"branch.csv", "special_points.csv", "metadata.json"};
      meta["timings_s"] = {{"setup", setup_s}, {"continuation", continuation_s}};
      analyses::write_json(out->file("metadata.json"), meta);
      analyses::PlotRunner plots(invocation.err);
      if (plots.run("plot_branch.py", {"--branch", out->file("branch.csv").string(), "--special",
                                       out->file("special_points.csv").string(), "--meta",
                                       out->file("metadata.json").string(), "--png",
                                       out->file("bifurcation_diagram.png").string()})) {
        meta["outputs"].push_back("bifurcation_diagram.png");
      }
      if (family) {
        analyses::write_branch_csv(*family, out->file("orbits.csv"));
        analyses::write_special_points_csv(*family, out->file("orbit_special_points.csv"));
        analyses::write_multipliers_csv(*family, out->file("multipliers.csv"));
        analyses::write_orbit_profiles_csv(
            *family, out->file("orbit_profiles.csv"),
            std::max(1, static_cast<int>(family->orbits.size() / 10)));
        for (const char* f :
             {"orbits.csv", "orbit_special_points.csv", "multipliers.csv", "orbit_profiles.csv"})
          meta["outputs"].push_back(f);
        meta["orbits"] = analyses::branch_json(*family);
        meta["orbit_settings"] = {{"ntst", family->settings.at("ntst")},
                                  {"ncol", family->settings.at("ncol")}};
        meta["timings_s"]["orbits"] = orbit_s;
        nlohmann::json orbit_meta = meta;
        orbit_meta["branch"] = meta["orbits"];
        orbit_meta["plot"] = {{"x", name}, {"y", "amplitude"}};
        analyses::write_json(out->file("orbit_plot.json"), orbit_meta);
        if (plots.run("plot_branch.py", {"--branch", out->file("orbits.csv").string(), "--special",
                                         out->file("orbit_special_points.csv").string(), "--meta",
                                         out->file("orbit_plot.json").string(), "--png",
                                         out->file("orbit_diagram.png").string()}))
          meta["outputs"].push_back("orbit_diagram.png");
        meta["outputs"].push_back("orbit_plot.json");
      }
      if (!orbit_failure.empty()) meta["orbit_failure"] = orbit_failure;
      meta["timings_s"]["total"] = clock.seconds();
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (!orbit_failure.empty()) {
      // The equilibria (and their outputs) are kept; the orbits could not be computed.
      if (output_.json)
        print_json(invocation.out, result);
      else
        print_text(invocation.out, field, branch, name, out ? out->target().string() : "");
      throw cont::NumericalError("periodic orbits", orbit_failure);
    }

    if (output_.json) {
      print_json(invocation.out, result);
    } else {
      print_text(invocation.out, field, branch, name, out ? out->target().string() : "");
      if (family) print_orbits(invocation.out, *family, name);
    }
    return kExitOk;
  }

 private:
  struct OrbitOptions {
    int ntst = 40, ncol = 4, hopf = 1;
    std::optional<double> max_period;
  };

  // Read before anything is computed, so that a bad flag fails fast with no output.
  OrbitOptions parse_orbit_options() const {
    OrbitOptions o;
    if (!ntst_.empty()) o.ntst = analyses::parse_integer(ntst_, "--ntst", 2, 100000);
    if (!ncol_.empty()) o.ncol = analyses::parse_integer(ncol_, "--ncol", 2, 7);
    if (!hopf_.empty()) o.hopf = analyses::parse_integer(hopf_, "--hopf", 1, 1000);
    if (!max_period_.empty()) o.max_period = positive_number(max_period_, "--max-period");
    return o;
  }

  cont::OrbitBranch continue_orbits(const cont::VectorField& field, const cont::Branch& branch,
                                    int free, const cont::EquilibriumSettings& eq,
                                    const OrbitOptions& options) const {
    cont::OrbitSettings settings;
    settings.arclength = eq.arclength;
    settings.arclength.initial_step = std::min(eq.arclength.initial_step, 0.01);
    settings.arclength.max_step = std::max(eq.arclength.max_step, 0.5);
    if (options.max_period) settings.max_period = *options.max_period;
    const cont::CollocationMesh mesh(options.ntst, options.ncol);
    const cont::Point& start = branch.points.front();
    if (field.forcing_period(start.p)) {
      // A forced model: the start state must be a solution at every time (checked at 16 times
      // over the forcing period); that constant orbit is continued.
      const double T = *field.forcing_period(start.p);
      for (int k = 0; k < 16; ++k)
        if (field(T * k / 16.0, start.x, start.p).lpNorm<Eigen::Infinity>() > 1e-10)
          throw cont::InputError("--periodic", field.name(),
                                 "forced model whose start state is not a solution at all times; "
                                 "no periodic orbit to start from");
      cont::PeriodicOrbit orbit;
      orbit.mesh = mesh;
      orbit.values = start.x.replicate(1, mesh.points());
      orbit.period = T;
      orbit.parameters = start.p;
      orbit.shift = cont::Vec::Zero(field.dim());
      return cont::continue_periodic_orbits(field, orbit, free, settings);
    }
    const auto hopfs = branch.special(cont::PointType::Hopf);
    const int k = options.hopf;
    if (hopfs.empty())
      throw cont::NumericalError("periodic orbit start",
                                 "no Hopf point on the equilibrium branch (" +
                                     std::to_string(branch.points.size()) +
                                     " points); nothing to start the orbits from");
    if (k > static_cast<int>(hopfs.size()))
      throw cont::InputError("--hopf", hopf_,
                             "the branch has " + std::to_string(hopfs.size()) + " Hopf point(s)");
    return cont::continue_orbits_from_hopf(field, branch, hopfs[static_cast<std::size_t>(k - 1)],
                                           mesh, settings);
  }

  static void print_orbits(std::ostream& os, const cont::OrbitBranch& family,
                           const std::string& parameter) {
    os << "periodic orbits: " << family.orbits.size() << " continued in " << parameter
       << "; stopped: " << family.stop_reason << '\n';
    for (const auto& w : family.warnings) os << "  warning: " << w << '\n';
    for (const auto& sp : family.special_points) {
      const auto& o = family.orbits[sp.index];
      std::ostringstream line;
      line << std::setprecision(10) << "  " << std::left << std::setw(3) << sp.label << ' '
           << std::setw(16) << cont::to_name(sp.type) << ' ' << parameter << " = "
           << o.parameters[family.free_parameters[0]] << "  period = " << o.period
           << "  unstable multipliers: " << o.floquet.unstable;
      if (o.floquet.autonomous)
        line << "  |trivial - 1| = " << std::setprecision(2) << o.floquet.trivial_error;
      os << line.str() << '\n';
    }
  }

  static std::string default_component(const cont::VectorField& field) {
    return field.dim() <= 4 ? field.state_names().front() : "norm";
  }

  static void check_component(const cont::VectorField& field, const std::string& component) {
    if (component == "norm") return;
    const auto names = field.state_names();
    if (std::find(names.begin(), names.end(), component) != names.end()) return;
    std::string known = "norm";
    for (const auto& n : names) {
      if (known.size() > 200) {
        known += ", ...";
        break;
      }
      known += ", " + n;
    }
    throw cont::InputError("--component", component, "unknown state component; known: " + known);
  }

  static nlohmann::json parameter_json(const cont::Parameters& parameters, const cont::Vec& p) {
    nlohmann::json out = nlohmann::json::object();
    for (int i = 0; i < parameters.size(); ++i) out[parameters[i].name] = p[i];
    return out;
  }

  static void print_text(std::ostream& os, const cont::VectorField& field,
                         const cont::Branch& branch, const std::string& parameter,
                         const std::string& out_dir) {
    os << field.name() << ": " << branch.points.size() << " equilibria continued in " << parameter
       << "; stopped: " << branch.stop_reason << '\n';
    if (branch.special_points.empty()) {
      os << "no special points\n";
    } else {
      os << "special points:\n";
      const auto names = branch.parameter_names;
      for (const auto& sp : branch.special_points) {
        const cont::Point& point = sp.point(branch);
        std::ostringstream line;
        line << std::setprecision(10) << "  " << std::left << std::setw(3) << sp.label << ' '
             << std::setw(14) << cont::to_name(sp.type);
        for (int i : branch.free_parameters)
          line << ' '
               << (static_cast<std::size_t>(i) < names.size() ? names[static_cast<std::size_t>(i)]
                                                              : "p")
               << " = " << point.p[i];
        if (point.x.size() <= 4) {
          for (Eigen::Index i = 0; i < point.x.size(); ++i)
            line << "  " << branch.state_names[static_cast<std::size_t>(i)] << " = " << point.x[i];
        } else {
          line << "  max|x| = " << point.x.cwiseAbs().maxCoeff();
        }
        if (point.stability_known()) line << "  unstable eigenvalues: " << point.unstable;
        os << line.str() << '\n';
      }
    }
    if (!out_dir.empty()) os << "written to " << out_dir << '\n';
  }

  std::string model_, ship_, parameter_, from_, to_, size_, ds_, ds_min_, ds_max_, component_;
  std::string max_points_, hopf_, ntst_, ncol_, max_period_;
  bool periodic_ = false;
  std::vector<std::string> sets_;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_continue_command() {
  return std::make_unique<ContinueCommand>();
}

}  // namespace capsize_cli
