// capsize surf-riding SHIP --lambda-over-l R --steepness S
//                     [--method melnikov|exact|both|simulation|existence] [--json] [--out DIR]
//                     [--threads N] [--checkpoint FILE]
// R and S are numbers or inclusive ranges first:last:step (the SGISC grid is
// --lambda-over-l 1.0:3.0:0.025 --steepness 0.03:0.15:0.0012).
//   melnikov   critical nominal Froude number Fn_cr above which surf-riding occurs from every
//              initial state (SGISC Level 2, analyses/surf_riding/melnikov.hpp)
//   exact      the exact threshold: the heteroclinic connection of the crest saddle to its copy
//              one wavelength on, bracketed by the manifold's fate and solved as a BVP
//              (analyses/surf_riding/exact_threshold.hpp): keys fn_cr_exact and bracket; on a
//              grid each lambda/L line is bracketed at its first steepness and continued in the
//              steepness (bracket_lo/hi NaN on the continued cases)
//   both       exact and Melnikov side by side, with their difference
//   simulation the brute-force reference: bisection on the outcome of time-domain simulations
//              from an overtaken state (analyses/surf_riding/simulated_threshold.hpp), same keys
//   existence  nominal Froude number where surf-riding equilibria are born (the fold of the
//              surge equilibria, continued with the engine; analyses/surf_riding/existence.hpp)
// Grids of exact, both and simulation run one lambda/L line per task on --threads workers;
// --checkpoint FILE records each finished line (analyses/io/checkpoint.hpp), and a rerun of
// the same command with the same FILE resumes after an interruption.
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>

#include "analyses/io/branch_writer.hpp"
#include "analyses/io/checkpoint.hpp"
#include "analyses/io/grid_writer.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "analyses/parallel/parallel_for.hpp"
#include "analyses/surf_riding/exact_threshold.hpp"
#include "analyses/surf_riding/existence.hpp"
#include "analyses/surf_riding/melnikov.hpp"
#include "analyses/surf_riding/simulated_threshold.hpp"
#include "analyses/surf_riding/wave_checks.hpp"
#include "analyses/version.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/input_file.hpp"
#include "ship/definition/ship_file.hpp"

