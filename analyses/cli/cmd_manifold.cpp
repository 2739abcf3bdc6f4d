// capsize manifold MODEL [--ship SHIP] [--size N] [--set NAME=VALUE ...] [--x0 V1,V2,...]
//                  [--kind unstable|stable] [--branch both|plus|minus] [--max-time T]
//                  [--max-arclength S] [--spacing DS] [--target V1,V2,... --radius R]
//                  [--boundary NAME<VALUE | NAME>VALUE ...] [--plot X,Y] [--json] [--out DIR]
// The one-dimensional unstable (or stable) manifold of a saddle equilibrium (Newton from --x0,
// default the model's start state), grown by CVODES from the second-order seed
// (cont/manifold/invariant_manifold.hpp), parametrised by arclength. Fates: the branch ends at
// --max-arclength or --max-time, on entering the ball of radius --radius around the equilibrium
// nearest --target (every lift of it for models with periodic coordinates), or on crossing a
// --boundary. Output: CSV on stdout (branch, arclength, t, states), or --out DIR with
// manifold.csv, metadata.json (fates, seed, saddle) and manifold.png (the --plot projection).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "analyses/io/manifold_writer.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "analyses/models/model_catalogue.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/manifold/invariant_manifold.hpp"

namespace capsize_cli {

namespace {

class ManifoldCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("MODEL", model_, "Built-in model (see `capsize models`)")->required();
    app.add_option("--ship", ship_, "Ship (built-in name or file) for ship models");
    app.add_option("--size", size_, "Size N of discretised models");
    app.add_option("--set", sets_, "Set a parameter: NAME=VALUE (repeatable)")
        ->allow_extra_args(false);
    app.add_option("--x0", x0_, "Guess of the saddle, comma-separated (default: start state)");
    app.add_option("--kind", kind_, "unstable (default) or stable");
    app.add_option("--branch", branch_, "both (default), plus or minus");
    app.add_option("--max-time", max_time_, "Time limit per branch (default 100)");
    app.add_option("--max-arclength", max_arclength_, "Arclength limit per branch (default none)");
    app.add_option("--spacing", spacing_,
                   "Resample at this arclength step (default: every integrator step)");
    app.add_option("--target", target_,
                   "Guess of an equilibrium whose neighbourhood ends a branch");
    app.add_option("--radius", radius_, "Radius of that neighbourhood (default 1e-3)");
    app.add_option("--boundary", boundaries_, "End a branch on crossing NAME<VALUE or NAME>VALUE")
        ->allow_extra_args(false);
    app.add_option("--plot", plot_,
                   "Projection for the PNG: two state names (default: the first two)");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    const analyses::ModelInstance instance = analyses::instantiate_model(model_, ship_, size_);
    const cont::VectorField& field = *instance.field;
    const cont::Parameters& parameters = field.parameters();
    const int n = field.dim();
    const auto names = field.state_names();
    cont::Vec p = parameters_with_sets(sets_, instance);
    if (field.forcing_period(p))
      throw cont::InputError("MODEL", model_, "is periodically forced: it has no equilibria");

    cont::ManifoldSettings settings;
    if (kind_ == "stable") {
      settings.kind = cont::ManifoldKind::Stable;
    } else if (kind_ != "unstable") {
      throw cont::InputError("--kind", kind_, "expected unstable or stable");
    }
    if (branch_ == "plus") {
      settings.branches = +1;
    } else if (branch_ == "minus") {
      settings.branches = -1;
    } else if (branch_ != "both") {
      throw cont::InputError("--branch", branch_, "expected both, plus or minus");
    }
    settings.max_time = positive_number(max_time_, "--max-time");
    if (!max_arclength_.empty())
      settings.max_arclength = positive_number(max_arclength_, "--max-arclength");
    if (!spacing_.empty()) settings.output_spacing = positive_number(spacing_, "--spacing");
    const double radius = positive_number(radius_, "--radius");

    const cont::Vec guess =
        x0_.empty() ? start_state(instance, field, p) : vector(x0_, "--x0", field);
    cont::Saddle saddle;
    try {
      saddle = cont::locate_saddle(field, guess, p);
    } catch (const cont::NumericalError& e) {
      throw cont::NumericalError("manifold",
                                 std::string("no hyperbolic equilibrium near --x0: ") + e.what());
    }
    const auto periodic = field.periodic_coordinates();
    if (!target_.empty()) {
      const cont::Vec t = cont::find_equilibrium(field, vector(target_, "--target", field), p);
      settings.events.push_back(cont::converged_to_equilibrium(
          "reached the target equilibrium", t, radius, cont::Vec::Ones(n), periodic, 0));
    }
    for (const auto& text : boundaries_) settings.events.push_back(boundary(text, names));

    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);
    const auto [px, py] = projection(names);

    const double setup_s = clock.seconds();
    const cont::Manifold w = cont::grow_manifold(field, saddle, settings);
    const double compute_s = clock.seconds() - setup_s;

    nlohmann::json result{{"model", field.name()},
                          {"kind", kind_},
                          {"parameters", parameter_json(parameters, p)},
                          {"saddle", vec_json(saddle.x)},
                          {"eigenvalue", w.direction.eigenvalue},
                          {"eigenvector", vec_json(w.direction.right)},
                          {"seed_distance", w.seed_distance},
                          {"seed_error_estimate", w.seed_error_estimate},
                          {"state_names", names}};
    nlohmann::json branches = nlohmann::json::array();
    bool failed = false;
    for (const auto& b : w.branches) {
      failed = failed || b.fate == cont::ManifoldFate::IntegrationFailed;
      branches.push_back({{"orientation", b.orientation},
                          {"fate", cont::to_string(b.fate)},
                          {"fate_name", b.fate_name},
                          {"end_t", b.end.t},
                          {"end_arclength", b.end.arclength},
                          {"end_state", vec_json(b.end.x)},
                          {"points", b.points.size()},
                          {"steps", b.statistics.steps},
                          {"message", b.message}});
    }
    result["branches"] = branches;

