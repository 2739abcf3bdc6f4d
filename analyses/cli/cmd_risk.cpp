// capsize risk SHIP --model 4dof|6dof --fn F --heading-deg CHI
//              --spectrum jonswap|pierson-moskowitz|bretschneider --hs H [--tp T] [--t1 T]
//              [--gamma G] [--components N] --exposure T --runs N [--seed S0]
//              [--confidence C] [--lambda-over-l R] [--steepness S] [--phi-max-deg A]
//              [--broaching-deg A] [--roll-damping A[,B]] [--rtol R] [--atol A]
//              [--integral-gain K] [--fixed-yaw] [--threads N] [--checkpoint FILE] [--json]
//              [--out DIR]
// Capsize and broaching probability within the exposure time T in a long-crested irregular
// sea, by Monte Carlo over N realisations of the sea (seeds S0, S0 + 1, ...; default S0 = 1),
// with Wilson confidence intervals and the capsize rate (analyses/simulation/capsize_risk.hpp).
// --out DIR: runs.csv (one row per realisation), metadata.json (inputs, sea, estimates) and
// risk.png (the fraction of runs not yet capsized or broached against time). --checkpoint FILE
// records each finished realisation; a rerun with the same inputs resumes, and a rerun with
// more --runs adds realisations to the same study. Runs that fail (integrator) are left out of
// the estimates, reported, and make the exit code 3. --fixed-yaw restrains the yaw
// (FourDofOptions::yaw_fixed, seed 000 sec. 6b): heading held at chi_c, so no run broaches.
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

#include "analyses/io/checkpoint.hpp"
#include "analyses/io/csv.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "analyses/parallel/parallel_for.hpp"
#include "analyses/simulation/capsize_risk.hpp"
#include "analyses/version.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/propulsion/calm_water_speed.hpp"

namespace capsize_cli {

namespace {

using ship::kDeg;

class RiskCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Ship (built-in name or file)")->required();
    loading_.add_to(app);
    app.add_option("--model", model_, "4dof or 6dof")->required();
    app.add_option("--fn", fn_, "Nominal Froude number of the propeller rate")->required();
    app.add_option("--heading-deg", heading_deg_,
                   "Autopilot course from the wave direction [deg] (0: following sea)")
        ->required();
    sea_.add_to(app);
    app.add_option("--exposure", exposure_, "Exposure time T of each realisation [s]")->required();
    app.add_option("--runs", runs_, "Number of realisations N")->required();
    app.add_option("--seed0", seed0_, "Seed of the first realisation (default: --seed or 1)");
    app.add_option("--confidence", confidence_, "Confidence level of the intervals (0.95)");
    app.add_option(
        "--lambda-over-l", lambda_over_l_,
        "Wavelength of the wave-fixed frame over L, in [0.2, 10] (default: the peak wavelength)");
    app.add_option("--steepness", steepness_,
                   "A regular wave superposed, H/lambda in [0, 1/7) (default 0)");
    app.add_option("--phi-max-deg", phi_max_deg_, "Capsize roll angle [deg] (default 90)");
    app.add_option("--broaching-deg", broaching_deg_,
                   "Heading deviation of broaching with the rudder saturated [deg] (default 30)");
    app.add_option("--roll-damping", roll_damping_,
                   "Roll-decay extinction coefficients A[,B] (overrides the ship's)");
    app.add_option("--rtol", rtol_, "Relative tolerance of the integrator (default 1e-7)");
    app.add_option("--atol", atol_, "Absolute tolerance of the integrator (default 1e-8)");
    app.add_option("--integral-gain", integral_gain_,
                   "K_I [1/s] of a PID autopilot (default 0: the ship's PD autopilot)");
    app.add_flag("--fixed-yaw", fixed_yaw_,
                 "Yaw restrained: heading held at chi_c, rudder at 0 (no broaching)");
    app.add_option("--threads", threads_,
                   "Worker threads, 0 to 1024 (0, the default: one per hardware thread)");
    app.add_option("--checkpoint", checkpoint_,
                   "Record finished realisations in FILE and resume from it");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override;

