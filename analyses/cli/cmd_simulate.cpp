// capsize simulate MODEL --t-end T [--t0 T0] [--dt DT] [--x0 V1,V2,...] [--set NAME=VALUE ...]
//                  [--ship SHIP] [--size N] [--method bdf|adams] [--rtol R] [--atol A]
//                  [--max-steps N] [--json] [--out DIR]
// capsize simulate SHIP --model 4dof|6dof --fn F --heading-deg CHI --lambda-over-l R --steepness S
//                  [--t-end T] [--dt DT] [--x0 V1,...] [--xi0 X] [--phi-max-deg A]
//                  [--broaching-deg A] [--roll-damping A[,B]] [--restoring calm|wave] [--rtol R]
//                  [--atol A] [--max-steps N] [--integral-gain K] [--fixed-yaw | --fixed-rudder]
//                  [--json]
//                  [--out DIR]
//                  [--spectrum jonswap|pierson-moskowitz|bretschneider --hs H [--tp T] [--t1 T]
//                   [--gamma G] [--components N] [--seed S]]
// Integrates a built-in model in time (analyses::simulate, SUNDIALS CVODES) and writes the time
// series: CSV on stdout, or `--out DIR` (timeseries.csv + metadata.json, all or nothing), or the
// one JSON object of `--json`. Without --x0 the run starts from the model's start equilibrium.
// If the integrator fails (step budget, blow-up) the series up to the failure is still written
// and the exit code is 3.
// With --model 4dof the positional argument is a ship and the run is the surge-sway-yaw-roll
// model (ship::FourDof, autopilot with the exact rudder clamp; analyses/simulation/
// four_dof_run.hpp), classified as periodic, surf-riding, broaching or capsize; --out DIR holds
// timeseries.csv, metadata.json and timeseries.png (main signals, if matplotlib is available).
// --model 6dof runs ship::SixDof the same way (heave, pitch and radiation memory added; its
// default start is at rest in heave and pitch on the calm-water attitude).
// --spectrum ... adds a long-crested irregular sea (one realisation, --seed) to the regular wave
// of --steepness (then optional, default 0); --lambda-over-l then only sets the wave-fixed frame
// of xi_G (default: the peak wavelength).
// --fixed-yaw restrains the yaw (FourDofOptions::yaw_fixed; seed 000 sec. 6b): the heading,
// yaw rate and rudder stay at their start values (chi_c, 0, 0 by default; --x0 must give r = 0),
// so the heading column is constant and the outcome is never broaching. --fixed-rudder holds
// the rudder at its start value with the yaw free (FourDofOptions::rudder_held; sec. 6a).
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "analyses/models/model_catalogue.hpp"
#include "analyses/simulation/four_dof_run.hpp"
#include "analyses/simulation/time_series.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/six_dof.hpp"

