// capsize chart SHIP --lambda-over-l R --steepness S --heading-deg A:B:D --fn A:B:D --out DIR
//               [--method continuation|simulation|both] [--t-end T] [--threads N] [--json]
// The stability chart of seed 002 fig. 9 for the surge-sway-yaw-roll model (ship::FourDof,
// smooth rudder limit; analyses/broaching/stability_chart.hpp): over the grid of autopilot
// courses and nominal Froude numbers, the existence fold of the surf-riding equilibria, the
// changes of their stability, the broaching threshold, and the region of every grid point
// (overtaken, coexistence, surf-riding, broaching). --out DIR: curves.csv (one row per course:
// fold, threshold, celerity Fn, first stability change of the trough-side point),
// stability_changes.csv, regions.csv (one row per grid point, with frozen_rudder_unstable: the
// trough-side point exists and is unstable with the rudder held at its angle, and that point's
// heading and rudder angle, the coordinates of seed 002 fig. 9), metadata.json
// and chart.png.
// --method simulation draws the chart from one time-domain run per grid point instead
// (analyses/broaching/simulated_chart.hpp, the rudder clamped exactly, runs of --t-end s,
// default 600): regions.csv then holds the runs' classes and curves.csv the lowest Fn from
// which every run is captured; --method both writes both (regions_simulation.csv) and
// compares the thresholds.
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "analyses/broaching/simulated_chart.hpp"
#include "analyses/broaching/stability_chart.hpp"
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