 private:
  static nlohmann::json run_json(const analyses::RiskRun& r) {
    using analyses::Checkpoint;
    const auto optional = [](const std::optional<double>& v) {
      return v ? Checkpoint::number(*v) : nlohmann::json();
    };
    return {{"seed", r.seed},
            {"outcome", analyses::to_string(r.outcome)},
            {"capsize_time", optional(r.capsize_time)},
            {"broaching_time", optional(r.broaching_time)},
            {"max_roll", Checkpoint::number(r.max_roll)},
            {"max_heading_deviation", Checkpoint::number(r.max_heading_deviation)},
            {"t_reached", Checkpoint::number(r.t_reached)},
            {"failure", r.failure}};
  }

  // Every field is read by type (a wrong one is an InputError naming the line and the key).
  static analyses::RiskRun run_from_json(const analyses::CheckpointValue& j) {
    analyses::RiskRun r;
    r.seed = j["seed"].count();
    const std::string outcome = j["outcome"].text();
    std::string known;
    for (auto o : {analyses::FourDofOutcome::Periodic, analyses::FourDofOutcome::SurfRiding,
                   analyses::FourDofOutcome::Broaching, analyses::FourDofOutcome::Capsize,
                   analyses::FourDofOutcome::Undetermined}) {
      if (analyses::to_string(o) == outcome) r.outcome = o;
      known += (known.empty() ? "" : ", ") + analyses::to_string(o);
    }
    if (analyses::to_string(r.outcome) != outcome)
      j["outcome"].reject("must be one of " + known + ", not \"" + outcome + "\"");
    r.capsize_time = j["capsize_time"].optional_number();
    r.broaching_time = j["broaching_time"].optional_number();
    r.max_roll = j["max_roll"].number();
    r.max_heading_deviation = j["max_heading_deviation"].number();
    r.t_reached = j["t_reached"].number();
    r.failure = j["failure"].text();
    return r;
  }

  static nlohmann::json estimate_json(const analyses::ProportionEstimate& e) {
    return {{"events", e.events},
            {"runs", e.trials},
            {"probability", e.estimate},
            {"lower", e.lower},
            {"upper", e.upper}};
  }