namespace capsize_cli {

namespace {

class SimulateCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("MODEL", model_,
                   "Built-in model (see `capsize models`), or the SHIP with --model 4dof")
        ->required();
    loading_.add_to(app);
    app.add_option("--model", ship_model_,
                   "4dof or 6dof: the positional argument is a ship (see below)");
    app.add_option("--fn", fn_, "4dof: nominal Froude number of the propeller rate");
    app.add_option("--heading-deg", heading_deg_,
                   "4dof: autopilot course chi_c [deg], + starboard");
    app.add_option("--lambda-over-l", lambda_over_l_, "4dof: wavelength over L_bp, in [0.2, 10]");
    app.add_option("--steepness", steepness_,
                   "4dof: wave steepness H/lambda in [0, 1/7) (0: calm water)");
    app.add_option("--xi0", xi0_, "4dof: initial xi_G/lambda (default 0.5: G on a crest)");
    app.add_option("--phi-max-deg", phi_max_deg_, "4dof: capsize roll angle [deg] (default 90)");
    app.add_option("--roll-damping", roll_damping_,
                   "4dof: roll extinction coefficients A[,B] (b in 1/rad), for ships without "
                   "[roll_damping]");
    model_flags_.add_to(app);
    sea_.add_to(app);
    app.add_option("--integral-gain", integral_gain_,
                   "4dof/6dof: K_I [1/s] of a PID autopilot (default 0: the ship's PD autopilot)");
    app.add_flag("--fixed-yaw", fixed_yaw_,
                 "4dof/6dof: yaw restrained, heading and rudder held at their start values "
                 "(seed 000's \"yaw fixed\"; never broaching)");
    app.add_flag("--fixed-rudder", fixed_rudder_,
                 "4dof/6dof: rudder held at its start value with the yaw free, no autopilot "
                 "(seed 000's following-sea runs)");
    app.add_flag("--no-diffraction", no_diffraction_,
                 "6dof: leave out the heave and pitch diffraction (Froude-Krylov only)");
    app.add_option("--broaching-deg", broaching_deg_,
                   "4dof: heading deviation of broaching [deg] (default 30)");
    app.add_option("--ship", ship_, "Ship (built-in name or file) for ship models");
    app.add_option("--size", size_, "Size N of discretised models (e.g. bratu)");
    app.add_option("--set", sets_, "Set a parameter: NAME=VALUE (repeatable)")
        ->allow_extra_args(false);  // one NAME=VALUE per --set, so MODEL may follow it
    app.add_option("--x0", x0_,
                   "Initial state, comma-separated in the order of `capsize models` "
                   "(default: the model's start equilibrium)");
    app.add_option("--t0", t0_, "Start time (default 0)");
    app.add_option("--t-end", t_end_, "End time (4dof: default 600 s)");
    app.add_option("--dt", dt_, "Output step (default: every internal step of the integrator)");
    app.add_option("--method", method_, "bdf (stiff, the default) or adams (non-stiff)");
    app.add_option("--rtol", rtol_, "Relative tolerance (default 1e-8)");
    app.add_option("--atol", atol_, "Absolute tolerance (default 1e-10)");
    app.add_option("--max-steps", max_steps_,
                   "Budget of internal steps over the whole run (default 100000)");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    if (!ship_model_.empty()) return run_four_dof(invocation);
    for (const auto& [flag, value] : {std::pair<const char*, const std::string*>{"--fn", &fn_},
                                      {"--heading-deg", &heading_deg_},
                                      {"--lambda-over-l", &lambda_over_l_},
                                      {"--steepness", &steepness_},
                                      {"--xi0", &xi0_},
                                      {"--phi-max-deg", &phi_max_deg_},
                                      {"--broaching-deg", &broaching_deg_},
                                      {"--roll-damping", &roll_damping_},
                                      {"--restoring", &model_flags_.restoring},
                                      {"--integral-gain", &integral_gain_}})
      if (!value->empty()) throw cont::InputError(flag, *value, "only with --model 4dof");
    if (model_flags_.wave_lift) throw cont::InputError("--wave-lift", "", "only with --model 4dof");
    if (fixed_yaw_) throw cont::InputError("--fixed-yaw", "", "only with --model 4dof or 6dof");
    if (fixed_rudder_)
      throw cont::InputError("--fixed-rudder", "", "only with --model 4dof or 6dof");
    if (sea_.given()) throw cont::InputError("--spectrum", sea_.spectrum, "only with --model");
    sea_.check_unused();
    if (t_end_.empty()) throw cont::InputError("--t-end", "", "is required");
    analyses::Stopwatch clock;
    const analyses::ModelInstance instance = analyses::instantiate_model(model_, ship_, size_);
    const cont::VectorField& field = *instance.field;
    const cont::Parameters& parameters = field.parameters();