namespace capsize_cli {

namespace {

constexpr const char* kGridCsv = "surf_riding_threshold.csv";
constexpr const char* kChartPng = "surf_riding_threshold.png";
using cont::kNaN;

// One case of --method exact|both|simulation: the exact (or simulated) threshold, and for
// `both` the Melnikov value beside it.
struct ThresholdCase {
  double lambda_over_l = kNaN, steepness = kNaN, celerity = kNaN, surge_force_amplitude = kNaN;
  double fn_existence = kNaN, fn_cr_exact = kNaN, bracket_lo = kNaN, bracket_hi = kNaN;
  double n_cr = kNaN, u_cr = kNaN, fn_cr_melnikov = kNaN;
  std::string fate_lo, fate_hi;
  int evaluations = 0;  // manifolds grown (exact) or simulations run
};

// The cases of one lambda/L line: the unit of work of a grid (a thread's task, a checkpoint
// record).
struct ThresholdLine {
  std::vector<ThresholdCase> cases;
  std::size_t failures = 0;
  std::string first_failure;
};

class SurfRidingCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Built-in ship name or ship file (TOML)")->required();
    loading_.add_to(app);
    app.add_option("--lambda-over-l", lambda_text_,
                   "Wavelength to ship length ratio, in [0.2, 10]: a number or first:last:step")
        ->required();
    app.add_option("--steepness", steepness_text_,
                   "Wave steepness H/lambda (< 1/7): a number or first:last:step")
        ->required();
    app.add_option("--method", method_,
                   "melnikov (SGISC Level 2), exact (heteroclinic connection), both, simulation "
                   "(brute-force reference) or existence (fold)")
        ->default_val("melnikov");
    app.add_option("--threads", threads_text_,
                   "Worker threads for a grid of the exact and simulation methods, one "
                   "lambda/L line each, 0 to 1024 (0, the default: one per hardware thread)");
    app.add_option("--checkpoint", checkpoint_,
                   "Grids of the exact and simulation methods: record each finished lambda/L "
                   "line in this JSON-lines file and, if it exists from an interrupted run of "
                   "the same command, resume from it");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    if (method_ != "melnikov" && method_ != "existence" && method_ != "exact" &&
        method_ != "both" && method_ != "simulation")
      throw cont::InputError("--method", method_,
                             "unknown method; known: melnikov, exact, both, simulation, existence");
    threads_ = threads_flag(threads_text_, 0);
    const auto lambdas = analyses::parse_value_range(lambda_text_, "--lambda-over-l");
    const auto steepness = analyses::parse_value_range(steepness_text_, "--steepness");
    // The errors quote the flag's text as typed; of a range, also the value that is wrong.
    const auto as_typed = [](const std::string& text, const analyses::ValueRange& range,
                             const auto& check) {
      for (double v : range.values) {
        try {
          check(v);
        } catch (const cont::InputError& e) {
          throw cont::InputError(
              e.source(), text,
              range.is_range ? "value " + e.key() + ": " + e.reason() : e.reason());
        }
      }
    };
    as_typed(lambda_text_, lambdas,
             [](double r) { analyses::check_lambda_over_l(r, "--lambda-over-l"); });
    as_typed(steepness_text_, steepness,
             [&](double s) { analyses::check_steepness(s, "--steepness", steepness.size() > 1); });
    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());

    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);
    const bool single = lambdas.size() == 1 && steepness.size() == 1;

    nlohmann::json meta = analyses::run_metadata("surf-riding", invocation.arguments);
    meta["inputs"] = {{"ship", ship.name()},
                      {"ship_source", ship.source()},
                      {"length_m", ship.length()},
                      {"method", method_},
                      {"lambda_over_l", lambda_text_},
                      {"steepness", steepness_text_},
                      {"cases", lambdas.size() * steepness.size()}};
    const double setup_s = clock.seconds();
    int code = kExitOk;
    if (method_ == "melnikov")
      code = run_melnikov(invocation, ship, lambdas, steepness, single, out.get(), meta, clock,
                          setup_s);
    else if (method_ == "existence")
      code = run_existence(invocation, ship, lambdas, steepness, single, out.get(), meta, clock,
                           setup_s);
    else
      code =
          run_exact(invocation, ship, lambdas, steepness, single, out.get(), meta, clock, setup_s);
    // After success only: an error stays the one line on stderr.
    if (code == kExitOk) warn_breaking(invocation, steepness);
    return code;
  }

 private:
  // A grid may reach past the breaking limit (the SGISC grid ends at 0.15): say so, once.
  static void warn_breaking(const Invocation& invocation, const analyses::ValueRange& steepness) {
    const auto breaking =
        std::count_if(steepness.values.begin(), steepness.values.end(), analyses::is_breaking);
    if (breaking == 0) return;
    invocation.err << "capsize: warning: --steepness: " << breaking << " of " << steepness.size()
                   << " values are at or above the breaking limit H/lambda = 1/7; their cases "
                      "are computed as the SGISC grid prescribes and flagged breaking = 1\n";
  }

  static std::vector<double> breaking_flags(const analyses::GridTable& table) {
    std::vector<double> flags;
    flags.reserve(table.cells());
    for (std::size_t i = 0; i < table.first.size(); ++i)
      for (double s : table.second) flags.push_back(analyses::is_breaking(s) ? 1.0 : 0.0);
    return flags;
  }

  static nlohmann::json threshold_json(const ship::Ship& ship,
                                       const analyses::MelnikovThreshold& t) {
    return {{"ship", ship.name()},
            {"method", "melnikov"},
            {"fn_cr", t.fn_cr},
            {"n_cr", t.n_cr},
            {"u_cr", t.u_cr},
            {"celerity", t.celerity},
            {"surge_force_amplitude", t.surge_force_amplitude},
            {"lambda_over_l", t.lambda_over_l},
            {"steepness", t.steepness}};
  }

  int run_melnikov(const Invocation& invocation, const ship::Ship& ship,
                   const analyses::ValueRange& lambdas, const analyses::ValueRange& steepness,
                   bool single, analyses::OutputDirectory* out, nlohmann::json& meta,
                   const analyses::Stopwatch& clock, double setup_s) {
    analyses::MelnikovGrid grid;
    if (single) {
      const auto wave =
          ship::RegularWave::from_ratios(ship.length(), lambdas.front(), steepness.front());
      grid.lambda_over_l = lambdas.values;
      grid.steepness = steepness.values;
      grid.cases = {analyses::melnikov_surf_riding_threshold(ship, wave)};
    } else {
      grid = analyses::melnikov_surf_riding_grid(ship, lambdas.values, steepness.values);
    }
    const double compute_s = clock.seconds() - setup_s;

    analyses::GridTable table{"lambda_over_l", "steepness", grid.lambda_over_l, grid.steepness, {}};
    const auto field = [&](auto member) {
      std::vector<double> v;
      v.reserve(grid.cases.size());
      for (const auto& c : grid.cases) v.push_back(c.*member);
      return v;
    };
    using T = analyses::MelnikovThreshold;
    table.add_field("celerity", field(&T::celerity));
    table.add_field("surge_force_amplitude", field(&T::surge_force_amplitude));
    table.add_field("orbit_amplitude", field(&T::orbit_amplitude));
    table.add_field("n_cr", field(&T::n_cr));
    table.add_field("u_cr", field(&T::u_cr));
    table.add_field("fn_cr", field(&T::fn_cr));
    table.add_field("breaking", breaking_flags(table));

    if (out) {
      meta["settings"] = {{"formula", "Melnikov, SGISC Level 2 (MSC.1/Circ.1627 2.6)"},
                          {"orbit_means", "exact moments of cos^j(y/2)"},
                          {"n_cr", "closed-form root of the Melnikov quadratic"},
                          {"u_cr", "safeguarded Newton on T(u; n_cr) = R(u) to 4 ulp"}};
      meta["results"] = {{"failures", grid.failures},
                         {"fn_cr_min", min_of(table, "fn_cr")},
                         {"fn_cr_max", max_of(table, "fn_cr")}};
      meta["units"] = {{"celerity", "m/s"},
                       {"surge_force_amplitude", "N"},
                       {"orbit_amplitude", "m/s"},
                       {"n_cr", "1/s"},
                       {"u_cr", "m/s"},
                       {"fn_cr", "-"}};
      write_grid_outputs(invocation, *out, table, meta, single, clock, setup_s, compute_s);
    }

    if (output_.json) {
      print_json(invocation.out, single ? threshold_json(ship, grid.cases.front())
                                        : grid_result_json(ship, "melnikov", table, grid.failures));
    } else if (single) {
      const auto& t = grid.cases.front();
      std::ostringstream os;
      os << std::setprecision(6) << ship.name() << ", lambda/L = " << t.lambda_over_l
         << ", H/lambda = " << t.steepness << " (Melnikov, SGISC Level 2)\n"
         << "  critical nominal Froude number  Fn_cr = " << t.fn_cr << '\n'
         << "  critical propeller rate          n_cr = " << t.n_cr << " 1/s (" << 60.0 * t.n_cr
         << " rpm)\n"
         << "  calm-water speed at n_cr         u_cr = " << t.u_cr << " m/s\n"
         << "  wave celerity                       c = " << t.celerity << " m/s (Fn "
         << t.celerity / std::sqrt(ship::kGravity * ship.length()) << ")\n"
         << "  surge force amplitude               f = " << t.surge_force_amplitude << " N\n";
      invocation.out << os.str();
    } else {
      print_grid_summary(invocation.out, ship, table, "fn_cr", grid.failures, out);
    }
    if (grid.failures == 0) return kExitOk;
    // Exit 3, keeping what was computed: the cases without a threshold are NaN in the output.
    print_error(invocation.err,
                "Melnikov surf-riding threshold failed: " + std::to_string(grid.failures) + " of " +
                    std::to_string(grid.cases.size()) +
                    " wave cases have no positive critical propeller rate "
                    "(NaN in the results)");
    return kExitNumericalError;
  }

  ThresholdCase exact_case(const ship::Ship& ship, double r, double s) const {
    const auto wave = ship::RegularWave::from_ratios(ship.length(), r, s);
    ThresholdCase c;
    c.lambda_over_l = r;
    c.steepness = s;
    c.celerity = wave.celerity();
    if (method_ == "simulation") {
      const auto t = analyses::simulated_surf_riding_threshold(ship, wave);
      c.surge_force_amplitude = t.surge_force_amplitude;
      c.fn_existence = t.fn_existence;
      c.fn_cr_exact = t.fn_cr;
      c.bracket_lo = t.bracket_lo;
      c.bracket_hi = t.bracket_hi;
      c.n_cr = t.n_cr;
      c.u_cr = t.u_cr;
      c.fate_lo = t.outcome_lo;
      c.fate_hi = t.outcome_hi;
      c.evaluations = t.simulations;
    } else {
      c = from_exact(analyses::exact_surf_riding_threshold(ship, wave));
    }
    return c;
  }

  static ThresholdCase from_exact(const analyses::ExactThreshold& t) {
    ThresholdCase c;
    c.lambda_over_l = t.lambda_over_l;
    c.steepness = t.steepness;
    c.celerity = t.celerity;
    c.surge_force_amplitude = t.surge_force_amplitude;
    c.fn_existence = t.fn_existence;
    c.fn_cr_exact = t.fn_cr;
    c.bracket_lo = t.bracket_lo;
    c.bracket_hi = t.bracket_hi;
    c.n_cr = t.n_cr;
    c.u_cr = t.u_cr;
    c.fate_lo = t.fate_lo;
    c.fate_hi = t.fate_hi;
    c.evaluations = t.manifolds;
    return c;
  }

  // --checkpoint: what identifies the run, and one lambda/L line as a record (every field of
  // ThresholdCase, doubles exactly).
  nlohmann::json checkpoint_identity(const ship::Ship& ship, const analyses::ValueRange& lambdas,
                                     const analyses::ValueRange& steepness) const {
    // The ship file's contents, not only its path: an edited file is another run.
    std::uint64_t fingerprint = 14695981039346656037ull;  // FNV-1a, 64 bit
    if (std::filesystem::is_regular_file(ship.source()))  // not for a built-in ship
      for (char ch : cont::read_input_file(ship.source(), ship.source(), "ship"))
        fingerprint = (fingerprint ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
    return {{"command", "surf-riding"},
            {"ship", ship.name()},
            {"ship_file_fnv1a", fingerprint},
            {"ship_source", ship.source()},
            {"method", method_},
            {"version", analyses::version()},
            {"lambda_over_l", lambdas.values},
            {"steepness", steepness.values}};
  }

  static nlohmann::json line_json(const ThresholdLine& line) {
    using analyses::Checkpoint;
    nlohmann::json cases = nlohmann::json::array();
    for (const ThresholdCase& c : line.cases)
      cases.push_back({Checkpoint::number(c.lambda_over_l), Checkpoint::number(c.steepness),
                       Checkpoint::number(c.celerity), Checkpoint::number(c.surge_force_amplitude),
                       Checkpoint::number(c.fn_existence), Checkpoint::number(c.fn_cr_exact),
                       Checkpoint::number(c.bracket_lo), Checkpoint::number(c.bracket_hi),
                       Checkpoint::number(c.n_cr), Checkpoint::number(c.u_cr), c.fate_lo, c.fate_hi,
                       c.evaluations});
    return {{"cases", cases}, {"failures", line.failures}, {"first_failure", line.first_failure}};
  }

  // Every field is read by type (a wrong one is an InputError naming the line and the key).
  static ThresholdLine line_from_json(const analyses::CheckpointValue& j, std::size_t size) {
    ThresholdLine line;
    const analyses::CheckpointValue cases = j["cases"];
    if (cases.size() != size)
      cases.reject("has " + std::to_string(cases.size()) + " cases, the grid " +
                   std::to_string(size) + " steepnesses per lambda/L");
    for (std::size_t i = 0; i < size; ++i) {
      const analyses::CheckpointValue a = cases[i];
      if (a.size() != 13) a.reject("has " + std::to_string(a.size()) + " fields, not 13");
      ThresholdCase c;
      double* fields[] = {&c.lambda_over_l, &c.steepness,   &c.celerity,   &c.surge_force_amplitude,
                          &c.fn_existence,  &c.fn_cr_exact, &c.bracket_lo, &c.bracket_hi,
                          &c.n_cr,          &c.u_cr};
      for (std::size_t k = 0; k < 10; ++k) *fields[k] = a[k].number();
      c.fate_lo = a[10].text();
      c.fate_hi = a[11].text();
      c.evaluations = a[12].integer();
      line.cases.push_back(std::move(c));
    }
    line.failures = j["failures"].count();
    line.first_failure = j["first_failure"].text();
    return line;
  }

  int run_exact(const Invocation& invocation, const ship::Ship& ship,
                const analyses::ValueRange& lambdas, const analyses::ValueRange& steepness,
                bool single, analyses::OutputDirectory* out, nlohmann::json& meta,
                const analyses::Stopwatch& clock, double setup_s) {
    const bool both = method_ == "both";
    // One lambda/L line per task, the lines on worker threads (--threads).
    std::vector<ThresholdLine> lines(lambdas.size());
    meta["inputs"]["threads"] = analyses::worker_threads(threads_, lambdas.size());
    std::unique_ptr<analyses::Checkpoint> checkpoint;
    std::size_t resumed = 0;
    if (!checkpoint_.empty() && !single) {
      checkpoint = std::make_unique<analyses::Checkpoint>(
          checkpoint_, checkpoint_identity(ship, lambdas, steepness),
          [&](std::size_t i, const analyses::CheckpointValue& record) {
            if (i >= lines.size())
              record.reject("task " + std::to_string(i) + " is beyond the " +
                            std::to_string(lines.size()) + " lambda/L lines of the grid");
            lines[i] = line_from_json(record, steepness.size());
            ++resumed;
          });
      checkpoint->report(invocation.err, resumed, lines.size(), "lambda/L lines");
      meta["inputs"]["checkpoint"] = checkpoint_;
      meta["inputs"]["resumed_lines"] = resumed;
    }
    {
      Progress progress(invocation.err, invocation.progress, "surf-riding " + method_,
                        lambdas.size() * steepness.size());
      std::mutex progress_mutex;
      std::size_t done = 0;
      const auto advance = [&] {
        const std::lock_guard lock(progress_mutex);
        progress.update(++done);
      };
      std::vector<std::size_t> todo;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (checkpoint && checkpoint->completed().contains(i)) {
          done += steepness.size();
          progress.update(done);
        } else {
          todo.push_back(i);
        }
      }
      analyses::parallel_for(todo.size(), threads_, [&](std::size_t task) {
        const std::size_t i = todo[task];
        const double r = lambdas.values[i];
        ThresholdLine& result = lines[i];
        // A grid line of the exact method: the first steepness bracketed and solved, the
        // others by continuation of the connecting orbit in the steepness (exact_threshold.hpp);
        // a case the continuation misses is solved on its own below.
        std::vector<analyses::ExactThreshold> line;
        if (method_ != "simulation" && steepness.size() > 1) {
          try {
            line = analyses::exact_surf_riding_line(ship, r, steepness.values);
          } catch (const cont::NumericalError&) {
            line.clear();
          }
        }
        for (std::size_t js = 0; js < steepness.size(); ++js) {
          const double s = steepness.values[js];
          if (js < line.size() && std::isfinite(line[js].fn_cr)) {
            result.cases.push_back(from_exact(line[js]));
            advance();
            continue;
          }
          try {
            result.cases.push_back(exact_case(ship, r, s));
          } catch (const cont::NumericalError& e) {
            if (single) throw;
            // A grid keeps going: this case is NaN in the output, counted, and exit code 3.
            ThresholdCase c;
            c.lambda_over_l = r;
            c.steepness = s;
            result.cases.push_back(c);
            if (result.first_failure.empty()) result.first_failure = e.what();
            ++result.failures;
          }
          advance();
        }
        if (checkpoint) checkpoint->record(i, line_json(result));
      });
    }
    std::vector<ThresholdCase> cases;
    cases.reserve(lambdas.size() * steepness.size());
    std::size_t failures = 0;
    std::string first_failure;
    for (ThresholdLine& line : lines) {
      cases.insert(cases.end(), line.cases.begin(), line.cases.end());
      failures += line.failures;
      if (first_failure.empty()) first_failure = line.first_failure;
    }
    if (both) {
      const auto grid = analyses::melnikov_surf_riding_grid(ship, lambdas.values, steepness.values);
      for (std::size_t i = 0; i < cases.size(); ++i) cases[i].fn_cr_melnikov = grid.cases[i].fn_cr;
    }
    const double compute_s = clock.seconds() - setup_s;

    analyses::GridTable table{"lambda_over_l", "steepness", lambdas.values, steepness.values, {}};
    const auto field = [&](auto member) {
      std::vector<double> v;
      for (const auto& c : cases) v.push_back(c.*member);
      return v;
    };
    using C = ThresholdCase;
    table.add_field("celerity", field(&C::celerity));
    table.add_field("surge_force_amplitude", field(&C::surge_force_amplitude));
    table.add_field("fn_existence", field(&C::fn_existence));
    table.add_field("n_cr_exact", field(&C::n_cr));
    table.add_field("u_cr_exact", field(&C::u_cr));
    table.add_field("fn_cr_exact", field(&C::fn_cr_exact));
    table.add_field("bracket_lo", field(&C::bracket_lo));
    table.add_field("bracket_hi", field(&C::bracket_hi));
    if (both) {
      table.add_field("fn_cr", field(&C::fn_cr_melnikov));
      std::vector<double> d;
      for (const auto& c : cases) d.push_back(c.fn_cr_exact - c.fn_cr_melnikov);
      table.add_field("difference", d);
    }
    table.add_field("breaking", breaking_flags(table));

    const auto case_json = [&](const C& c) {
      nlohmann::json j{{"ship", ship.name()},
                       {"method", method_},
                       {"fn_cr_exact", c.fn_cr_exact},
                       {"bracket", {c.bracket_lo, c.bracket_hi}},
                       {"fate_lo", c.fate_lo},
                       {"fate_hi", c.fate_hi},
                       {"n_cr", c.n_cr},
                       {"u_cr", c.u_cr},
                       {"fn_existence", c.fn_existence},
                       {"celerity", c.celerity},
                       {"surge_force_amplitude", c.surge_force_amplitude},
                       {"lambda_over_l", c.lambda_over_l},
                       {"steepness", c.steepness},
                       {method_ == "simulation" ? "simulations" : "manifolds", c.evaluations}};
      if (both) {
        j["fn_cr"] = c.fn_cr_melnikov;
        j["difference"] = c.fn_cr_exact - c.fn_cr_melnikov;
      }
      return j;
    };
    const std::string field_name = "fn_cr_exact";
    if (out) {
      meta["settings"] = {
          {"method", method_ == "simulation"
                         ? "bisection on time-domain simulations from an overtaken state (CVODES "
                           "Adams, rtol 1e-10), Fn tolerance 1e-6"
                         : "heteroclinic connection of the crest saddle to its copy one "
                           "wavelength on: bracket by the unstable manifold's fate (Fn "
                           "tolerance 1e-9), then collocation BVP with projection conditions"}};
      meta["results"] = {{"failures", failures},
                         {"fn_cr_exact_min", min_of(table, field_name)},
                         {"fn_cr_exact_max", max_of(table, field_name)}};
      if (single) meta["results"]["case"] = case_json(cases.front());
      meta["units"] = {{"celerity", "m/s"},   {"surge_force_amplitude", "N"}, {"n_cr_exact", "1/s"},
                       {"u_cr_exact", "m/s"}, {"fn_cr_exact", "-"},           {"bracket_lo", "-"},
                       {"bracket_hi", "-"},   {"fn_existence", "-"}};
      write_grid_outputs(invocation, *out, table, meta, single, clock, setup_s, compute_s,
                         both ? "plot_surf_riding_compare.py" : "plot_surf_riding.py");
    }
    if (output_.json) {
      print_json(invocation.out, single ? case_json(cases.front())
                                        : grid_result_json(ship, method_, table, failures));
    } else if (single) {
      const C& c = cases.front();
      std::ostringstream os;
      os << std::setprecision(10) << ship.name() << ", lambda/L = " << c.lambda_over_l
         << ", H/lambda = " << c.steepness
         << (method_ == "simulation" ? " (time-domain simulations, bisection)"
                                     : " (exact: heteroclinic connection)")
         << "\n"
         << "  critical nominal Froude number  Fn_cr = " << c.fn_cr_exact << "  bracket ["
         << c.bracket_lo << ", " << c.bracket_hi << "]\n"
         << "    below: " << c.fate_lo << "; above: " << c.fate_hi << '\n'
         << "  critical propeller rate          n_cr = " << c.n_cr << " 1/s\n"
         << "  calm-water speed at n_cr         u_cr = " << c.u_cr << " m/s\n";
      if (both)
        os << "  Melnikov (SGISC Level 2)        Fn_cr = " << c.fn_cr_melnikov
           << "  (exact - Melnikov = " << c.fn_cr_exact - c.fn_cr_melnikov << ")\n";
      invocation.out << os.str();
      if (out) invocation.out << "written to " << out->target().string() << '\n';
    } else {
      print_grid_summary(invocation.out, ship, table, field_name, failures, out);
    }
    if (failures == 0) return kExitOk;
    print_error(invocation.err, "surf-riding threshold (" + method_ + ") failed in " +
                                    std::to_string(failures) + " of " +
                                    std::to_string(cases.size()) +
                                    " wave cases (NaN in the results); first: " + first_failure);
    return kExitNumericalError;
  }

  int run_existence(const Invocation& invocation, const ship::Ship& ship,
                    const analyses::ValueRange& lambdas, const analyses::ValueRange& steepness,
                    bool single, analyses::OutputDirectory* out, nlohmann::json& meta,
                    const analyses::Stopwatch& clock, double setup_s) {
    const auto settings = analyses::surf_riding_continuation_settings();
    std::vector<analyses::SurfRidingExistence> cases;
    cases.reserve(lambdas.size() * steepness.size());
    std::size_t failures = 0;
    {
      Progress progress(invocation.err, invocation.progress, "surf-riding existence",
                        lambdas.size() * steepness.size());
      for (double r : lambdas.values)
        for (double s : steepness.values) {
          const auto wave = ship::RegularWave::from_ratios(ship.length(), r, s);
          try {
            cases.push_back(analyses::surf_riding_existence(ship, wave, settings));
          } catch (const cont::NumericalError&) {
            if (single) throw;
            // A grid keeps going: this case is NaN in the output, counted, and exit code 3.
            constexpr double nan = std::numeric_limits<double>::quiet_NaN();
            cases.push_back({nan, nan, nan, nan, nan, wave.celerity(), nan, r, s, {}});
            ++failures;
          }
          if (!single) cases.back().branch = {};  // keep only the numbers of a grid
          progress.update(cases.size());
        }
    }
    const double compute_s = clock.seconds() - setup_s;

    analyses::GridTable table{"lambda_over_l", "steepness", lambdas.values, steepness.values, {}};
    const auto field = [&](auto member) {
      std::vector<double> v;
      for (const auto& c : cases) v.push_back(c.*member);
      return v;
    };
    using E = analyses::SurfRidingExistence;
    table.add_field("celerity", field(&E::celerity));
    table.add_field("surge_force_amplitude", field(&E::surge_force_amplitude));
    table.add_field("n_existence", field(&E::n_existence));
    table.add_field("fn_existence", field(&E::fn_existence));
    table.add_field("fn_existence_closed_form", field(&E::fn_existence_closed_form));
    table.add_field("breaking", breaking_flags(table));

    const auto case_json = [&](const E& e) {
      return nlohmann::json{{"ship", ship.name()},
                            {"method", "existence"},
                            {"fn_existence", e.fn_existence},
                            {"n_existence", e.n_existence},
                            {"xi_over_lambda", e.xi_over_lambda},
                            {"fn_existence_closed_form", e.fn_existence_closed_form},
                            {"n_existence_closed_form", e.n_existence_closed_form},
                            {"celerity", e.celerity},
                            {"surge_force_amplitude", e.surge_force_amplitude},
                            {"lambda_over_l", e.lambda_over_l},
                            {"steepness", e.steepness},
                            {"fold_exists", !std::isnan(e.fn_existence)}};
    };

    if (out) {
      meta["settings"] = {{"formula",
                           "fold of the surge equilibria u = c, "
                           "sin(k xi) = (T(c; n) - R(c))/f, continued in Fn"},
                          {"continuation", settings_json(settings)}};
      meta["units"] = {{"celerity", "m/s"},
                       {"surge_force_amplitude", "N"},
                       {"n_existence", "1/s"},
                       {"fn_existence", "-"}};
      if (single) {
        const E& e = cases.front();
        meta["results"] = case_json(e);
        meta["timings_s"] = {{"setup", setup_s}, {"compute", compute_s}};
        if (e.branch.points.empty()) {  // no wave force: nothing to continue (existence.hpp)
          meta["outputs"] = {"metadata.json"};
          analyses::write_json(out->file("metadata.json"), meta);
          out->commit();
        } else {
          meta["branch"] = analyses::branch_json(e.branch);
          analyses::write_branch_csv(e.branch, out->file("branch.csv"));
          analyses::write_special_points_csv(e.branch, out->file("special_points.csv"));
          meta["outputs"] = {"branch.csv", "special_points.csv", "metadata.json"};
          std::ostringstream title;
          title << "Surf-riding equilibria of " << ship.name() << ", lambda/L = " << e.lambda_over_l
                << ", H/lambda = " << e.steepness << " (fold: Fn = " << std::setprecision(4)
                << e.fn_existence << ")";
          meta["plot"] = {{"x", e.branch.parameter_names.at(
                                    static_cast<std::size_t>(e.branch.free_parameters.front()))},
                          {"y", e.branch.state_names.front()},
                          {"x_label", "nominal Froude number Fn  [-]"},
                          {"y_label", "position on the wave xi_G/lambda  (0 trough, -0.5 crest)"},
                          {"title", title.str()}};
          analyses::write_json(out->file("metadata.json"), meta);
          analyses::PlotRunner plots(invocation.err);
          if (plots.run("plot_branch.py", {"--branch", out->file("branch.csv").string(),
                                           "--special", out->file("special_points.csv").string(),
                                           "--meta", out->file("metadata.json").string(), "--png",
                                           out->file("surf_riding_equilibria.png").string()}))
            meta["outputs"].push_back("surf_riding_equilibria.png");
          meta["timings_s"]["total"] = clock.seconds();
          analyses::write_json(out->file("metadata.json"), meta);
          out->commit();
        }
      } else {
        meta["results"] = {{"failures", failures},
                           {"fn_existence_min", min_of(table, "fn_existence")},
                           {"fn_existence_max", max_of(table, "fn_existence")}};
        write_grid_outputs(invocation, *out, table, meta, single, clock, setup_s, compute_s);
      }
    }

    if (output_.json) {
      print_json(invocation.out, single ? case_json(cases.front())
                                        : grid_result_json(ship, "existence", table, failures));
    } else if (single) {
      const E& e = cases.front();
      std::ostringstream os;
      os << std::setprecision(8) << ship.name() << ", lambda/L = " << e.lambda_over_l
         << ", H/lambda = " << e.steepness << " (existence of surf-riding equilibria)\n";
      if (std::isnan(e.fn_existence)) {
        os << "  no fold: surf-riding equilibria exist at every propeller rate, because the wave\n"
           << "  surge force f exceeds R(c) - T(c; 0) (the wave holds the ship even without "
              "thrust)\n";
      } else {
        os << "  fold (equilibria are born)  Fn = " << e.fn_existence << "  n = " << e.n_existence
           << " 1/s  at xi_G/lambda = " << e.xi_over_lambda << '\n'
           << "  closed form R(c) - T(c; n) = f: Fn = " << e.fn_existence_closed_form
           << "  n = " << e.n_existence_closed_form << " 1/s\n";
      }
      os << "  celerity c = " << e.celerity << " m/s (Fn "
         << e.celerity / std::sqrt(ship::kGravity * ship.length())
         << "), surge force amplitude f = " << e.surge_force_amplitude << " N\n";
      invocation.out << os.str();
      if (out) invocation.out << "written to " << out->target().string() << '\n';
    } else {
      print_grid_summary(invocation.out, ship, table, "fn_existence", failures, out);
    }
    if (failures == 0) return kExitOk;
    print_error(invocation.err, "surf-riding existence failed: the continuation found no fold in " +
                                    std::to_string(failures) + " of " +
                                    std::to_string(cases.size()) +
                                    " wave cases (NaN in the results)");
    return kExitNumericalError;
  }

  static nlohmann::json settings_json(const cont::EquilibriumSettings& s) {
    return {{"initial_step", s.arclength.initial_step},
            {"min_step", s.arclength.min_step},
            {"max_step", s.arclength.max_step},
            {"max_points", s.arclength.max_points},
            {"newton_residual_tolerance", s.arclength.newton.residual_tolerance},
            {"newton_step_tolerance", s.arclength.newton.step_tolerance}};
  }

  static const std::vector<double>& values_of(const analyses::GridTable& t,
                                              const std::string& name) {
    for (const auto& [n, v] : t.fields)
      if (n == name) return v;
    throw std::logic_error("no field " + name);
  }
  static double min_of(const analyses::GridTable& t, const std::string& name) {
    double m = std::numeric_limits<double>::infinity();
    for (double v : values_of(t, name))
      if (std::isfinite(v)) m = std::min(m, v);
    return m;
  }
  static double max_of(const analyses::GridTable& t, const std::string& name) {
    double m = -std::numeric_limits<double>::infinity();
    for (double v : values_of(t, name))
      if (std::isfinite(v)) m = std::max(m, v);
    return m;
  }

  static nlohmann::json grid_result_json(const ship::Ship& ship, const std::string& method,
                                         const analyses::GridTable& table, std::size_t failures) {
    nlohmann::json j = analyses::grid_json(table);
    j["ship"] = ship.name();
    j["method"] = method;
    j["failures"] = failures;
    return j;
  }

  void write_grid_outputs(const Invocation& invocation, analyses::OutputDirectory& out,
                          const analyses::GridTable& table, nlohmann::json& meta, bool single,
                          const analyses::Stopwatch& clock, double setup_s, double compute_s,
                          const char* script = "plot_surf_riding.py") {
    analyses::write_grid_csv(table, out.file(kGridCsv));
    meta["outputs"] = {kGridCsv, "metadata.json"};
    meta["timings_s"] = {{"setup", setup_s}, {"compute", compute_s}};
    analyses::write_json(out.file("metadata.json"), meta);
    if (!single) {  // a chart of one case says nothing
      analyses::PlotRunner plots(invocation.err);
      if (plots.run(script,
                    {"--csv", out.file(kGridCsv).string(), "--meta",
                     out.file("metadata.json").string(), "--png", out.file(kChartPng).string()}))
        meta["outputs"].push_back(kChartPng);
    }
    meta["timings_s"]["total"] = clock.seconds();
    analyses::write_json(out.file("metadata.json"), meta);
    out.commit();
  }

  static void print_grid_summary(std::ostream& os, const ship::Ship& ship,
                                 const analyses::GridTable& table, const std::string& field,
                                 std::size_t failures, const analyses::OutputDirectory* out) {
    os << std::setprecision(6) << ship.name() << ": " << table.cells() << " wave cases ("
       << table.first.size() << " lambda/L x " << table.second.size() << " H/lambda), " << field
       << " from " << min_of(table, field) << " to " << max_of(table, field);
    if (failures) os << "; " << failures << " cases without a threshold";
    os << '\n';
    if (out)
      os << "written to " << out->target().string() << '\n';
    else
      os << "use --out DIR for the CSV, JSON and chart, or --json for every value\n";
  }

  LoadingFlags loading_;
  std::string ship_, lambda_text_, steepness_text_, method_ = "melnikov";
  std::string threads_text_;
  int threads_ = 0;
  std::string checkpoint_;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_surf_riding_command() {
  return std::make_unique<SurfRidingCommand>();
}

}  // namespace capsize_cli