namespace capsize_cli {

namespace {

using ship::kDeg;

class ChartCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Ship (built-in name or file)")->required();
    loading_.add_to(app);
    app.add_option("--lambda-over-l", lambda_over_l_, "Wavelength over L_bp, in [0.2, 10]")
        ->required();
    app.add_option("--steepness", steepness_, "Wave steepness H/lambda, in (0, 1/7)")->required();
    app.add_option("--heading-deg", heading_text_, "Autopilot courses A:B:D [deg], + starboard")
        ->required();
    app.add_option("--fn", fn_text_, "Nominal Froude numbers A:B:D")->required();
    app.add_option("--method", method_, "continuation (default), simulation or both");
    app.add_option("--t-end", t_end_, "Simulation: length of each run [s] (default 600)");
    model_flags_.add_to(app);
    app.add_option("--threads", threads_, "Worker threads, 0 to 1024 (0: all cores; default 1)");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    const double lambda_over_l = lambda_over_l_flag(lambda_over_l_);
    const double steepness = steepness_flag(steepness_);
    const auto headings = analyses::parse_value_range(heading_text_, "--heading-deg", 10'000);
    for (double h : headings.values)
      if (!(std::abs(h) < 90.0))
        throw cont::InputError("--heading-deg", heading_text_,
                               "must lie within (-90, 90): surf-riding needs a following sea");
    const auto fns = analyses::parse_value_range(fn_text_, "--fn", 10'000);
    if (!(fns.front() > 0.0)) throw cont::InputError("--fn", fn_text_, "must be > 0");
    if (!(fns.back() < 1.0))
      throw cont::InputError("--fn", fn_text_, "must be < 1 (a displacement ship's model)");
    analyses::ChartSettings settings;
    settings.threads = threads_flag(threads_, 1);
    const bool continuation = method_ == "continuation" || method_ == "both";
    const bool simulation = method_ == "simulation" || method_ == "both";
    if (!continuation && !simulation)
      throw cont::InputError("--method", method_, "expected continuation, simulation or both");
    if (!t_end_.empty() && !simulation)
      throw cont::InputError("--t-end", t_end_, "only with --method simulation or both");
    const double t_end = t_end_.empty() ? 600.0 : positive_number(t_end_, "--t-end");
    if (!output_.writes_files() && !output_.json)
      throw cont::InputError("--out", "", "is required (or --json): the chart is a set of files");
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    ship::FourDofOptions options;
    options.lambda_over_l = lambda_over_l;
    model_flags_.apply(steepness, options);
    std::vector<double> courses;
    for (double h : headings.values) courses.push_back(h * kDeg);
    std::optional<analyses::StabilityChart> chart;
    std::optional<analyses::SimulatedChart> simulated;
    std::string model_name;
    if (continuation) {
      const ship::FourDof model(ship, options);
      ship::FourDofOptions frozen_options = options;
      frozen_options.rudder = ship::RudderMode::Frozen;
      const ship::FourDof frozen(ship, frozen_options);
      model_name = model.name();
      settings.frozen = &frozen;
      chart = analyses::stability_chart(model, courses, fns.values, steepness, settings);
      settings.frozen = nullptr;
    }
    const double continuation_s = clock.seconds();
    if (simulation) {
      options.rudder_limit = ship::RudderLimit::Clamp;
      const ship::FourDof model(ship, options);
      model_name = model.name();
      analyses::SimulatedChartSettings sim;
      sim.threads = settings.threads;
      if (!t_end_.empty()) sim.run.t_end = t_end;
      simulated = analyses::simulated_stability_chart(model, courses, fns.values, steepness, sim);
    }
    const double compute_s = clock.seconds();

    std::map<std::string, std::size_t> counts, simulated_counts;
    std::size_t frozen_unstable = 0;
    if (chart) {
      for (const auto& column : chart->regions)
        for (analyses::ChartRegion r : column) ++counts[analyses::to_string(r)];
      for (const auto& column : chart->frozen_unstable)
        for (bool b : column) frozen_unstable += b;
    }
    if (simulated)
      for (const auto& column : simulated->outcomes)
        for (analyses::FourDofOutcome o : column) ++simulated_counts[simulated_region(o)];
    const auto finite_or_null = [](double v) {
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
    };
    nlohmann::json curves = nlohmann::json::array();
    std::size_t failed_columns = 0;
    double max_difference = 0.0;
    std::size_t within_step = 0, compared = 0;
    const double fn_step = fns.size() > 1 ? fns.values[1] - fns.values[0] : 0.0;
    for (std::size_t i = 0; i < courses.size(); ++i) {
      nlohmann::json row{{"heading_deg", headings.values[i]}};
      if (chart) {
        const auto& c = chart->columns[i];
        nlohmann::json changes = nlohmann::json::array();
        for (const auto& ch : c.trough_changes)
          changes.push_back({{"fn", ch.fn},
                             {"type", ch.type},
                             {"unstable_below", ch.unstable_below},
                             {"unstable_above", ch.unstable_above}});
        row["fn_fold"] = finite_or_null(c.fn_fold);
        row["fn_broaching"] = finite_or_null(c.fn_broaching);
        row["fn_celerity"] = c.fn_celerity;
        row["trough_stability_changes"] = changes;
        if (!c.failure.empty()) {
          row["failure"] = c.failure;
          ++failed_columns;
        }
      }
      if (simulated) {
        const double f = simulated->fn_captured[i];
        row["fn_broaching_simulation"] = finite_or_null(f);
        if (chart && std::isfinite(f) && std::isfinite(chart->columns[i].fn_broaching)) {
          // The simulated boundary is the first captured grid Fn: within one step above the
          // continuation threshold if they agree to the grid's resolution.
          const double d = f - chart->columns[i].fn_broaching;
          max_difference = std::max(max_difference, std::abs(d));
          ++compared;
          if (d >= -1e-9 && d <= fn_step + 1e-9) ++within_step;
        }
      }
      curves.push_back(row);
    }
    const nlohmann::json inputs{{"ship", ship.name()},
                                {"forces", model_flags_.describe()},
                                {"model", model_name},
                                {"lambda_over_l", lambda_over_l},
                                {"steepness", steepness},
                                {"heading_deg", heading_text_},
                                {"fn", fn_text_},
                                {"method", method_},
                                {"grid", {courses.size(), fns.size()}}};
    nlohmann::json results{{"seconds", compute_s}};
    if (chart) {
      results["regions"] = counts;
      results["frozen_rudder_unstable_points"] = frozen_unstable;
      results["reference_threshold"] = {
          {"heading_deg", chart->reference.course / kDeg},
          {"fn_cr", chart->reference.fn_cr},
          {"bracket", {chart->reference.bracket_lo, chart->reference.bracket_hi}},
          {"bvp", chart->reference.bvp}};
      results["threshold_failures"] = chart->threshold_failures;
      results["failed_columns"] = failed_columns;
      results["continuation_seconds"] = continuation_s;
    }
    if (simulated) {
      results["simulation"] = {{"regions", simulated_counts},
                               {"runs", simulated->runs},
                               {"failed_runs", simulated->failed_runs},
                               {"seconds", compute_s - continuation_s}};
      if (chart)
        results["comparison"] = {{"headings_compared", compared},
                                 {"within_one_fn_step", within_step},
                                 {"max_abs_difference", max_difference},
                                 {"fn_step", fn_step}};
    }

    if (out) {
      nlohmann::json files = {"curves.csv", "regions.csv", "metadata.json"};
      write_curves(chart ? &*chart : nullptr, simulated ? &*simulated : nullptr, headings.values,
                   out->file("curves.csv"));
      if (chart) {
        write_changes(*chart, out->file("stability_changes.csv"));
        files.push_back("stability_changes.csv");
        write_regions(*chart, out->file("regions.csv"));
      }
      if (simulated) {
        const std::string name = chart ? "regions_simulation.csv" : "regions.csv";
        write_simulated_regions(*simulated, out->file(name));
        if (chart) files.push_back(name);
      }
      nlohmann::json meta = analyses::run_metadata("chart", invocation.arguments);
      meta["inputs"] = inputs;
      meta["results"] = results;
      meta["columns"] = curves;
      analyses::write_json(out->file("metadata.json"), meta);
      analyses::PlotRunner plots(invocation.err);
      if (plots.run("plot_chart.py",
                    {"--dir", out->staging().string(), "--png", out->file("chart.png").string()}))
        files.push_back("chart.png");
      meta["outputs"] = files;
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (output_.json) {
      print_json(invocation.out,
                 nlohmann::json{{"inputs", inputs}, {"results", results}, {"columns", curves}});
    } else {
      std::ostringstream os;
      os << std::setprecision(8) << ship.name() << " 4dof chart, lambda/L "
         << number_text(lambda_over_l) << ", H/lambda " << number_text(steepness) << ": "
         << courses.size() << " x " << fns.size() << " (heading x Fn) in " << std::setprecision(3)
         << compute_s << " s\n"
         << std::setprecision(8);
      if (chart) {
        os << "  threshold at chi_c " << chart->reference.course / kDeg << " deg: Fn "
           << chart->reference.fn_cr << " (bracket [" << chart->reference.bracket_lo << ", "
           << chart->reference.bracket_hi << "]), continued to the other headings ("
           << chart->threshold_failures << " failed)\n  grid points:";
        for (const auto& [name, n] : counts) os << ' ' << name << ' ' << n;
        os << "; unstable with the rudder frozen: " << frozen_unstable << '\n';
        if (failed_columns) os << "  " << failed_columns << " headings incomplete (see metadata)\n";
      }
      if (simulated) {
        os << "  simulation: " << simulated->runs << " runs in " << std::setprecision(3)
           << compute_s - continuation_s << " s;" << std::setprecision(8);
        for (const auto& [name, n] : simulated_counts) os << ' ' << name << ' ' << n;
        os << '\n';
        if (chart)
          os << "  simulated threshold within one Fn step above the continuation threshold at "
             << within_step << " of " << compared << " headings (max |difference| "
             << max_difference << ")\n";
      }
      os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    return kExitOk;
  }

 private:
  static std::string simulated_region(analyses::FourDofOutcome o) {
    switch (o) {
      case analyses::FourDofOutcome::Periodic:
        return "overtaken";
      case analyses::FourDofOutcome::SurfRiding:
        return "surf-riding";
      case analyses::FourDofOutcome::Broaching:
      case analyses::FourDofOutcome::Capsize:
        return "broaching";
      case analyses::FourDofOutcome::Undetermined:
        break;
    }
    return "undetermined";
  }
  static void write_simulated_regions(const analyses::SimulatedChart& chart,
                                      const std::filesystem::path& f) {
    analyses::CsvWriter csv(f, {"heading_deg", "fn", "region", "outcome"});
    for (std::size_t i = 0; i < chart.courses.size(); ++i)
      for (std::size_t j = 0; j < chart.froude_numbers.size(); ++j) {
        csv << chart.courses[i] / kDeg << chart.froude_numbers[j]
            << simulated_region(chart.outcomes[i][j]) << analyses::to_string(chart.outcomes[i][j]);
        csv.end_row();
      }
    csv.close();
  }
  static void write_curves(const analyses::StabilityChart* chart,
                           const analyses::SimulatedChart* simulated,
                           const std::vector<double>& headings, const std::filesystem::path& f) {
    analyses::CsvWriter csv(
        f, {"heading_deg", "fn_fold", "fn_broaching", "fn_celerity", "fn_trough_stability_change",
            "fn_broaching_simulation", "failure"});
    const double nan = std::nan("");
    for (std::size_t i = 0; i < headings.size(); ++i) {
      csv << headings[i];
      if (chart) {
        const auto& c = chart->columns[i];
        csv << c.fn_fold << c.fn_broaching << c.fn_celerity
            << (c.trough_changes.empty() ? nan : c.trough_changes.front().fn);
      } else {
        csv << nan << nan << nan << nan;
      }
      csv << (simulated ? simulated->fn_captured[i] : nan)
          << (chart ? std::string_view(chart->columns[i].failure) : std::string_view());
      csv.end_row();
    }
    csv.close();
  }
  static void write_changes(const analyses::StabilityChart& chart, const std::filesystem::path& f) {
    analyses::CsvWriter csv(
        f, {"heading_deg", "side", "fn", "type", "unstable_below", "unstable_above"});
    for (const auto& c : chart.columns)
      for (const auto& [side, list] :
           {std::pair<const char*, const std::vector<analyses::StabilityChange>*>{
                "trough", &c.trough_changes},
            {"crest", &c.crest_changes}})
        for (const auto& ch : *list) {
          csv << c.course / kDeg << side << ch.fn << ch.type << ch.unstable_below
              << ch.unstable_above;
          csv.end_row();
        }
    csv.close();
  }
  static void write_regions(const analyses::StabilityChart& chart, const std::filesystem::path& f) {
    analyses::CsvWriter csv(f, {"heading_deg", "fn", "region", "frozen_rudder_unstable",
                                "trough_heading_deg", "trough_rudder_deg"});
    for (std::size_t i = 0; i < chart.courses.size(); ++i)
      for (std::size_t j = 0; j < chart.froude_numbers.size(); ++j) {
        const analyses::ChartColumn& col = chart.columns[i];
        const double fn = chart.froude_numbers[j];
        csv << chart.courses[i] / kDeg << fn << analyses::to_string(chart.regions[i][j])
            << (chart.frozen_unstable.empty() ? 0 : static_cast<int>(chart.frozen_unstable[i][j]))
            << col.trough_heading_at(fn) / kDeg << col.trough_rudder_at(fn) / kDeg;
        csv.end_row();
      }
    csv.close();
  }

  FourDofModelFlags model_flags_;
  LoadingFlags loading_;
  std::string ship_, lambda_over_l_, steepness_, heading_text_, fn_text_, threads_,
      method_ = "continuation", t_end_;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_chart_command() {
  return std::make_unique<ChartCommand>();
}

}  // namespace capsize_cli