    if (out) {
      nlohmann::json meta = analyses::run_metadata("manifold", invocation.arguments);
      meta["inputs"] = {{"model", field.name()}, {"kind", kind_}, {"branch", branch_}};
      meta["results"] = result;
      meta["plot"] = {{"x", names[static_cast<std::size_t>(px)]},
                      {"y", names[static_cast<std::size_t>(py)]}};
      {
        std::ofstream csv(out->file("manifold.csv"));
        analyses::write_manifold_csv(csv, w, names);
      }
      meta["outputs"] = {"manifold.csv", "metadata.json"};
      meta["timings_s"] = {{"setup", setup_s}, {"compute", compute_s}};
      analyses::write_json(out->file("metadata.json"), meta);
      analyses::PlotRunner plots(invocation.err);
      if (plots.run("plot_manifold.py", {"--csv", out->file("manifold.csv").string(), "--meta",
                                         out->file("metadata.json").string(), "--png",
                                         out->file("manifold.png").string()}))
        meta["outputs"].push_back("manifold.png");
      meta["timings_s"]["total"] = clock.seconds();
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (output_.json) {
      print_json(invocation.out, result);
    } else if (out) {
      std::ostringstream os;
      os << field.name() << ": " << kind_ << " manifold of the saddle at (" << text(saddle.x)
         << "), eigenvalue " << w.direction.eigenvalue << '\n';
      for (const auto& b : w.branches)
        os << "  branch " << (b.orientation > 0 ? "+" : "-") << ": " << cont::to_string(b.fate)
           << " (" << b.fate_name << ") at t = " << b.end.t << ", arclength " << b.end.arclength
           << ", state (" << text(b.end.x) << ")\n";
      os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    } else {
      analyses::write_manifold_csv(invocation.out, w, names);
    }
    if (!failed) return kExitOk;
    print_error(invocation.err,
                "manifold: the integrator failed on a branch (what was computed "
                "is kept; see the branch's message)");
    return kExitNumericalError;
  }

 private:
  static cont::Vec vector(const std::string& text, const char* flag,
                          const cont::VectorField& field) {
    std::vector<double> values;
    std::stringstream in(text);
    for (std::string token; std::getline(in, token, ',');)
      values.push_back(analyses::parse_number(token, flag));
    if (static_cast<int>(values.size()) != field.dim())
      throw cont::InputError(flag, text,
                             "has " + std::to_string(values.size()) + " values; model " +
                                 field.name() + " has " + std::to_string(field.dim()) + " states");
    return Eigen::Map<const cont::Vec>(values.data(), field.dim());
  }

  static cont::Vec start_state(const analyses::ModelInstance& instance,
                               const cont::VectorField& field, const cont::Vec& p) {
    try {
      return instance.start_state(field, p);
    } catch (const cont::InputError& e) {
      throw cont::InputError(
          "--x0", "", "not given, and the model has no start state: " + std::string(e.what()));
    }
  }

  static cont::FateEvent boundary(const std::string& text, const std::vector<std::string>& names) {
    const auto op = text.find_first_of("<>");
    if (op == std::string::npos || op == 0)
      throw cont::InputError("--boundary", text, "expected NAME<VALUE or NAME>VALUE");
    const std::string name = text.substr(0, op);
    int i = -1;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) i = static_cast<int>(k);
    if (i < 0) throw cont::InputError("--boundary", text, "no state named '" + name + "'");
    const double value = analyses::parse_number(text.substr(op + 1), "--boundary");
    const bool below = text[op] == '<';
    return cont::crossed_boundary(
        "crossed " + text,
        [i, value, below](const cont::Vec& x) { return below ? value - x[i] : x[i] - value; }, 0);
  }

  std::pair<int, int> projection(const std::vector<std::string>& names) const {
    if (plot_.empty()) return {0, names.size() > 1 ? 1 : 0};
    const auto comma = plot_.find(',');
    if (comma == std::string::npos) throw cont::InputError("--plot", plot_, "expected X,Y");
    auto index = [&](const std::string& name) {
      for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return static_cast<int>(k);
      throw cont::InputError("--plot", plot_, "no state named '" + name + "'");
    };
    return {index(plot_.substr(0, comma)), index(plot_.substr(comma + 1))};
  }

  static std::string text(const cont::Vec& x) {
    std::ostringstream os;
    os << std::setprecision(8);
    for (int k = 0; k < x.size(); ++k) os << (k ? ", " : "") << x[k];
    return os.str();
  }
  static nlohmann::json vec_json(const cont::Vec& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  }
  static nlohmann::json parameter_json(const cont::Parameters& parameters, const cont::Vec& p) {
    nlohmann::json out = nlohmann::json::object();
    for (int i = 0; i < parameters.size(); ++i) out[parameters[i].name] = p[i];
    return out;
  }

  std::string model_, ship_, size_, x0_, kind_ = "unstable", branch_ = "both", max_time_ = "100",
                                         max_arclength_, spacing_, target_, radius_ = "1e-3", plot_;
  std::vector<std::string> sets_, boundaries_;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_manifold_command() {
  return std::make_unique<ManifoldCommand>();
}

}  // namespace capsize_cli