    cont::Vec p = parameters.defaults();
    for (const auto& assignment : sets_) {
      const auto eq = assignment.find('=');
      if (eq == std::string::npos || eq == 0)
        throw cont::InputError("--set", assignment, "expected NAME=VALUE");
      const int i = parameters.index(assignment.substr(0, eq), "--set");
      p[i] = analyses::parse_number(assignment.substr(eq + 1), "--set");
      if (instance.check_parameter) instance.check_parameter(i, p[i]);
    }

    analyses::SimulationSettings settings;
    if (!t0_.empty()) settings.t0 = analyses::parse_number(t0_, "--t0");
    settings.t_end = analyses::parse_number(t_end_, "--t-end");
    if (!(settings.t_end > settings.t0))
      throw cont::InputError("--t-end", t_end_,
                             "must be later than the start time " + number_text(settings.t0));
    if (!dt_.empty()) {
      settings.dt = positive_number(dt_, "--dt");
      analyses::output_grid(settings.t0, settings.t_end, settings.dt);  // checks the count
    }
    cont::IntegratorSettings& integrator = settings.integrator;
    integrator.method = parse_method(method_);
    if (!rtol_.empty()) {
      integrator.rtol = positive_number(rtol_, "--rtol");
      if (integrator.rtol >= 1.0) throw cont::InputError("--rtol", rtol_, "must be < 1");
    }
    if (!atol_.empty()) integrator.atol = positive_number(atol_, "--atol");
    if (!max_steps_.empty())
      integrator.step_budget = analyses::parse_integer(max_steps_, "--max-steps", 1, 2'000'000'000);

    const cont::Vec x0 = initial_state(instance, field, p);

    // Prepare the output directory before computing, so that a bad --out fails fast.
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    const double setup_s = clock.seconds();
    const analyses::TimeSeries series = analyses::simulate(field, p, x0, settings);
    const double integration_s = clock.seconds() - setup_s;

    nlohmann::json inputs{{"model", field.name()},
                          {"parameters", parameter_json(parameters, p)},
                          {"x0", vector_json(x0)},
                          {"t0", settings.t0},
                          {"t_end", settings.t_end}};
    if (settings.dt > 0.0) inputs["dt"] = settings.dt;
    if (instance.size > 0) inputs["size"] = instance.size;
    if (!instance.ship.empty()) inputs["ship"] = instance.ship;
    const nlohmann::json settings_json{{"integrator", "SUNDIALS CVODES"},
                                       {"method", cont::to_string(integrator.method)},
                                       {"rtol", integrator.rtol},
                                       {"atol", integrator.atol},
                                       {"step_budget", integrator.step_budget},
                                       {"output", settings.dt > 0.0 ? "every dt" : "every step"}};

    if (out) {
      nlohmann::json meta = analyses::run_metadata("simulate", invocation.arguments);
      meta["inputs"] = inputs;
      meta["settings"] = settings_json;
      meta["results"] = results_json(series);
      meta["state"] = state_json(field);
      analyses::write_time_series_csv(series, out->file("timeseries.csv"));
      meta["outputs"] = {"timeseries.csv", "metadata.json"};
      meta["timings_s"] = {
          {"setup", setup_s}, {"integration", integration_s}, {"total", clock.seconds()}};
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }

    if (output_.json) {
      nlohmann::json result = inputs;
      result["settings"] = settings_json;
      result["results"] = results_json(series);
      result["state_names"] = series.state_names;
      result["t"] = series.t;
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& x : series.x) rows.push_back(vector_json(x));
      result["x"] = std::move(rows);
      print_json(invocation.out, result);
    } else if (out) {
      std::ostringstream os;
      os << field.name() << ": " << series.size()
         << " samples from t = " << number_text(settings.t0) << " to "
         << number_text(series.t.empty() ? settings.t0 : series.t.back()) << " ("
         << cont::to_string(integrator.method) << ", " << series.statistics.steps
         << " internal steps); written to " << out->target().string() << '\n';
      invocation.out << os.str();
    } else {
      analyses::write_time_series_csv(series, invocation.out);
    }

