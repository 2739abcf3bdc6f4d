// capsize parametric-roll SHIP [--chart] [--tuning NU] [roll coefficients] [chart options]
//                          [--json] [--out DIR]
// Low cycle resonance (principal parametric roll, seed 002 sec. 4) of the uncoupled roll
// equation (4.1) of the ship (libship models/roll_1dof.hpp):
//   without --chart  one case at --tuning NU (w_e / (2 omega)) and --gm-variation M: the upright
//                    state's Floquet multipliers, the averaged steady states and the exact
//                    periodic orbits of period 2 T_e started from them;
//   --chart          (a) stability chart of the upright state in (w_e/omega, M): Floquet grid and
//                    traced tongue boundaries; (b) steady amplitude against tuning (at M) and
//                    against M (at tuning 1), averaging and collocation side by side with
//                    stability; (c) roll amplitude map over nominal Froude number and heading in
//                    a wave of --lambda-over-l (model and assumptions in
//                    analyses/parametric_roll/roll_amplitude_map.hpp). CSV + PNG with --out.
// Roll coefficients: T_phi and the extinction coefficients a, b from the ship (given, or
// estimated: IMO period, Ikeda damping) unless a flag gives them, the rest from the flags or the
// documented estimates (ship/models/roll_1dof_coefficients.hpp); every value and its provenance
// goes to the metadata.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "analyses/io/csv.hpp"
#include "analyses/io/grid_writer.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "analyses/parametric_roll/roll_amplitude_map.hpp"
#include "analyses/parametric_roll/stability_chart.hpp"
#include "analyses/parametric_roll/steady_amplitude.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/roll_1dof.hpp"
#include "ship/models/roll_1dof_averaged.hpp"

namespace capsize_cli {

namespace {

constexpr double kDegreesPerRadian = 1.0 / ship::kDeg;

// "LO:HI" with LO < HI, both numbers.
std::pair<double, double> parse_interval(const std::string& text, const std::string& flag) {
  const auto colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw cont::InputError(flag, text, "expected LO:HI");
  const double lo = analyses::parse_number(text.substr(0, colon), flag);
  const double hi = analyses::parse_number(text.substr(colon + 1), flag);
  if (!(hi > lo)) throw cont::InputError(flag, text, "HI must be greater than LO");
  return {lo, hi};
}

std::optional<double> optional_number(const std::string& text, const std::string& flag) {
  if (text.empty()) return std::nullopt;
  return analyses::parse_number(text, flag);
}

nlohmann::json provenance_json(const ship::RollCoefficients& c) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& k : c.provenance)
    j.push_back({{"key", k.key},
                 {"value", k.value},
                 {"unit", k.unit},
                 {"provenance", ship::to_string(k.provenance)},
                 {"method", k.method}});
  return j;
}

class ParametricRollCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Built-in ship name or ship file (TOML)")->required();
    loading_.add_to(app);
    app.add_flag("--chart", chart_,
                 "Write the three charts: stability chart, steady amplitude, amplitude map");
    tuning_option_ =
        app.add_option("--tuning", tuning_text_,
                       "Tuning w_e / (2 omega) of the single case (default 1: T_e = T_phi / 2)");
    app.add_option("--roll-period", roll_period_text_,
                   "Natural roll period T_phi [s] (default: the ship's, given or estimated)");
    app.add_option("--extinction-a", extinction_a_text_,
                   "Linear extinction coefficient a per swing [-] (default: the ship's "
                   "[roll_damping], given or estimated by Ikeda's method)");
    app.add_option("--extinction-b", extinction_b_text_,
                   "Quadratic extinction coefficient b per swing [1/rad]");
    app.add_option("--extinction-b-deg", extinction_b_deg_text_,
                   "Quadratic extinction coefficient b per swing [1/deg] (default: the ship's, "
                   "given or estimated)");
    app.add_option("--gm-variation", gm_text_,
                   "GM variation amplitude M [-] (single case, chart (b); reference of the map "
                   "at heading 0; default: estimated 0.3)");
    app.add_option("--gz-cubic", gz_cubic_text_,
                   "beta [1/rad^2] of GZ = GM (phi + beta phi^3) (default: estimated 0)");
    chart_options_ = {
        app.add_option("--frequency-ratio", ratio_text_,
                       "Chart (a) axis w_e/omega: first:last:step")
            ->default_val("0.4:3.0:0.01"),
        app.add_option("--gm-range", gm_range_text_, "Chart (a) axis M: first:last:step")
            ->default_val("0:1:0.005"),
        app.add_option("--tuning-range", tuning_range_text_,
                       "Chart (b) tuning range LO:HI of the amplitude curves")
            ->default_val("0.8:1.3"),
        app.add_option("--froude", froude_text_, "Chart (c) nominal Froude numbers first:last:step")
            ->default_val("0.0:0.5:0.005"),
        app.add_option("--heading-deg", heading_text_,
                       "Chart (c) headings from the wave direction, deg (0 following, 180 head): "
                       "first:last:step")
            ->default_val("0:180:1"),
        app.add_option("--lambda-over-l", lambda_text_, "Chart (c) wavelength over ship length")
            ->default_val("1.0"),
        app.add_option("--threads", threads_text_, "Threads for the chart (a) grid")
            ->default_val("2")};
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    // Every flag is checked before anything is computed or written.
    ship::RollInputs in;
    in.roll_period = optional_number(roll_period_text_, "--roll-period");
    if (in.roll_period && !(*in.roll_period > 0.0))
      throw cont::InputError("--roll-period", roll_period_text_, "must be > 0 s");
    in.extinction_a = optional_number(extinction_a_text_, "--extinction-a");
    if (in.extinction_a && *in.extinction_a < 0.0)
      throw cont::InputError("--extinction-a", extinction_a_text_, "must be >= 0");
    if (!extinction_b_text_.empty() && !extinction_b_deg_text_.empty())
      throw cont::InputError("--extinction-b-deg", extinction_b_deg_text_,
                             "give the quadratic coefficient once: --extinction-b (1/rad) or "
                             "--extinction-b-deg (1/deg), not both");
    if (const auto b = optional_number(extinction_b_text_, "--extinction-b")) {
      if (*b < 0.0) throw cont::InputError("--extinction-b", extinction_b_text_, "must be >= 0");
      in.extinction_b = *b;
    }
    if (const auto b = optional_number(extinction_b_deg_text_, "--extinction-b-deg")) {
      if (*b < 0.0)
        throw cont::InputError("--extinction-b-deg", extinction_b_deg_text_, "must be >= 0");
      in.extinction_b = ship::extinction_b_per_radian(*b);
    }
    in.gm_variation = optional_number(gm_text_, "--gm-variation");
    if (in.gm_variation && *in.gm_variation < 0.0)
      throw cont::InputError("--gm-variation", gm_text_, "must be >= 0");
    in.gz_cubic = optional_number(gz_cubic_text_, "--gz-cubic");
    const double tuning =
        tuning_text_.empty() ? 1.0 : analyses::parse_number(tuning_text_, "--tuning");
    if (!(tuning > 0.0)) throw cont::InputError("--tuning", tuning_text_, "must be > 0");
    if (!chart_) {
      for (const CLI::Option* o : chart_options_)
        if (o->count() > 0)
          throw cont::InputError(o->get_name(), o->as<std::string>(), "applies only with --chart");
    } else if (tuning_option_->count() > 0) {
      throw cont::InputError("--tuning", tuning_text_,
                             "applies to the single case, not to --chart (use --tuning-range)");
    }
    const auto ratios = analyses::parse_value_range(ratio_text_, "--frequency-ratio", 4000);
    if (!(ratios.front() > 0.0))
      throw cont::InputError("--frequency-ratio", ratio_text_, "w_e/omega must be > 0");
    const auto gms = analyses::parse_value_range(gm_range_text_, "--gm-range", 4000);
    if (gms.front() < 0.0) throw cont::InputError("--gm-range", gm_range_text_, "M must be >= 0");
    if (!(gms.back() > 0.0)) throw cont::InputError("--gm-range", gm_range_text_, "needs M > 0");
    const auto tuning_range = parse_interval(tuning_range_text_, "--tuning-range");
    if (!(tuning_range.first > 0.0))
      throw cont::InputError("--tuning-range", tuning_range_text_, "tuning must be > 0");
    const auto froude = analyses::parse_value_range(froude_text_, "--froude", 4000);
    if (froude.front() < 0.0)
      throw cont::InputError("--froude", froude_text_, "Froude numbers must be >= 0");
    const auto headings = analyses::parse_value_range(heading_text_, "--heading-deg", 4000);
    if (headings.front() < 0.0 || headings.back() > 180.0)
      throw cont::InputError("--heading-deg", heading_text_,
                             "headings must lie in [0, 180] deg (the map is symmetric to port)");
    const double lambda_over_l = analyses::parse_number(lambda_text_, "--lambda-over-l");
    if (!(lambda_over_l > 0.0) || lambda_over_l > 20.0)
      throw cont::InputError("--lambda-over-l", lambda_text_, "lambda/L must be in (0, 20]");
    if (analyses::grim_effective_wave_ratio(lambda_over_l, 0.0) <= 1e-3)
      throw cont::InputError("--lambda-over-l", lambda_text_,
                             "the effective wave of a following sea vanishes at this wavelength "
                             "(lambda = L/2, L/3, ...)");
    const int threads = analyses::parse_integer(threads_text_, "--threads", 1, 64);

    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    const ship::RollCoefficients coeffs = ship::roll_coefficients(ship, in);

    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    nlohmann::json meta = analyses::run_metadata("parametric-roll", invocation.arguments);
    meta["inputs"] = {{"ship", ship.name()},
                      {"ship_source", ship.source()},
                      {"length_m", ship.length()},
                      {"chart", chart_},
                      {"model",
                       "phi'' + 2 alpha phi' + c2 phi'|phi'| + omega^2 (1 + M cos w_e t) phi + "
                       "omega^2 beta phi^3 = omega^2 e sin w_e t (seed 002 eq. 4.1 + quadratic "
                       "damping); e = 0 (following/head sea) in the charts"},
                      {"coefficients", provenance_json(coeffs)}};
    if (!chart_) return run_single(invocation, ship, coeffs, tuning, out.get(), meta, clock);

    meta["inputs"]["frequency_ratio"] = ratio_text_;
    meta["inputs"]["gm_range"] = gm_range_text_;
    meta["inputs"]["tuning_range"] = tuning_range_text_;
    meta["inputs"]["froude"] = froude_text_;
    meta["inputs"]["heading_deg"] = heading_text_;
    meta["inputs"]["lambda_over_l"] = lambda_over_l;
    return run_chart(invocation, ship, coeffs, ratios, gms, tuning_range, froude, headings,
                     lambda_over_l, threads, out.get(), meta, clock);
  }

 private:
  static cont::Vec parameters_at(const ship::RollCoefficients& c, double tuning) {
    cont::Vec p = ship::roll_parameters(c).defaults();
    p[ship::Roll1Dof::kTuning] = tuning;
    return p;
  }

  int run_single(const Invocation& invocation, const ship::Ship& ship,
                 const ship::RollCoefficients& c, double tuning, analyses::OutputDirectory* out,
                 nlohmann::json& meta, const analyses::Stopwatch& clock) {
    const cont::Vec p = parameters_at(c, tuning);
    const double M = c.gm_variation;
    const auto upright = analyses::upright_stability(tuning, M, c.natural_frequency, c.damping);
    const ship::Roll1DofAveraged averaged(c);
    const ship::Roll1Dof exact(c);
    const auto ev = ship::Roll1DofAveraged::upright_eigenvalues(p);
    const auto states = averaged.steady_states(p);
    nlohmann::json result = {
        {"ship", ship.name()},
        {"tuning", tuning},
        {"frequency_ratio", 2 * tuning},
        {"gm_variation", M},
        {"encounter_period_s", ship::kPi / (tuning * c.natural_frequency)},
        {"upright",
         {{"multipliers",
           {{upright.multipliers[0].real(), upright.multipliers[0].imag()},
            {upright.multipliers[1].real(), upright.multipliers[1].imag()}}},
          {"growth_rate", upright.growth_rate},
          {"unstable", upright.unstable},
          {"averaged_eigenvalues", {{ev[0].real(), ev[0].imag()}, {ev[1].real(), ev[1].imag()}}},
          {"threshold_at_exact_tuning_averaged", 4 * c.damping / c.natural_frequency}}},
        {"steady_states", nlohmann::json::array()}};
    std::vector<std::string> failures;
    for (const auto& s : states) {
      nlohmann::json j = {{"averaged_amplitude_deg", s.amplitude * kDegreesPerRadian},
                          {"averaged_phase", s.phase},
                          {"averaged_stable", s.stable()}};
      const double w = tuning * c.natural_frequency;
      cont::PeriodicOrbit guess;
      guess.mesh = cont::CollocationMesh(40, 4);
      guess.values.resize(2, guess.mesh.points());
      guess.period = 2 * ship::kPi / w;
      for (int k = 0; k < guess.mesh.points(); ++k) {
        const double t = guess.period * guess.mesh.time(k);
        guess.values(0, k) = s.a * std::cos(w * t) + s.b * std::sin(w * t);
        guess.values(1, k) = w * (-s.a * std::sin(w * t) + s.b * std::cos(w * t));
      }
      guess.parameters = p;
      guess.shift = cont::Vec::Zero(2);
      try {
        const auto orbit = cont::correct_periodic_orbit(exact, guess, {}, 2);
        double mx = 0;
        for (int k = 0; k <= 800; ++k) mx = std::max(mx, std::abs(orbit(k / 800.0)[0]));
        j["exact_amplitude_deg"] = mx * kDegreesPerRadian;
        j["exact_unstable_multipliers"] = orbit.floquet.unstable;
        nlohmann::json mu = nlohmann::json::array();
        for (Eigen::Index i = 0; i < orbit.floquet.values.size(); ++i)
          mu.push_back({orbit.floquet.values[i].real(), orbit.floquet.values[i].imag()});
        j["exact_multipliers"] = mu;
      } catch (const cont::NumericalError& e) {
        failures.push_back(e.what());
        j["exact_amplitude_deg"] = nullptr;
      }
      result["steady_states"].push_back(j);
    }
    if (out) {
      meta["results"] = result;
      meta["outputs"] = {"metadata.json"};
      meta["timings_s"] = {{"total", clock.seconds()}};
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (output_.json) {
      print_json(invocation.out, result);
    } else {
      std::ostringstream os;
      os << std::setprecision(5) << ship.name()
         << ": low cycle resonance at w_e/(2 omega) = " << tuning << ", M = " << M
         << " (T_phi = " << c.roll_period() << " s, alpha = " << c.damping
         << " 1/s, c2 = " << c.quadratic_damping << ", beta = " << c.gz_cubic << ")\n"
         << "  upright state: " << (upright.unstable ? "UNSTABLE" : "stable")
         << ", largest Floquet multiplier |mu| = " << std::abs(upright.multipliers[0])
         << " per encounter period (growth rate " << upright.growth_rate << " 1/s)\n"
         << "  averaged threshold at exact tuning 4 alpha/omega = "
         << 4 * c.damping / c.natural_frequency << '\n';
      if (states.empty()) os << "  no steady low-cycle resonance (averaged equations)\n";
      for (const auto& s : result["steady_states"]) {
        os << "  steady state: averaged A = " << s["averaged_amplitude_deg"].get<double>()
           << " deg (" << (s["averaged_stable"].get<bool>() ? "stable" : "unstable") << ")";
        if (!s["exact_amplitude_deg"].is_null())
          os << ", exact orbit max|phi| = " << s["exact_amplitude_deg"].get<double>() << " deg ("
             << (s["exact_unstable_multipliers"].get<int>() == 0 ? "stable" : "unstable") << ")";
        os << '\n';
      }
      if (out) os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    if (failures.empty()) return kExitOk;
    print_error(invocation.err, "parametric-roll: " + std::to_string(failures.size()) +
                                    " exact orbit(s) did not converge: " + failures.front());
    return kExitNumericalError;
  }

  static void write_curves(analyses::CsvWriter& csv, const std::string& panel,
                           const analyses::SteadyAmplitudeCurves& curves) {
    const auto rows = [&](const analyses::AmplitudeCurve& c, const std::string& kind, int id) {
      for (std::size_t i = 0; i < c.parameter.size(); ++i) {
        csv << panel << c.method << kind << id << c.parameter[i]
            << c.amplitude[i] * kDegreesPerRadian << c.first_harmonic[i] * kDegreesPerRadian
            << (c.unstable[i] == 0 ? 1 : 0) << c.unstable[i] << c.label[i];
        csv.end_row();
      }
    };
    rows(curves.upright_averaged, "upright", 0);
    for (std::size_t k = 0; k < curves.averaged.size(); ++k)
      rows(curves.averaged[k], "resonance", static_cast<int>(k));
    for (std::size_t k = 0; k < curves.exact.size(); ++k)
      rows(curves.exact[k], "resonance", static_cast<int>(k));
  }

  int run_chart(const Invocation& invocation, const ship::Ship& ship,
                const ship::RollCoefficients& c, const analyses::ValueRange& ratios,
                const analyses::ValueRange& gms, std::pair<double, double> tuning_range,
                const analyses::ValueRange& froude, const analyses::ValueRange& headings,
                double lambda_over_l, int threads, analyses::OutputDirectory* out,
                nlohmann::json& meta, const analyses::Stopwatch& clock) {
    const double omega = c.natural_frequency, alpha = c.damping;
    std::vector<std::string> failures;
    nlohmann::json results;

    // (a) Stability chart of the upright state.
    analyses::StabilityChartSettings cs;
    cs.threads = threads;
    const double t0 = clock.seconds();
    const auto grid = analyses::upright_stability_grid(omega, alpha, ratios.values, gms.values, cs);
    const double t_grid = clock.seconds() - t0;
    std::vector<analyses::TongueBoundary> boundaries;
    try {
      boundaries =
          analyses::tongue_boundaries(omega, alpha, ratios.front(), ratios.back(), gms.back(), cs);
    } catch (const cont::NumericalError& e) {
      failures.push_back(e.what());
    }
    const double t_curves = clock.seconds() - t0 - t_grid;
    nlohmann::json tips = nlohmann::json::array();
    for (const auto& b : boundaries)
      if (b.has_tip)
        tips.push_back({{"tongue", b.tongue},
                        {"frequency_ratio", b.tip_frequency_ratio},
                        {"gm_variation", b.tip_gm_variation},
                        {"multiplier", b.multiplier}});
    double threshold = std::numeric_limits<double>::quiet_NaN();
    try {
      threshold = analyses::threshold_at_tuning(1, 1.0, omega, alpha, 4.0);
    } catch (const cont::NumericalError& e) {
      failures.push_back(e.what());
    }
    results["stability_chart"] = {{"tongue_tips", tips},
                                  {"threshold_at_exact_tuning_exact", threshold},
                                  {"threshold_at_exact_tuning_averaged", 4 * alpha / omega},
                                  {"grid_cells", grid.growth_rate.size()},
                                  {"curves", boundaries.size()}};

    // (b) Steady amplitude against tuning (at M) and against M (at tuning 1).
    analyses::SteadyAmplitudeSettings as;
    as.parameter_min = tuning_range.first;
    as.parameter_max = tuning_range.second;
    const cont::Vec p1 = parameters_at(c, 1.0);
    analyses::SteadyAmplitudeCurves in_tuning, in_gm;
    const double t1 = clock.seconds();
    try {
      in_tuning = analyses::steady_amplitude_curves(c, p1, ship::Roll1Dof::kTuning, as);
    } catch (const cont::NumericalError& e) {
      failures.push_back(e.what());
    }
    analyses::SteadyAmplitudeSettings ms = as;
    ms.parameter_min = 0.0;
    ms.parameter_max = gms.back();
    try {
      in_gm = analyses::steady_amplitude_curves(c, p1, ship::Roll1Dof::kGmVariation, ms);
    } catch (const cont::NumericalError& e) {
      failures.push_back(e.what());
    }
    const double t_amplitude = clock.seconds() - t1;
    for (const auto* curves : {&in_tuning, &in_gm})
      for (const auto& w : curves->warnings) failures.push_back(w);
    const auto max_of = [](const std::vector<analyses::AmplitudeCurve>& v) {
      double m = 0;
      for (const auto& curve : v)
        for (double a : curve.amplitude) m = std::max(m, a);
      return m * kDegreesPerRadian;
    };
    results["steady_amplitude"] = {{"gm_variation", c.gm_variation},
                                   {"max_amplitude_deg_averaging", max_of(in_tuning.averaged)},
                                   {"max_amplitude_deg_collocation", max_of(in_tuning.exact)}};

    // (c) Roll amplitude map over Fn and heading.
    std::vector<double> heading_rad;
    for (double h : headings.values) heading_rad.push_back(h / kDegreesPerRadian);
    const double t2 = clock.seconds();
    const auto map =
        analyses::roll_amplitude_map(ship, c, lambda_over_l, froude.values, heading_rad);
    const double t_map = clock.seconds() - t2;
    double map_max = 0;
    std::size_t unbounded = 0;
    for (std::size_t k = 0; k < map.amplitude.size(); ++k) {
      if (std::isfinite(map.amplitude[k]))
        map_max = std::max(map_max, map.amplitude[k] * kDegreesPerRadian);
      if (map.regime[k] == 3.0) ++unbounded;
    }
    results["amplitude_map"] = {{"max_amplitude_deg", map_max},
                                {"cells_unbounded", unbounded},
                                {"gm_variation_at_heading_0", c.gm_variation},
                                {"lambda_over_l", lambda_over_l}};

    if (out) {
      analyses::GridTable chart{
          "frequency_ratio", "gm_variation", grid.frequency_ratio, grid.gm_variation, {}};
      chart.add_field("growth_rate", grid.growth_rate);
      chart.add_field("multiplier", grid.multiplier);
      chart.add_field("unstable", grid.unstable);
      analyses::write_grid_csv(chart, out->file("stability_chart.csv"));
      {
        analyses::CsvWriter csv(
            out->file("stability_boundaries.csv"),
            {"tongue", "curve", "multiplier", "frequency_ratio", "gm_variation"});
        for (std::size_t k = 0; k < boundaries.size(); ++k)
          for (std::size_t i = 0; i < boundaries[k].frequency_ratio.size(); ++i) {
            csv << boundaries[k].tongue << static_cast<int>(k) << boundaries[k].multiplier
                << boundaries[k].frequency_ratio[i] << boundaries[k].gm_variation[i];
            csv.end_row();
          }
        csv.close();
      }
      {
        analyses::CsvWriter csv(out->file("steady_amplitude.csv"),
                                {"panel", "method", "kind", "curve", "parameter", "amplitude_deg",
                                 "first_harmonic_deg", "stable", "n_unstable", "label"});
        write_curves(csv, "tuning", in_tuning);
        write_curves(csv, "gm_variation", in_gm);
        csv.close();
        analyses::CsvWriter up(out->file("upright_stability.csv"),
                               {"panel", "parameter", "growth_rate", "unstable"});
        for (const auto* curves : {&in_tuning, &in_gm})
          for (std::size_t i = 0; i < curves->upright_parameter.size(); ++i) {
            up << (curves == &in_tuning ? "tuning" : "gm_variation") << curves->upright_parameter[i]
               << curves->upright_growth_rate[i] << curves->upright_unstable[i];
            up.end_row();
          }
        up.close();
      }
      {
        analyses::GridTable m{
            "froude_number", "heading_deg", map.froude_number, headings.values, {}};
        std::vector<double> amp_deg;
        for (double a : map.amplitude) amp_deg.push_back(a * kDegreesPerRadian);
        m.add_field("encounter_frequency", map.encounter_frequency);
        m.add_field("tuning", map.tuning);
        m.add_field("gm_variation", map.gm_variation);
        m.add_field("amplitude_deg", amp_deg);
        m.add_field("regime", map.regime);
        m.add_field("upright_unstable_averaged", map.upright_unstable_averaged);
        m.add_field("upright_unstable_exact", map.upright_unstable_exact);
        analyses::write_grid_csv(m, out->file("roll_amplitude_map.csv"));
      }
      meta["results"] = results;
      meta["results"]["failures"] = failures;
      meta["settings"] = {
          {"monodromy", "sixth-order Magnus (Blanes, Casas & Ros 2000), " +
                            std::to_string(cs.monodromy.steps_per_radian) +
                            " steps per radian of roll phase"},
          {"boundaries", "pseudo-arclength on g_n = sigma_n tr Phi - 1 - det Phi = 0"},
          {"averaging", "Roll1DofAveraged (seed 002 eq. 4.3-4.4, Cartesian), equilibrium engine"},
          {"collocation", "Roll1Dof, subharmonic 2, NTST " + std::to_string(as.ntst) + ", NCOL " +
                              std::to_string(as.ncol)},
          {"map",
           "M(chi) = M |G(pi L cos chi / lambda)| / |G(pi L / lambda)|, G(a) = 2 a sin a / (pi^2 "
           "- a^2) (Grim's effective wave); amplitude = largest stable averaged steady state; "
           "U = Fn sqrt(g L); w_e = w - k U cos chi"},
          {"threads", threads}};
      meta["units"] = {{"growth_rate", "1/s"},           {"multiplier", "-"},
                       {"amplitude_deg", "deg"},         {"first_harmonic_deg", "deg"},
                       {"encounter_frequency", "rad/s"}, {"heading_deg", "deg"}};
      meta["timings_s"] = {{"stability_grid", t_grid},
                           {"stability_curves", t_curves},
                           {"steady_amplitude", t_amplitude},
                           {"amplitude_map", t_map}};
      meta["outputs"] = {"stability_chart.csv",    "stability_boundaries.csv",
                         "steady_amplitude.csv",   "upright_stability.csv",
                         "roll_amplitude_map.csv", "metadata.json"};
      analyses::write_json(out->file("metadata.json"), meta);
      analyses::PlotRunner plots(invocation.err);
      if (plots.run("plot_parametric_roll.py", {"--kind", "all", "--dir", out->staging().string()}))
        for (const char* png :
             {"stability_chart.png", "steady_amplitude.png", "roll_amplitude_map.png"})
          if (std::filesystem::exists(out->file(png))) meta["outputs"].push_back(png);
      meta["timings_s"]["total"] = clock.seconds();
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }

    if (output_.json) {
      results["failures"] = failures;
      print_json(invocation.out, results);
    } else {
      std::ostringstream os;
      os << std::setprecision(4) << ship.name() << ": parametric roll (T_phi = " << c.roll_period()
         << " s, alpha = " << alpha << " 1/s, c2 = " << c.quadratic_damping
         << " 1/rad, M = " << c.gm_variation << ", beta = " << c.gz_cubic << ")\n"
         << "  (a) upright unstable at exact tuning for M > " << threshold
         << " (averaging: " << 4 * alpha / omega << "); " << boundaries.size()
         << " tongue boundary curves\n"
         << "  (b) largest steady amplitude against tuning: averaging "
         << max_of(in_tuning.averaged) << " deg, collocation " << max_of(in_tuning.exact)
         << " deg\n"
         << "  (c) largest steady amplitude over Fn and heading (lambda/L = " << lambda_over_l
         << "): " << map_max << " deg; " << unbounded << " cells without a bounded steady state\n";
      if (out)
        os << "written to " << out->target().string() << '\n';
      else
        os << "use --out DIR for the CSV, JSON and charts, or --json\n";
      invocation.out << os.str();
    }
    if (failures.empty()) return kExitOk;
    print_error(invocation.err, "parametric-roll: " + std::to_string(failures.size()) +
                                    " part(s) failed (kept the rest): " + failures.front());
    return kExitNumericalError;
  }

  LoadingFlags loading_;
  std::string ship_, tuning_text_, roll_period_text_, extinction_a_text_, extinction_b_text_,
      extinction_b_deg_text_, gm_text_, gz_cubic_text_;
  std::string ratio_text_ = "0.4:3.0:0.01", gm_range_text_ = "0:1:0.005",
              tuning_range_text_ = "0.8:1.3", froude_text_ = "0.0:0.5:0.005",
              heading_text_ = "0:180:1", lambda_text_ = "1.0", threads_text_ = "2";
  bool chart_ = false;
  std::vector<CLI::Option*> chart_options_;
  CLI::Option* tuning_option_ = nullptr;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_parametric_roll_command() {
  return std::make_unique<ParametricRollCommand>();
}

}  // namespace capsize_cli