  LoadingFlags loading_;
  std::string ship_, model_, fn_, heading_deg_, exposure_, runs_, seed0_, confidence_,
      lambda_over_l_, steepness_, phi_max_deg_, broaching_deg_, roll_damping_, rtol_, atol_,
      threads_, checkpoint_, integral_gain_;
  bool fixed_yaw_ = false;
  SeaFlags sea_;
  OutputOptions output_;
};

int RiskCommand::run(const Invocation& invocation) {
  analyses::Stopwatch clock;
  std::string kind = model_;
  for (char& c : kind) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (kind != "4dof" && kind != "6dof")
    throw cont::InputError("--model", model_, "expected 4dof or 6dof");
  const ship::WaveSpectrum spectrum = sea_.spectrum_model();
  const ship::IrregularWaveOptions wave = sea_.wave_options();

  analyses::RiskSettings settings;
  settings.six_dof = kind == "6dof";
  settings.fn = positive_number(fn_, "--fn");
  if (!(settings.fn < 1.0)) throw cont::InputError("--fn", fn_, "must be < 1");
  const double heading_deg = analyses::parse_number(heading_deg_, "--heading-deg");
  if (!(std::abs(heading_deg) <= 180.0))
    throw cont::InputError("--heading-deg", heading_deg_, "must be in [-180, 180]");
  settings.course = heading_deg * kDeg;
  const double exposure = positive_number(exposure_, "--exposure");
  const int runs = analyses::parse_integer(runs_, "--runs", 1, 1'000'000);
  const std::uint64_t seed0 = seed0_.empty() ? wave.seed
                                             : static_cast<std::uint64_t>(analyses::parse_integer(
                                                   seed0_, "--seed0", 0, 2'000'000'000));
  const double confidence =
      confidence_.empty() ? 0.95 : analyses::parse_number(confidence_, "--confidence");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw cont::InputError("--confidence", confidence_, "must lie in (0, 1)");
  const int threads = threads_flag(threads_, 0);
  settings.steepness = steepness_.empty() ? 0.0 : steepness_flag(steepness_, true);
  settings.sea = wave;
  settings.run.t_end = exposure;
  settings.run.dt = 0.5;
  // Looser than a single run's 1e-8 / 1e-10: a study is many runs, and the outcome and its
  // times do not change at this accuracy (bench_six_dof: the final roll of a 300 s run in the
  // irregular sea to about 1e-6 rad, at 2.7 times fewer steps).
  settings.run.integrator.rtol = 1e-7;
  settings.run.integrator.atol = 1e-8;
  if (!phi_max_deg_.empty()) {
    const double a = positive_number(phi_max_deg_, "--phi-max-deg");
    if (!(a <= 180.0)) throw cont::InputError("--phi-max-deg", phi_max_deg_, "must be <= 180");
    settings.run.capsize_roll = a * kDeg;
  }
  if (!broaching_deg_.empty()) {
    const double a = positive_number(broaching_deg_, "--broaching-deg");
    if (!(a < 180.0)) throw cont::InputError("--broaching-deg", broaching_deg_, "must be < 180");
    settings.run.broaching_heading = a * kDeg;
  }
  if (!rtol_.empty()) {
    settings.run.integrator.rtol = positive_number(rtol_, "--rtol");
    if (settings.run.integrator.rtol >= 1.0) throw cont::InputError("--rtol", rtol_, "must be < 1");
  }
  if (!atol_.empty()) settings.run.integrator.atol = positive_number(atol_, "--atol");

  std::unique_ptr<analyses::OutputDirectory> out;
  if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

  const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
  try {
    ship::propeller_rate_for_froude_number(ship, settings.fn);
  } catch (const cont::InputError& e) {
    throw cont::InputError("--fn", fn_, e.reason());
  }
  settings.model.lambda_over_l = lambda_over_l_.empty() ? sea_.peak_wavelength() / ship.length()
                                                        : lambda_over_l_flag(lambda_over_l_);
  if (!roll_damping_.empty()) {
    std::vector<double> ab;
    std::stringstream in(roll_damping_);
    for (std::string token; std::getline(in, token, ',');)
      ab.push_back(analyses::parse_number(token, "--roll-damping"));
    if (ab.empty() || ab.size() > 2 || !(ab[0] >= 0.0) || (ab.size() == 2 && !(ab[1] >= 0.0)) ||
        !(ab[0] > 0.0 || (ab.size() == 2 && ab[1] > 0.0)))
      throw cont::InputError(
          "--roll-damping", roll_damping_,
          "expected A or A,B: extinction coefficients a >= 0, b >= 0, not both 0");
    const double period = ship.dynamics().roll_period;
    if (!(period > 0.0))
      throw cont::InputError("--roll-damping", roll_damping_,
                             "the ship has no natural roll period to convert it at");
    settings.model.roll_damping = ship::RollDamping::from_extinction(
        ab[0], ab.size() == 2 ? ab[1] : 0.0, 2.0 * ship::kPi / period);
  }
  if (!integral_gain_.empty()) {
    settings.model.integral_gain = analyses::parse_number(integral_gain_, "--integral-gain");
    if (!(settings.model.integral_gain >= 0.0 && settings.model.integral_gain < 10.0))
      throw cont::InputError("--integral-gain", integral_gain_, "must be in [0, 10) (K_I [1/s])");
  }
  settings.model.yaw_fixed = fixed_yaw_;
  // The model must build (a ship that lacks what it needs is an input error, before any run).
  try {
    ship::FourDofOptions o = settings.model;
    o.rudder_limit = ship::RudderLimit::Clamp;
    const ship::FourDof check(ship, o);
  } catch (const cont::InputError& e) {
    if (e.key() != "roll_damping") throw;
    throw cont::InputError(e.source(), e.key(), e.reason() + ", or pass --roll-damping A[,B]");
  }

  nlohmann::json sea_json = sea_.describe();
  sea_json.erase("seed");
  nlohmann::json inputs{{"ship", ship.name()},
                        {"model", kind},
                        {"fn", settings.fn},
                        {"heading_deg", heading_deg},
                        {"lambda_over_l", settings.model.lambda_over_l},
                        {"steepness", settings.steepness},
                        {"irregular_sea", sea_json},
                        {"exposure_s", exposure},
                        {"runs", runs},
                        {"seed0", seed0},
                        {"confidence", confidence},
                        {"phi_max_deg", settings.run.capsize_roll / kDeg},
                        {"broaching_deg", settings.run.broaching_heading / kDeg},
                        {"rtol", settings.run.integrator.rtol},
                        {"atol", settings.run.integrator.atol},
                        {"autopilot_integral_gain", settings.model.integral_gain},
                        {"kg", ship.loading().kg},
                        {"yaw_fixed", settings.model.yaw_fixed}};
  if (settings.model.roll_damping) inputs["roll_damping"] = roll_damping_;

  std::vector<analyses::RiskRun> results(static_cast<std::size_t>(runs));
  std::vector<bool> have(results.size(), false);
  std::unique_ptr<analyses::Checkpoint> checkpoint;
  std::size_t resumed = 0;
  if (!checkpoint_.empty()) {
    // The identity leaves out the number of runs: realisation i is the same in any study.
    nlohmann::json identity = inputs;
    identity.erase("runs");
    identity.erase("confidence");
    identity["command"] = "risk";
    identity["version"] = analyses::version();
    checkpoint = std::make_unique<analyses::Checkpoint>(
        checkpoint_, identity, [&](std::size_t i, const analyses::CheckpointValue& record) {
          const analyses::RiskRun run = run_from_json(record);
          if (run.seed != seed0 + i)
            record["seed"].reject("is " + std::to_string(run.seed) + ", run " + std::to_string(i) +
                                  " of this study has the seed " + std::to_string(seed0 + i));
          if (i >= results.size()) return;  // a longer study: its extra runs stay in the file
          results[i] = run;
          have[i] = true;
          ++resumed;
        });
    checkpoint->report(invocation.err, resumed, results.size(), "runs");
  }
  const double setup_s = clock.seconds();
  {
    Progress progress(invocation.err, invocation.progress, "risk " + kind, results.size());
    std::mutex mutex;
    std::size_t done = resumed;
    progress.update(done);
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < results.size(); ++i)
      if (!have[i]) todo.push_back(i);
    analyses::parallel_for(todo.size(), threads, [&](std::size_t task) {
      const std::size_t i = todo[task];
      results[i] = analyses::simulate_realisation(ship, spectrum, settings, seed0 + i);
      if (checkpoint) checkpoint->record(i, run_json(results[i]));
      const std::lock_guard lock(mutex);
      progress.update(++done);
    });
  }
  const double runs_s = clock.seconds() - setup_s;
  const analyses::RiskSummary summary = analyses::summarize_risk(results, exposure, confidence);

  nlohmann::json estimates{{"completed_runs", summary.runs - summary.failed},
                           {"failed_runs", summary.failed},
                           {"capsize", estimate_json(summary.capsize)},
                           {"broaching", estimate_json(summary.broaching)},
                           {"capsize_or_broaching", estimate_json(summary.either)},
                           {"capsize_rate_per_hour",
                            {{"estimate", summary.capsize_rate * 3600.0},
                             {"lower", summary.capsize_rate_lower * 3600.0},
                             {"upper", summary.capsize_rate_upper * 3600.0}}}};
  if (resumed > 0) estimates["resumed_runs"] = resumed;

  if (out) {
    {
      analyses::CsvWriter csv(
          out->file("runs.csv"),
          {"run", "seed", "outcome", "capsize_time", "broaching_time", "max_roll_deg",
           "max_heading_deviation_deg", "t_reached", "failure"});
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t i = 0; i < results.size(); ++i) {
        const analyses::RiskRun& r = results[i];
        csv << static_cast<int>(i) << std::to_string(r.seed) << analyses::to_string(r.outcome)
            << r.capsize_time.value_or(nan) << r.broaching_time.value_or(nan) << r.max_roll / kDeg
            << r.max_heading_deviation / kDeg << r.t_reached << r.failure;
        csv.end_row();
      }
      csv.close();
    }
    nlohmann::json meta = analyses::run_metadata("risk", invocation.arguments);
    meta["inputs"] = inputs;
    meta["results"] = estimates;
    if (checkpoint) {
      meta["checkpoint"] = checkpoint_;
      meta["resumed"] = resumed;
    }
    meta["outputs"] = {"runs.csv", "metadata.json"};
    meta["timings_s"] = {{"setup", setup_s}, {"runs", runs_s}, {"total", clock.seconds()}};
    analyses::write_json(out->file("metadata.json"), meta);
    analyses::PlotRunner plots(invocation.err);
    if (plots.run("plot_risk.py",
                  {"--csv", out->file("runs.csv").string(), "--meta",
                   out->file("metadata.json").string(), "--png", out->file("risk.png").string()})) {
      meta["outputs"].push_back("risk.png");
      analyses::write_json(out->file("metadata.json"), meta);
    }
    out->commit();
  }
  if (output_.json) {
    nlohmann::json result = inputs;
    result["results"] = estimates;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : results) list.push_back(run_json(r));
    result["runs_detail"] = std::move(list);
    print_json(invocation.out, result);
  } else {
    std::ostringstream os;
    const auto pct = [](double v) { return number_text(std::round(v * 1000) / 10); };
    os << ship.name() << " " << kind << ", Fn " << number_text(settings.fn) << ", chi_c "
       << number_text(heading_deg) << " deg" << (fixed_yaw_ ? " (yaw fixed)" : "") << ", "
       << spectrum.name() << " H_s "
       << number_text(std::round(spectrum.significant_height() * 100) / 100) << " m T_p "
       << number_text(std::round(spectrum.peak_period() * 100) / 100) << " s, "
       << summary.runs - summary.failed << " runs of " << number_text(exposure) << " s: capsize "
       << summary.capsize.events << " (" << pct(summary.capsize.estimate) << " %, "
       << number_text(confidence * 100) << " % CI " << pct(summary.capsize.lower) << "-"
       << pct(summary.capsize.upper) << " %), broaching " << summary.broaching.events << " ("
       << pct(summary.broaching.estimate) << " %, CI " << pct(summary.broaching.lower) << "-"
       << pct(summary.broaching.upper) << " %)";
    if (summary.failed > 0) os << "; " << summary.failed << " runs failed";
    if (out) os << "; written to " << out->target().string();
    os << '\n';
    invocation.out << os.str();
  }
  if (summary.failed == 0) return kExitOk;
  for (const auto& r : results)
    if (!r.completed()) {
      print_error(invocation.err, std::to_string(summary.failed) +
                                      " realisations failed, left out of the estimates (first: "
                                      "seed " +
                                      std::to_string(r.seed) + ": " + r.failure + ")");
      break;
    }
  return kExitNumericalError;
}

}  // namespace

std::unique_ptr<Command> make_risk_command() {
  return std::make_unique<RiskCommand>();
}

}  // namespace capsize_cli