    if (series.complete()) return kExitOk;
    // Exit 3, keeping what was computed: the series stops where the integrator did.
    print_error(invocation.err, series.failure + " (the time series up to there is kept)");
    return kExitNumericalError;
  }

 private:
  int run_four_dof(const Invocation& invocation) const;

  static cont::IntegrationMethod parse_method(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (text.empty() || text == "bdf") return cont::IntegrationMethod::BDF;
    if (text == "adams") return cont::IntegrationMethod::Adams;
    throw cont::InputError("--method", text, "expected bdf or adams");
  }

  cont::Vec initial_state(const analyses::ModelInstance& instance, const cont::VectorField& field,
                          const cont::Vec& p) const {
    const int n = field.dim();
    if (x0_.empty()) {
      try {
        return instance.start_state(field, p);
      } catch (const cont::InputError& e) {
        throw cont::InputError(
            "--x0", "", "not given, and the model has no start state: " + std::string(e.what()));
      }
    }
    std::vector<double> values;
    std::stringstream in(x0_);
    for (std::string token; std::getline(in, token, ',');)
      values.push_back(analyses::parse_number(token, "--x0"));
    if (static_cast<int>(values.size()) != n) {
      std::string names;
      for (const auto& name : field.state_names()) names += (names.empty() ? "" : ", ") + name;
      throw cont::InputError("--x0", x0_,
                             "has " + std::to_string(values.size()) + " values; model " +
                                 field.name() + " has " + std::to_string(n) + " states (" + names +
                                 ")");
    }
    return Eigen::Map<const cont::Vec>(values.data(), n);
  }

  static nlohmann::json parameter_json(const cont::Parameters& parameters, const cont::Vec& p) {
    nlohmann::json out = nlohmann::json::object();
    for (int i = 0; i < parameters.size(); ++i) out[parameters[i].name] = p[i];
    return out;
  }

  static nlohmann::json vector_json(const cont::Vec& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  }

  static nlohmann::json results_json(const analyses::TimeSeries& series) {
    const auto& st = series.statistics;
    nlohmann::json results{
        {"samples", series.size()},
        {"complete", series.complete()},
        {"t_reached", series.t.empty() ? nlohmann::json() : nlohmann::json(series.t.back())},
        {"internal_steps", st.steps},
        {"rhs_evaluations", st.rhs_evaluations},
        {"jacobian_evaluations", st.jacobian_evaluations},
        {"error_test_failures", st.error_test_failures},
        {"last_step", st.last_step},
        {"last_order", st.last_order}};
    if (!series.complete()) results["failure"] = series.failure;
    return results;
  }

  /// State names, and which are periodic coordinates (reported unwrapped).
  static nlohmann::json state_json(const cont::VectorField& field) {
    nlohmann::json periodic = nlohmann::json::array();
    const auto names = field.state_names();
    for (const auto& c : field.periodic_coordinates())
      periodic.push_back({{"name", names.at(static_cast<std::size_t>(c.index))},
                          {"period", c.period},
                          {"wrapped", false}});
    return {{"names", names}, {"periodic_coordinates", periodic}};
  }

  LoadingFlags loading_;
  std::string model_, ship_, size_, x0_, t0_, t_end_, dt_, method_, rtol_, atol_, max_steps_;
  std::string ship_model_, fn_, heading_deg_, lambda_over_l_, steepness_, xi0_, phi_max_deg_,
      broaching_deg_, roll_damping_;
  FourDofModelFlags model_flags_;
  SeaFlags sea_;
  bool no_diffraction_ = false, fixed_yaw_ = false, fixed_rudder_ = false;
  std::string integral_gain_;
  std::vector<std::string> sets_;
  OutputOptions output_;
};

