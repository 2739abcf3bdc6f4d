// capsize sweep SHIP --model 4dof|6dof --fn F --heights A:B:STEP
//                 (--period-law A,B,H0 | --lambda-over-l R) [--heading-deg CHI]
//                 [--transient S] [--window S] [--dt S] [--roll0-deg A] [--tolerance-deg A]
//                 [--phi-max-deg A] [--threads N] [--checkpoint FILE] [--restoring calm|wave]
//                 [--wave-lift] [--integral-gain K] [--fixed-yaw | --fixed-rudder]
//                 [--json] [--out DIR]
// The brute-force bifurcation diagram over the wave height (analyses/bifurcation/
// height_sweep.hpp; seed 000, Kreuzer & Wendt 2000, sec. 6): at each H the model is built at
// lambda(H) (deep water, T = A + B (H - H0) s with --period-law, else the fixed lambda/L),
// simulated from a small heel through the transient, and the roll at each wave passage over the
// window classified as capsize, k-periodic, irregular or slow-encounter. --out DIR:
// sweep.csv (one row per wave passage: H, T, lambda/L, sample, t, roll, pitch, heave,
// outcome), cases.csv (one row per height), metadata.json and sweep.png (roll at the passages
// against H, capsizes marked). An integrator failure keeps what was computed and exits 3.
// --fixed-yaw restrains the yaw (seed 000 sec. 6b, fig. 15: ship C in quartering seas "with
// yaw fixed"; FourDofOptions::yaw_fixed): the heading is held at chi_c and the rudder at 0.
// --fixed-rudder holds the rudder at 0 with the yaw free (sec. 6a, following seas: "fixed rudder
// while the ship was free to yaw"; FourDofOptions::rudder_held): no autopilot.
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>

#include "analyses/bifurcation/height_sweep.hpp"
#include "analyses/io/checkpoint.hpp"
#include "analyses/io/csv.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/propulsion/calm_water_speed.hpp"