int SimulateCommand::run_four_dof(const Invocation& invocation) const {
  using ship::FourDof;
  analyses::Stopwatch clock;
  std::string kind = ship_model_;
  for (char& c : kind) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (kind != "4dof" && kind != "6dof")
    throw cont::InputError("--model", ship_model_, "expected 4dof or 6dof");
  const bool six_dof = kind == "6dof";
  if (no_diffraction_ && !six_dof)
    throw cont::InputError("--no-diffraction", "", "only with --model 6dof");
  for (const auto& [flag, value] : {std::pair<const char*, const std::string*>{"--ship", &ship_},
                                    {"--size", &size_},
                                    {"--t0", &t0_},
                                    {"--method", &method_}})
    if (!value->empty())
      throw cont::InputError(flag, *value,
                             "not with --model 4dof (the ship is the positional "
                             "argument, the run starts at t = 0 with BDF)");
  if (!sets_.empty())
    throw cont::InputError("--set", sets_.front(),
                           "not with --model 4dof: use --fn, --heading-deg, --lambda-over-l and "
                           "--steepness");
  // In an irregular sea the regular wave is optional (steepness 0) and lambda/L only sets the
  // wave-fixed frame (default: the peak wavelength).
  const bool irregular = sea_.given();
  sea_.check_unused();  // a sea flag without --spectrum is an error
  for (const auto& [flag, value] : {std::pair<const char*, const std::string*>{"--fn", &fn_},
                                    {"--heading-deg", &heading_deg_},
                                    {"--lambda-over-l", &lambda_over_l_},
                                    {"--steepness", &steepness_}})
    if (value->empty() && !(irregular && (value == &lambda_over_l_ || value == &steepness_)))
      throw cont::InputError(flag, "", "is required with --model 4dof");

  const double fn = positive_number(fn_, "--fn");
  if (!(fn < 1.0))
    throw cont::InputError("--fn", fn_, "must be < 1 (a displacement ship's manoeuvring model)");
  const double heading_deg = analyses::parse_number(heading_deg_, "--heading-deg");
  if (!(std::abs(heading_deg) <= 180.0))
    throw cont::InputError("--heading-deg", heading_deg_, "must be in [-180, 180]");
  const ship::Ship ship = ship::load_ship(model_, loading_.loading());
  const double lambda_over_l = lambda_over_l_.empty() ? sea_.peak_wavelength() / ship.length()
                                                      : lambda_over_l_flag(lambda_over_l_);
  const double steepness = steepness_.empty() ? 0.0 : steepness_flag(steepness_, true);

  analyses::FourDofRunSettings settings;
  if (!t_end_.empty()) settings.t_end = positive_number(t_end_, "--t-end");
  if (!dt_.empty()) settings.dt = positive_number(dt_, "--dt");
  analyses::output_grid(0.0, settings.t_end, settings.dt);  // checks the count
  constexpr double deg = ship::kPi / 180.0;
  if (!phi_max_deg_.empty()) {
    const double a = positive_number(phi_max_deg_, "--phi-max-deg");
    if (!(a <= 180.0)) throw cont::InputError("--phi-max-deg", phi_max_deg_, "must be <= 180");
    settings.capsize_roll = a * deg;
  }
  if (!broaching_deg_.empty()) {
    const double a = positive_number(broaching_deg_, "--broaching-deg");
    if (!(a < 180.0)) throw cont::InputError("--broaching-deg", broaching_deg_, "must be < 180");
    settings.broaching_heading = a * deg;
  }
  cont::IntegratorSettings& integrator = settings.integrator;
  if (!rtol_.empty()) {
    integrator.rtol = positive_number(rtol_, "--rtol");
    if (integrator.rtol >= 1.0) throw cont::InputError("--rtol", rtol_, "must be < 1");
  }
  if (!atol_.empty()) integrator.atol = positive_number(atol_, "--atol");
  if (!max_steps_.empty())
    integrator.step_budget = analyses::parse_integer(max_steps_, "--max-steps", 1, 2'000'000'000);
  std::optional<double> xi0;
  if (!xi0_.empty()) {
    xi0 = analyses::parse_number(xi0_, "--xi0");
    if (!std::isfinite(*xi0)) throw cont::InputError("--xi0", xi0_, "must be finite");
  }
  if (xi0 && !x0_.empty())
    throw cont::InputError("--xi0", xi0_, "not with --x0 (which gives the whole state)");

  // Prepare the output directory before computing, so that a bad --out fails fast.
  std::unique_ptr<analyses::OutputDirectory> out;
  if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

  try {
    ship::propeller_rate_for_froude_number(ship, fn);
  } catch (const cont::InputError& e) {
    throw cont::InputError("--fn", fn_, e.reason());
  }
  ship::FourDofOptions options;
  options.lambda_over_l = lambda_over_l;
  if (!roll_damping_.empty()) {
    // Extinction coefficients a [-], b [1/rad] of a roll-decay test (forces/roll_damping.hpp)
    // at the ship's natural roll period.
    std::vector<double> ab;
    std::stringstream in(roll_damping_);
    for (std::string token; std::getline(in, token, ',');)
      ab.push_back(analyses::parse_number(token, "--roll-damping"));
    if (ab.empty() || ab.size() > 2 || !(ab[0] >= 0.0) || (ab.size() == 2 && !(ab[1] >= 0.0)) ||
        !(ab[0] > 0.0 || (ab.size() == 2 && ab[1] > 0.0)))
      throw cont::InputError("--roll-damping", roll_damping_,
                             "expected A or A,B: extinction coefficients a >= 0, b >= 0 [1/rad], "
                             "not both 0");
    const double period = ship.dynamics().roll_period;
    if (!(period > 0.0))
      throw cont::InputError("--roll-damping", roll_damping_,
                             "the ship has no natural roll period to convert it at");
    options.roll_damping = ship::RollDamping::from_extinction(ab[0], ab.size() == 2 ? ab[1] : 0.0,
                                                              2.0 * ship::kPi / period);
  }
  model_flags_.apply(steepness, options);
  if (six_dof && options.restoring != ship::Restoring::CalmWater)
    throw cont::InputError("--restoring", model_flags_.restoring,
                           "not with --model 6dof (its restoring is integrated over the "
                           "instantaneous wetted hull)");
  options.rudder_limit = ship::RudderLimit::Clamp;
  if (!integral_gain_.empty()) {
    options.integral_gain = analyses::parse_number(integral_gain_, "--integral-gain");
    if (!(options.integral_gain >= 0.0 && options.integral_gain < 10.0))
      throw cont::InputError("--integral-gain", integral_gain_, "must be in [0, 10) (K_I [1/s])");
  }
  options.yaw_fixed = fixed_yaw_;
  options.rudder_held = fixed_rudder_;
  if (fixed_yaw_ && fixed_rudder_)
    throw cont::InputError("--fixed-rudder", "", "give either --fixed-yaw or --fixed-rudder");
  if (irregular) {
    if (options.restoring != ship::Restoring::CalmWater)
      throw cont::InputError("--restoring", model_flags_.restoring,
                             "not in an irregular sea (GZ on the wave is tabulated for the "
                             "regular wave)");
    if (options.wave_particle_lift)
      throw cont::InputError("--wave-lift", "", "not in an irregular sea (regular wave only)");
    options.sea = sea_.realisation(sea_.wave_options().seed);
  }
  // The 4-DOF model, or the 6-DOF model and the 4-DOF model inside it.
  std::unique_ptr<FourDof> four;
  std::unique_ptr<ship::SixDof> six;
  try {
    if (six_dof) {
      ship::SixDofOptions six_options;
      six_options.manoeuvring = options;
      six_options.diffraction = !no_diffraction_;
      six = std::make_unique<ship::SixDof>(ship, six_options);
    } else {
      four = std::make_unique<FourDof>(ship, options);
    }
  } catch (const cont::InputError& e) {
    if (e.key() != "roll_damping") throw;
    throw cont::InputError(e.source(), e.key(), e.reason() + ", or pass --roll-damping A[,B]");
  }
  const FourDof& model = six ? six->manoeuvring() : *four;
  const cont::VectorField& field = six ? static_cast<const cont::VectorField&>(*six) : *four;
  cont::Vec p = model.parameters().defaults();
  p[FourDof::kFn] = fn;
  p[FourDof::kCourse] = heading_deg * deg;
  p[FourDof::kSteepness] = steepness;

  cont::Vec x0 = cont::Vec::Zero(field.dim());
  if (!x0_.empty()) {
    std::vector<double> values;
    std::stringstream in(x0_);
    for (std::string token; std::getline(in, token, ',');)
      values.push_back(analyses::parse_number(token, "--x0"));
    if (static_cast<int>(values.size()) != field.dim()) {
      std::string names;
      for (const std::string& n : field.state_names()) names += (names.empty() ? "" : ", ") + n;
      throw cont::InputError("--x0", x0_,
                             "has " + std::to_string(values.size()) + " values; the " + kind +
                                 " state has " + std::to_string(field.dim()) + " (" + names + ")");
    }
    x0 = Eigen::Map<const cont::Vec>(values.data(), field.dim());
    if (!(x0[FourDof::kSurge] > 0.0))
      throw cont::InputError("--x0", x0_, "the surge speed u must be > 0 (ahead motion)");
    if (!(std::abs(x0[FourDof::kRoll]) < settings.capsize_roll))
      throw cont::InputError("--x0", x0_, "the roll angle starts beyond the capsize angle");
    // The restraint holds the heading: a yaw rate would be a steady turn the heading does not
    // follow (four_dof.hpp).
    if (fixed_yaw_ && x0[FourDof::kYawRate] != 0.0)
      throw cont::InputError("--x0", x0_, "with --fixed-yaw the yaw rate r must be 0");
  } else {
    x0[FourDof::kPosition] = xi0.value_or(0.5);
    x0[FourDof::kSurge] = fn * std::sqrt(ship::kGravity * ship.length());
    x0[FourDof::kHeading] = p[FourDof::kCourse];
    if (six) x0 = six->state_from(x0);  // heave and trim at their calm-water values
  }
  const double setup_s = clock.seconds();
  const analyses::FourDofRun run = analyses::simulate_four_dof(field, model, p, x0, settings);
  const double integration_s = clock.seconds() - setup_s;
  const analyses::TimeSeries& series = run.series;

  double max_roll = 0.0, max_deviation = 0.0;
  for (const cont::Vec& x : series.x) {
    max_roll = std::max(max_roll, std::abs(x[FourDof::kRoll]));
    max_deviation = std::max(max_deviation, std::abs(x[FourDof::kHeading] - p[FourDof::kCourse]));
  }
  nlohmann::json inputs{{"ship", ship.name()},
                        {"kg", ship.loading().kg},
                        {"model", field.name()},
                        {"fn", fn},
                        {"heading_deg", heading_deg},
                        {"lambda_over_l", lambda_over_l},
                        {"steepness", steepness},
                        {"x0", vector_json(x0)},
                        {"t_end", settings.t_end},
                        {"dt", settings.dt},
                        {"phi_max_deg", settings.capsize_roll / deg},
                        {"broaching_deg", settings.broaching_heading / deg}};
  inputs["forces"] = model_flags_.describe();
  if (six_dof) inputs["forces"]["diffraction"] = !no_diffraction_;
  inputs["autopilot_integral_gain"] = options.integral_gain;
  inputs["yaw_fixed"] = options.yaw_fixed;
  inputs["rudder_held"] = options.rudder_held;
  if (irregular) inputs["irregular_sea"] = sea_.describe();
  const nlohmann::json settings_json{{"integrator", "SUNDIALS CVODES"},
                                     {"method", cont::to_string(integrator.method)},
                                     {"rtol", integrator.rtol},
                                     {"atol", integrator.atol},
                                     {"step_budget", integrator.step_budget},
                                     {"rudder", "exact clamp, restarted at each switch"}};
  const auto optional_json = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json();
  };
  nlohmann::json results{{"outcome", analyses::to_string(run.outcome)},
                         {"capsize_time", optional_json(run.capsize_time)},
                         {"broaching_time", optional_json(run.broaching_time)},
                         {"rudder_switches", run.rudder_switches},
                         {"celerity", model.celerity()},
                         {"last_quarter_advance", run.last_quarter_advance},
                         {"last_quarter_span", run.last_quarter_span},
                         {"max_abs_roll_deg", max_roll / deg},
                         {"max_heading_deviation_deg", max_deviation / deg},
                         {"final_state", vector_json(series.x.back())},
                         {"state_names", series.state_names},
                         {"samples", series.size()},
                         {"complete", series.complete()},
                         {"t_reached", series.t.back()},
                         {"internal_steps", series.statistics.steps}};
  if (!series.complete()) results["failure"] = series.failure;

  if (out) {
    nlohmann::json meta = analyses::run_metadata("simulate", invocation.arguments);
    meta["inputs"] = inputs;
    meta["settings"] = settings_json;
    meta["results"] = results;
    analyses::write_time_series_csv(series, out->file("timeseries.csv"));
    meta["outputs"] = {"timeseries.csv", "metadata.json"};
    meta["timings_s"] = {
        {"setup", setup_s}, {"integration", integration_s}, {"total", clock.seconds()}};
    analyses::write_json(out->file("metadata.json"), meta);
    analyses::PlotRunner plots(invocation.err);
    if (plots.run("plot_four_dof.py", {"--csv", out->file("timeseries.csv").string(), "--meta",
                                       out->file("metadata.json").string(), "--png",
                                       out->file("timeseries.png").string()})) {
      meta["outputs"].push_back("timeseries.png");
      analyses::write_json(out->file("metadata.json"), meta);
    }
    out->commit();
  }
  if (output_.json) {
    nlohmann::json result = inputs;
    result["settings"] = settings_json;
    result["results"] = results;
    print_json(invocation.out, result);
  } else {
    std::ostringstream os;
    os << ship.name() << " " << kind << ", Fn " << number_text(fn) << ", chi_c "
       << number_text(heading_deg) << " deg, lambda/L "
       << number_text(std::round(lambda_over_l * 1e4) / 1e4) << ", H/lambda "
       << number_text(steepness);
    if (options.yaw_fixed) os << ", yaw fixed";
    if (options.rudder_held) os << ", rudder fixed";
    if (irregular) {
      const ship::WaveSpectrum spectrum = sea_.spectrum_model();
      os << ", " << spectrum.name() << " H_s "
         << number_text(std::round(spectrum.significant_height() * 100) / 100) << " m T_p "
         << number_text(std::round(spectrum.peak_period() * 100) / 100) << " s ("
         << sea_.wave_options().components << " components, seed " << sea_.wave_options().seed
         << ")";
    }
    os << ": " << analyses::to_string(run.outcome);
    if (run.capsize_time) os << " at t = " << number_text(*run.capsize_time) << " s";
    if (!run.capsize_time && run.broaching_time)
      os << " from t = " << number_text(*run.broaching_time) << " s";
    os << " (max |phi| " << number_text(std::round(max_roll / deg * 10) / 10)
       << " deg, max |chi - chi_c| " << number_text(std::round(max_deviation / deg * 10) / 10)
       << " deg, t reached " << number_text(series.t.back()) << " s)";
    if (out) os << "; written to " << out->target().string();
    os << '\n';
    invocation.out << os.str();
  }
  if (series.complete()) return kExitOk;
  print_error(invocation.err, series.failure + " (the time series up to there is kept)");
  return kExitNumericalError;
}

}  // namespace

std::unique_ptr<Command> make_simulate_command() {
  return std::make_unique<SimulateCommand>();
}

}  // namespace capsize_cli