namespace capsize_cli {

namespace {

using analyses::Checkpoint;
using ship::kDeg;

// A height's case as a checkpoint record and back, exactly (NaN as null).
nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? Checkpoint::number(*v) : nlohmann::json();
}

nlohmann::json case_to_json(const analyses::HeightCase& c) {
  nlohmann::json t = nlohmann::json::array(), roll = t, pitch = t, heave = t;
  for (const analyses::PassageSample& s : c.samples) {
    t.push_back(Checkpoint::number(s.t));
    roll.push_back(Checkpoint::number(s.roll));
    pitch.push_back(Checkpoint::number(s.pitch));
    heave.push_back(Checkpoint::number(s.heave));
  }
  return {{"height", Checkpoint::number(c.height)},
          {"period", Checkpoint::number(c.period)},
          {"lambda_over_l", Checkpoint::number(c.lambda_over_l)},
          {"steepness", Checkpoint::number(c.steepness)},
          {"t", t},
          {"roll", roll},
          {"pitch", pitch},
          {"heave", heave},
          {"outcome", c.outcome},
          {"periodicity", c.periodicity},
          {"distinct_rolls", c.distinct_rolls},
          {"tolerance", Checkpoint::number(c.tolerance)},
          {"max_roll", Checkpoint::number(c.max_roll)},
          {"capsize_time", optional_number(c.capsize_time)},
          {"broaching_time", optional_number(c.broaching_time)},
          {"failure", c.failure}};
}

// Every field is read by type (a wrong one is an InputError naming the line and the key).
analyses::HeightCase case_from_json(const analyses::CheckpointValue& j) {
  analyses::HeightCase c;
  c.height = j["height"].number();
  c.period = j["period"].number();
  c.lambda_over_l = j["lambda_over_l"].number();
  c.steepness = j["steepness"].number();
  const std::vector<double> t = j["t"].numbers(), roll = j["roll"].numbers(),
                            pitch = j["pitch"].numbers(), heave = j["heave"].numbers();
  for (const char* key : {"roll", "pitch", "heave"})
    if (j[key].size() != t.size())
      j[key].reject("has " + std::to_string(j[key].size()) + " samples, t has " +
                    std::to_string(t.size()));
  for (std::size_t k = 0; k < t.size(); ++k)
    c.samples.push_back({t[k], roll[k], pitch[k], heave[k]});
  c.outcome = j["outcome"].text();
  c.periodicity = j["periodicity"].integer();
  c.distinct_rolls = j["distinct_rolls"].integer();
  c.tolerance = j["tolerance"].number();
  c.max_roll = j["max_roll"].number();
  c.capsize_time = j["capsize_time"].optional_number();
  c.broaching_time = j["broaching_time"].optional_number();
  c.failure = j["failure"].text();
  return c;
}

class SweepCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Ship (built-in name or file)")->required();
    loading_.add_to(app);
    app.add_option("--model", model_, "4dof or 6dof")->required();
    app.add_option("--fn", fn_, "Nominal Froude number of the propeller rate")->required();
    app.add_option("--heights", heights_, "Wave heights H [m]: a value or first:last:step")
        ->required();
    app.add_option("--period-law", period_law_,
                   "A,B,H0: wave period T = A + B (H - H0) s, deep-water wavelength");
    app.add_option("--lambda-over-l", lambda_over_l_,
                   "Fixed wavelength over L_bp instead, in [0.2, 10]");
    app.add_option("--heading-deg", heading_deg_, "Autopilot course chi_c [deg] (default 0)");
    app.add_option("--transient", transient_, "Time not sampled [s] (default 1500)");
    app.add_option("--window", window_, "Sampling window after it [s] (default 1000)");
    app.add_option("--dt", dt_, "Output step [s] (default 0.1)");
    app.add_option("--roll0-deg", roll0_deg_, "Initial heel [deg] (default 1)");
    app.add_option("--tolerance-deg", tolerance_deg_,
                   "Clustering tolerance of the roll samples [deg] (default 0.2)");
    app.add_option("--phi-max-deg", phi_max_deg_, "Capsize angle [deg] (default 90)");
    app.add_option("--threads", threads_, "Worker threads, 0 to 1024 (0: all cores; default 1)");
    app.add_option("--checkpoint", checkpoint_,
                   "Record each finished height in FILE; a rerun resumes from it");
    model_flags_.add_to(app);
    app.add_option("--integral-gain", integral_gain_,
                   "K_I [1/s] of a PID autopilot (default 0: the ship's PD autopilot)");
    app.add_flag("--fixed-yaw", fixed_yaw_,
                 "Yaw restrained: heading held at chi_c, rudder at 0 (seed 000's \"yaw fixed\")");
    app.add_flag("--fixed-rudder", fixed_rudder_,
                 "Rudder held at 0, yaw free, no autopilot (seed 000's following-sea runs)");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    analyses::HeightSweepSettings settings;
    if (model_ == "4dof")
      settings.model = analyses::HeightSweepModel::FourDof;
    else if (model_ != "6dof")
      throw cont::InputError("--model", model_, "expected 4dof or 6dof");
    settings.fn = positive_number(fn_, "--fn");
    if (!(settings.fn < 1.0)) throw cont::InputError("--fn", fn_, "must be < 1");
    const analyses::ValueRange heights = analyses::parse_value_range(heights_, "--heights", 10000);
    for (double h : heights.values)
      if (!(h > 0.0)) throw cont::InputError("--heights", heights_, "wave heights must be > 0");
    analyses::HeightWaveLaw law;
    if (period_law_.empty() == lambda_over_l_.empty())
      throw cont::InputError("--period-law", period_law_,
                             "give exactly one of --period-law A,B,H0 and --lambda-over-l");
    if (!period_law_.empty()) {
      std::vector<double> abh;
      std::stringstream in(period_law_);
      for (std::string token; std::getline(in, token, ',');)
        abh.push_back(analyses::parse_number(token, "--period-law"));
      if (abh.size() != 3)
        throw cont::InputError("--period-law", period_law_,
                               "expected A,B,H0 (T = A + B (H - H0) s)");
      law.period_offset = abh[0];
      law.period_slope = abh[1];
      law.reference_height = abh[2];
      for (double h : heights.values)
        if (!(law.period(h) > 0.0))
          throw cont::InputError("--period-law", period_law_,
                                 "gives the period T = " + number_text(law.period(h)) +
                                     " s <= 0 at the height H = " + number_text(h) +
                                     " m of --heights");
    } else {
      law.period_law = false;
      law.lambda_over_l = lambda_over_l_flag(lambda_over_l_);
    }
    const double heading_deg =
        heading_deg_.empty() ? 0.0 : analyses::parse_number(heading_deg_, "--heading-deg");
    if (!(std::abs(heading_deg) < 90.0))
      throw cont::InputError("--heading-deg", heading_deg_, "must lie within (-90, 90)");
    settings.course = heading_deg * kDeg;
    if (!transient_.empty()) {
      settings.transient = analyses::parse_number(transient_, "--transient");
      if (!(settings.transient >= 0.0))
        throw cont::InputError("--transient", transient_, "must be >= 0");
    }
    if (!window_.empty()) settings.window = positive_number(window_, "--window");
    settings.run.dt = dt_.empty() ? 0.1 : positive_number(dt_, "--dt");
    analyses::output_grid(0.0, settings.transient + settings.window, settings.run.dt);
    if (!roll0_deg_.empty()) {
      const double a = analyses::parse_number(roll0_deg_, "--roll0-deg");
      if (!(std::abs(a) < 45.0))
        throw cont::InputError("--roll0-deg", roll0_deg_, "must lie within (-45, 45)");
      settings.roll_perturbation = a * kDeg;
    }
    if (!tolerance_deg_.empty())
      settings.tolerance = positive_number(tolerance_deg_, "--tolerance-deg") * kDeg;
    if (!phi_max_deg_.empty()) {
      const double a = positive_number(phi_max_deg_, "--phi-max-deg");
      if (!(a <= 180.0)) throw cont::InputError("--phi-max-deg", phi_max_deg_, "must be <= 180");
      settings.run.capsize_roll = a * kDeg;
    }
    settings.threads = threads_flag(threads_, 1);
    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    try {
      ship::propeller_rate_for_froude_number(ship, settings.fn);
    } catch (const cont::InputError& e) {
      throw cont::InputError("--fn", fn_, e.reason());
    }
    // GZ on the wave (4dof --restoring wave) is tabulated per height by the analysis.
    model_flags_.apply(heights.back() / law.wavelength(heights.back(), ship.length()),
                       settings.options);
    if (settings.model == analyses::HeightSweepModel::SixDof &&
        settings.options.restoring != ship::Restoring::CalmWater)
      throw cont::InputError("--restoring", model_flags_.restoring,
                             "not with --model 6dof (its restoring is integrated over the "
                             "instantaneous wetted hull)");
    if (!integral_gain_.empty()) {
      settings.options.integral_gain = analyses::parse_number(integral_gain_, "--integral-gain");
      if (!(settings.options.integral_gain >= 0.0 && settings.options.integral_gain < 10.0))
        throw cont::InputError("--integral-gain", integral_gain_, "must be in [0, 10) (K_I [1/s])");
    }
    settings.options.yaw_fixed = fixed_yaw_;
    settings.options.rudder_held = fixed_rudder_;
    if (fixed_yaw_ && fixed_rudder_)
      throw cont::InputError("--fixed-rudder", "", "give either --fixed-yaw or --fixed-rudder");
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    const nlohmann::json inputs{
        {"autopilot_integral_gain", settings.options.integral_gain},
        {"yaw_fixed", settings.options.yaw_fixed},
        {"rudder_held", settings.options.rudder_held},
        {"ship", ship.name()},
        {"kg", ship.loading().kg},
        {"model", model_},
        {"forces", model_flags_.describe()},
        {"fn", settings.fn},
        {"heading_deg", heading_deg},
        {"heights", heights.values},
        {"wave_law", law.period_law ? nlohmann::json{{"period_law",
                                                      {law.period_offset, law.period_slope,
                                                       law.reference_height}},
                                                     {"wavelength", "deep water g T^2/(2 pi)"}}
                                    : nlohmann::json{{"lambda_over_l", law.lambda_over_l}}},
        {"transient", settings.transient},
        {"window", settings.window},
        {"dt", settings.run.dt},
        {"roll0_deg", settings.roll_perturbation / kDeg},
        {"tolerance_deg", settings.tolerance / kDeg},
        {"relative_tolerance", settings.relative_tolerance},
        {"max_period", settings.max_period},
        {"min_passages", settings.min_passages},
        {"capsize_roll_deg", settings.run.capsize_roll / kDeg}};
    // --checkpoint: the heights finished by an earlier run of the same inputs are not rerun.
    std::unique_ptr<analyses::Checkpoint> checkpoint;
    std::map<std::size_t, analyses::HeightCase> completed;
    if (!checkpoint_.empty()) {
      checkpoint = std::make_unique<analyses::Checkpoint>(
          checkpoint_, nlohmann::json{{"command", "sweep"}, {"inputs", inputs}},
          [&](std::size_t i, const analyses::CheckpointValue& record) {
            if (i >= heights.size())
              record.reject("task " + std::to_string(i) + " is beyond the " +
                            std::to_string(heights.size()) + " heights of the grid");
            completed[i] = case_from_json(record);
          });
      checkpoint->report(invocation.err, completed.size(), heights.size(), "cases");
    }
    const auto finished = [&](std::size_t i, const analyses::HeightCase& c) {
      if (checkpoint) checkpoint->record(i, case_to_json(c));
    };
    const analyses::HeightSweep sweep =
        analyses::height_sweep(ship, heights.values, law, settings, completed, finished);
    const double compute_s = clock.seconds();
    bool failed = false;
    nlohmann::json cases = nlohmann::json::array();
    for (const analyses::HeightCase& c : sweep.cases) {
      failed = failed || !c.failure.empty();
      cases.push_back(
          {{"height", c.height},
           {"period", law.period_law ? nlohmann::json(c.period) : nlohmann::json()},
           {"lambda_over_l", c.lambda_over_l},
           {"steepness", c.steepness},
           {"outcome", c.outcome},
           {"periodicity", c.periodicity},
           {"distinct_rolls", c.distinct_rolls},
           {"passages", c.samples.size()},
           {"tolerance_deg", c.tolerance / kDeg},
           {"max_roll_deg", c.max_roll / kDeg},
           {"capsize_time", c.capsize_time ? nlohmann::json(*c.capsize_time) : nlohmann::json()},
           {"broaching_time",
            c.broaching_time ? nlohmann::json(*c.broaching_time) : nlohmann::json()},
           {"failure", c.failure}});
    }
    const auto optional_json = [](const std::optional<double>& v) {
      return v ? nlohmann::json(*v) : nlohmann::json();
    };
    const nlohmann::json results{{"cases", cases},
                                 {"capsize_height", optional_json(sweep.capsize_height)},
                                 {"survived_height", optional_json(sweep.survived_height)},
                                 {"seconds", compute_s}};
    if (out) {
      {
        analyses::CsvWriter csv(out->file("sweep.csv"),
                                {"height", "period", "lambda_over_l", "sample", "t", "roll",
                                 "pitch", "heave", "outcome"});
        for (const analyses::HeightCase& c : sweep.cases)
          for (std::size_t k = 0; k < c.samples.size(); ++k) {
            const analyses::PassageSample& s = c.samples[k];
            csv << c.height << c.period << c.lambda_over_l << static_cast<int>(k) << s.t << s.roll
                << s.pitch << s.heave << c.outcome;
            csv.end_row();
          }
        csv.close();
      }
      {
        analyses::CsvWriter csv(
            out->file("cases.csv"),
            {"height", "period", "lambda_over_l", "steepness", "outcome", "periodicity",
             "distinct_rolls", "passages", "max_roll", "capsize_time", "broaching_time"});
        for (const analyses::HeightCase& c : sweep.cases) {
          csv << c.height << c.period << c.lambda_over_l << c.steepness << c.outcome
              << c.periodicity << c.distinct_rolls << static_cast<int>(c.samples.size())
              << c.max_roll << c.capsize_time.value_or(NAN) << c.broaching_time.value_or(NAN);
          csv.end_row();
        }
        csv.close();
      }
      nlohmann::json meta = analyses::run_metadata("sweep", invocation.arguments);
      meta["inputs"] = inputs;
      meta["results"] = results;
      if (checkpoint) {
        meta["checkpoint"] = checkpoint_;
        meta["resumed"] = completed.size();
      }
      nlohmann::json files = {"sweep.csv", "cases.csv", "metadata.json"};
      analyses::write_json(out->file("metadata.json"), meta);
      analyses::PlotRunner plots(invocation.err);
      if (plots.run("plot_sweep.py",
                    {"--dir", out->staging().string(), "--png", out->file("sweep.png").string()}))
        files.push_back("sweep.png");
      meta["outputs"] = files;
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (output_.json) {
      print_json(invocation.out, nlohmann::json{{"inputs", inputs}, {"results", results}});
    } else {
      std::ostringstream os;
      os << ship.name() << " " << model_ << ", Fn " << number_text(settings.fn) << ", chi_c "
         << number_text(heading_deg) << " deg" << (fixed_yaw_ ? ", yaw fixed" : "")
         << (fixed_rudder_ ? ", rudder fixed" : "") << ": " << sweep.cases.size()
         << " wave heights (" << std::setprecision(3) << compute_s << " s)\n";
      for (const analyses::HeightCase& c : sweep.cases) {
        os << "  H " << std::setw(6) << number_text(c.height) << " m";
        os << std::setprecision(4);
        if (law.period_law) os << "  T " << std::setw(5) << c.period << " s";
        os << "  lambda/L " << std::setprecision(3) << c.lambda_over_l << "  " << c.outcome;
        if (c.capsize_time) os << " at t = " << std::setprecision(4) << *c.capsize_time << " s";
        os << " (" << c.samples.size() << " passages, " << c.distinct_rolls
           << " distinct rolls, max |phi| " << std::setprecision(3) << c.max_roll / kDeg << " deg)";
        if (c.broaching_time) os << ", broaching at t = " << *c.broaching_time << " s";
        if (!c.failure.empty()) os << ", failed: " << c.failure;
        os << '\n';
      }
      if (sweep.capsize_height) {
        os << "  first capsize at H = " << number_text(*sweep.capsize_height) << " m";
        if (sweep.survived_height)
          os << " (survives " << number_text(*sweep.survived_height) << " m)";
        os << '\n';
      } else {
        os << "  no capsize on the grid\n";
      }
      if (out) os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    return failed ? kExitNumericalError : kExitOk;
  }

 private:
  LoadingFlags loading_;
  std::string ship_, model_, fn_, heights_, period_law_, lambda_over_l_, heading_deg_, transient_,
      window_, dt_, roll0_deg_, tolerance_deg_, phi_max_deg_, threads_, checkpoint_;
  FourDofModelFlags model_flags_;
  std::string integral_gain_;
  bool fixed_yaw_ = false, fixed_rudder_ = false;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_sweep_command() {
  return std::make_unique<SweepCommand>();
}

}  // namespace capsize_cli
