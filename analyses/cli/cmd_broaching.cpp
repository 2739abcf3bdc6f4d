// capsize broaching SHIP --lambda-over-l R --steepness S --heading-deg CHI [--json]
//                   [--out DIR [--manifolds] [--max-time T]]
// capsize broaching SHIP --lambda-over-l R --steepness A:B:D | --heading-deg A:B:D [--out DIR]
//                   [--arclength]
// capsize broaching SHIP --lambda-over-l A[:B] --steepness S --heading-deg A[:B] --worst-case
//                   [--max-evaluations N] [--json] [--out DIR]
// The broaching threshold of the surge-sway-yaw-roll model (ship::FourDof with the smooth
// rudder limit; analyses/broaching/broaching_threshold.hpp): the nominal Froude number at which
// the unstable manifold of the crest-side surf-riding saddle connects to the same saddle one
// wavelength back (seed 002 sec. 4.4). Reported: the BVP value, the bracket certified by the
// manifold's fates on both sides, and the search range. --out DIR writes metadata.json and
// connecting_orbit.csv; with --manifolds also manifold_below.csv and manifold_above.csv (the
// overtaken branch 1e-4 in Fn below and above the threshold, grown to its final fate:
// periodic motion, surf-riding, broaching, capsize) and broaching_manifolds.png (the
// projections xi_G/lambda-u, chi-r and phi-p of seed 002 fig. 10).
// A range of headings or of steepnesses: the threshold along that line, the connecting orbit
// continued from the first condition (threshold_line.csv with --out).
// --worst-case: the course in [A, B] and the wavelength in [A, B] (a single value: fixed) with
// the lowest threshold, by NLopt on the continuation-based threshold
// (analyses/broaching/worst_case.hpp); --out DIR writes metadata.json and worst_case.csv (every
// evaluated condition).
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "analyses/broaching/averaged_overtaken_motion.hpp"
#include "analyses/broaching/broaching_threshold.hpp"
#include "analyses/broaching/overtaken_motion.hpp"
#include "analyses/broaching/worst_case.hpp"
#include "analyses/io/csv.hpp"
#include "analyses/io/manifold_writer.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/waves/breaking.hpp"

namespace capsize_cli {

namespace {

using ship::kDeg;

class BroachingCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Ship (built-in name or file)")->required();
    loading_.add_to(app);
    app.add_option("--lambda-over-l", lambda_over_l_, "Wavelength over L_bp, in [0.2, 10]")
        ->required();
    app.add_option("--steepness", steepness_, "Wave steepness H/lambda, in (0, 1/7)")->required();
    app.add_option("--heading-deg", heading_deg_, "Autopilot course chi_c [deg], + starboard")
        ->required();
    app.add_flag("--manifolds", manifolds_,
                 "With --out: the unstable manifold just below and just above the threshold");
    app.add_option("--max-time", max_time_, "Growth time of those manifolds [s] (default 3000)");
    app.add_option("--overtaken-fn", overtaken_fn_,
                   "With --out: the overtaken periodic motion from this Fn, continued in Fn to "
                   "the threshold, with its Floquet multipliers (overtaken_motion.csv)");
    model_flags_.add_to(app);
    app.add_flag("--arclength", arclength_,
                 "With a --steepness range A:B:D: the threshold curve in (H/lambda, Fn) by "
                 "pseudo-arclength (threshold_curve.csv), its Fn located at the range's values");
    app.add_flag("--worst-case", worst_case_,
                 "The course and wavelength (ranges A:B) with the lowest threshold (NLopt)");
    app.add_option("--max-evaluations", max_evaluations_,
                   "--worst-case: threshold evaluations allowed (default 60)");
    app.add_option("--certificate-radius", certificate_radius_,
                   "Single course off 0: certify the continued BVP by the manifolds at its Fn "
                   "+- R only (bracket 2R wide; default: refined to 1e-9)");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    if (worst_case_ && !certificate_radius_.empty())
      throw cont::InputError("--certificate-radius", certificate_radius_, "not with --worst-case");
    if (worst_case_) return run_worst_case(invocation);
    if (!max_evaluations_.empty())
      throw cont::InputError("--max-evaluations", max_evaluations_, "only with --worst-case");
    if (!certificate_radius_.empty() &&
        (heading_deg_.find(':') != std::string::npos || steepness_.find(':') != std::string::npos))
      throw cont::InputError("--certificate-radius", certificate_radius_,
                             "only for a single course and steepness");
    if (heading_deg_.find(':') != std::string::npos || steepness_.find(':') != std::string::npos)
      return run_line(invocation);
    if (arclength_)
      throw cont::InputError("--arclength", "", "needs a range of --steepness (A:B:D)");
    analyses::Stopwatch clock;
    const double lambda_over_l = lambda_over_l_flag(lambda_over_l_);
    const double steepness = steepness_flag(steepness_);
    const double heading_deg = analyses::parse_number(heading_deg_, "--heading-deg");
    if (!(std::abs(heading_deg) < 90.0))
      throw cont::InputError("--heading-deg", heading_deg_,
                             "must be within (-90, 90): surf-riding needs a following sea");
    if (manifolds_ && !output_.writes_files())
      throw cont::InputError("--manifolds", "", "needs --out DIR (the manifolds are files)");
    if (!overtaken_fn_.empty() && !output_.writes_files())
      throw cont::InputError("--overtaken-fn", overtaken_fn_, "needs --out DIR");
    const double max_time = max_time_.empty() ? 3000.0 : positive_number(max_time_, "--max-time");
    if (!max_time_.empty() && !manifolds_)
      throw cont::InputError("--max-time", max_time_, "only with --manifolds");
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    ship::FourDofOptions options;
    options.lambda_over_l = lambda_over_l;
    model_flags_.apply(steepness, options);
    const ship::FourDof model(ship, options);
    const double course = heading_deg * kDeg;
    analyses::BroachingSettings settings;
    if (!certificate_radius_.empty()) {
      settings.certificate_radius = positive_number(certificate_radius_, "--certificate-radius");
      if (!(settings.certificate_radius <= 0.5 * settings.bvp_tolerance))
        throw cont::InputError("--certificate-radius", certificate_radius_,
                               "must be <= 5e-7 (half the BVP's tolerance against the bracket)");
    }
    const analyses::BroachingThreshold t =
        analyses::broaching_threshold(model, course, steepness, settings);
    std::optional<analyses::OvertakenMotion> overtaken;
    std::optional<cont::AveragedRotation> averaged;
    std::string averaged_failure;
    double overtaken_fn = 0.0;
    if (!overtaken_fn_.empty()) {
      overtaken_fn = positive_number(overtaken_fn_, "--overtaken-fn");
      if (!(overtaken_fn < t.fn_cr))
        throw cont::InputError("--overtaken-fn", overtaken_fn_,
                               "must lie below the threshold Fn " + std::to_string(t.fn_cr));
      overtaken = analyses::overtaken_motion(model, overtaken_fn, course, steepness, t.fn_cr);
      try {
        averaged = analyses::averaged_overtaken_motion(model, overtaken_fn, course, steepness);
      } catch (const cont::NumericalError& e) {
        averaged_failure = e.what();  // the exact orbit stands; say why the estimate is missing
      }
    }
    const double compute_s = clock.seconds();

    const nlohmann::json inputs{{"ship", ship.name()},    {"forces", model_flags_.describe()},
                                {"model", model.name()},  {"lambda_over_l", lambda_over_l},
                                {"steepness", steepness}, {"heading_deg", heading_deg}};
    nlohmann::json results{
        {"fn_cr", t.fn_cr},
        {"bracket", {t.bracket_lo, t.bracket_hi}},
        {"fate_below", t.fate_lo},
        {"fate_above", t.fate_hi},
        {"manifolds", t.manifolds},
        {"bvp", t.bvp},
        {"bvp_bracket_distance", t.bvp_bracket_distance},
        {"truncation_time", t.truncation_time},
        {"fn_existence",
         std::isfinite(t.fn_existence) ? nlohmann::json(t.fn_existence) : nlohmann::json()},
        {"fn_celerity", t.fn_celerity},
        {"celerity", model.celerity()},
        {"seconds", compute_s}};
    if (!t.bvp) results["bvp_failure"] = t.bvp_failure;
    if (overtaken) {
      results["overtaken"] = {{"fn", overtaken_fn},
                              {"period", overtaken->start.period},
                              {"start", overtaken->start_method},
                              {"unstable_multipliers", overtaken->start.floquet.unstable}};
      if (averaged)
        results["overtaken_averaged"] = {{"period", averaged->period()},
                                         {"mean_u", averaged->mean[ship::FourDof::kSurge]},
                                         {"dominant_multiplier", averaged->dominant_multiplier()}};
      else
        results["overtaken_averaged"] = {{"failure", averaged_failure}};
    }

    if (out) {
      nlohmann::json meta = analyses::run_metadata("broaching", invocation.arguments);
      meta["inputs"] = inputs;
      meta["results"] = results;
      nlohmann::json files = nlohmann::json::array({"metadata.json"});
      const auto names = model.state_names();
      if (t.bvp) {
        analyses::write_connecting_orbit_csv(t.orbit, names, out->file("connecting_orbit.csv"));
        files.push_back("connecting_orbit.csv");
      }
      if (manifolds_) {
        nlohmann::json fates = nlohmann::json::object();
        for (const auto& [name, offset] :
             {std::pair<const char*, double>{"below", -1e-4}, {"above", 1e-4}}) {
          cont::Vec p = model.parameters().defaults();
          p[ship::FourDof::kFn] = t.fn_cr + offset;
          p[ship::FourDof::kCourse] = course;
          p[ship::FourDof::kSteepness] = steepness;
          const cont::Manifold w = analyses::broaching_manifold(model, p, {}, max_time, 0.0);
          const std::string file = std::string("manifold_") + name + ".csv";
          analyses::write_manifold_csv(w, names, out->file(file));
          files.push_back(file);
          const cont::ManifoldBranch& b = w.branches.front();
          fates[name] = {{"fn", p[ship::FourDof::kFn]},
                         {"fate", b.fate_name},
                         {"t_end", b.end.t},
                         {"saddle", std::vector<double>(w.saddle.x.data(),
                                                        w.saddle.x.data() + w.saddle.x.size())}};
        }
        meta["manifolds"] = fates;
        analyses::write_json(out->file("metadata.json"), meta);
        analyses::PlotRunner plots(invocation.err);
        if (plots.run("plot_broaching.py", {"--dir", out->staging().string(), "--png",
                                            out->file("broaching_manifolds.png").string()}))
          files.push_back("broaching_manifolds.png");
        results["manifolds_grown"] = fates;
      }
      if (overtaken) {
        analyses::CsvWriter csv(out->file("overtaken_motion.csv"),
                                {"fn", "period", "max_abs_multiplier", "unstable_multipliers",
                                 "trivial_multiplier_error", "type"});
        for (std::size_t k = 0; k < overtaken->family.orbits.size(); ++k) {
          const cont::PeriodicOrbit& o = overtaken->family.orbits[k];
          double largest = 0.0;  // the largest non-trivial modulus
          bool skipped = false;
          for (const cont::Complex& m : o.floquet.values) {
            if (!skipped && std::abs(m - 1.0) <= std::max(1e-3, 10 * o.floquet.trivial_error)) {
              skipped = true;
              continue;
            }
            largest = std::max(largest, std::abs(m));
          }
          csv << o.parameters[ship::FourDof::kFn] << o.period << largest << o.floquet.unstable
              << o.floquet.trivial_error << cont::to_label(overtaken->family.points[k].type);
          csv.end_row();
        }
        csv.close();
        files.push_back("overtaken_motion.csv");
      }
      meta["outputs"] = files;
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }

    if (output_.json) {
      print_json(invocation.out, nlohmann::json{{"inputs", inputs}, {"results", results}});
    } else {
      std::ostringstream os;
      os << std::setprecision(10) << ship.name() << ", lambda/L " << number_text(lambda_over_l)
         << ", H/lambda " << number_text(steepness) << ", chi_c " << number_text(heading_deg)
         << " deg: broaching threshold Fn_cr = " << t.fn_cr << (t.bvp ? " (BVP)" : " (bracket)")
         << "\n  bracket [" << t.bracket_lo << ", " << t.bracket_hi << "] from " << t.manifolds
         << " manifolds: below " << t.fate_lo << ", above " << t.fate_hi << '\n';
      if (results.contains("manifolds_grown"))
        for (const auto& [name, f] : results["manifolds_grown"].items())
          os << "  manifold " << name << " (Fn " << f["fn"].get<double>()
             << "): " << f["fate"].get<std::string>() << " at t = " << f["t_end"].get<double>()
             << " s\n";
      if (overtaken) {
        const auto& f = overtaken->family;
        os << std::setprecision(8) << "  overtaken motion from Fn " << overtaken_fn << ": period "
           << overtaken->start.period << " s, " << overtaken->start.floquet.unstable
           << " unstable multipliers; " << f.orbits.size() << " orbits to Fn "
           << f.orbits.back().parameters[ship::FourDof::kFn] << " (period "
           << f.orbits.back().period << " s; " << f.stop_reason << ")";
        for (const auto& sp : f.special_points)
          if (sp.type != cont::PointType::Start && sp.type != cont::PointType::End)
            os << "; " << sp.label << " at Fn " << sp.point(f).p[ship::FourDof::kFn];
        os << '\n';
        if (averaged)
          os << "  averaged approximation at Fn " << overtaken_fn << ": period "
             << averaged->period() << " s, mean u " << averaged->mean[ship::FourDof::kSurge]
             << " m/s, largest non-trivial |multiplier| " << averaged->dominant_multiplier()
             << '\n';
        else
          os << "  averaged approximation at Fn " << overtaken_fn << ": not found ("
             << averaged_failure << ")\n";
      }
      if (out) os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    if (!t.bvp)
      invocation.err << "capsize: warning: the BVP did not give the threshold (" << t.bvp_failure
                     << "); Fn_cr is the bracket's estimate\n";
    return kExitOk;
  }

 private:
  // "A:B" (A <= B) or one number (A = B), for the ranges of --worst-case.
  static std::pair<double, double> interval(const std::string& text, const char* flag) {
    const auto colon = text.find(':');
    if (colon == std::string::npos) {
      const double v = analyses::parse_number(text, flag);
      return {v, v};
    }
    const double a = analyses::parse_number(text.substr(0, colon), flag);
    const double b = analyses::parse_number(text.substr(colon + 1), flag);
    if (!(a <= b)) throw cont::InputError(flag, text, "expected A:B with A <= B");
    return {a, b};
  }

  // A line of conditions (--heading-deg or --steepness a range A:B:D): the threshold at the
  // first, the connecting orbit continued through the others (broaching_threshold_line).
  int run_line(const Invocation& invocation) const {
    analyses::Stopwatch clock;
    if (manifolds_) throw cont::InputError("--manifolds", "", "only for one condition");
    const double lambda_over_l = lambda_over_l_flag(lambda_over_l_);
    const auto headings = analyses::parse_value_range(heading_deg_, "--heading-deg", 100000);
    const auto steepness = analyses::parse_value_range(steepness_, "--steepness", 100000);
    if (headings.size() > 1 && steepness.size() > 1)
      throw cont::InputError("--steepness", steepness_,
                             "a range only with one --heading-deg (one line of conditions)");
    if (arclength_ && headings.size() > 1)
      throw cont::InputError("--arclength", "", "traces the curve in the steepness, not heading");
    for (double h : headings.values)
      if (!(std::abs(h) < 90.0))
        throw cont::InputError("--heading-deg", heading_deg_,
                               "must be within (-90, 90): surf-riding needs a following sea");
    for (double v : steepness.values)
      if (!(v > 0.0 && v < ship::kBreakingSteepness))
        throw cont::InputError("--steepness", steepness_,
                               "must be in (0, 1/7) (1/7: the breaking limit of a regular wave)");
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);
    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    ship::FourDofOptions options;
    options.lambda_over_l = lambda_over_l;
    model_flags_.apply(
        steepness.size() == 1 ? steepness.values.front() : std::numeric_limits<double>::quiet_NaN(),
        options);
    const ship::FourDof model(ship, options);
    std::vector<double> courses;
    for (double h : headings.values) courses.push_back(h * kDeg);
    std::size_t failures = 0;
    std::vector<analyses::BroachingThreshold> line;
    std::optional<analyses::BroachingThresholdCurve> curve;
    if (arclength_) {
      if (steepness.size() < 2)
        throw cont::InputError("--arclength", "", "needs a range of --steepness");
      // Pseudo-arclength from the first steepness to the last; the range's values are located.
      const std::vector<double> at(steepness.values.begin() + 1, steepness.values.end());
      curve = analyses::broaching_threshold_curve(model, courses.front(), steepness.values.front(),
                                                  steepness.values.back(), at);
      line.push_back(curve->start);
      if (!curve->start.bvp)
        invocation.err << "capsize: warning: the curve starts from a connecting orbit "
                       << curve->start.bvp_bracket_distance
                       << " in Fn from its certifying bracket (" << curve->start.bvp_failure
                       << ")\n";
      for (std::size_t k = 0; k < curve->located_fn.size(); ++k) {
        analyses::BroachingThreshold t;
        t.course = courses.front();
        t.steepness = curve->located_steepness[k];
        t.fn_cr = curve->located_fn[k];
        t.bvp = true;
        line.push_back(t);
      }
      failures = steepness.size() - line.size();
    } else {
      line = analyses::broaching_threshold_line(model, courses, steepness.values, &failures);
    }
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& t : line)
      rows.push_back(
          {{"heading_deg", t.course / kDeg},
           {"steepness", t.steepness},
           {"fn_cr", std::isfinite(t.fn_cr) ? nlohmann::json(t.fn_cr) : nlohmann::json()},
           {"bvp", t.bvp}});
    const nlohmann::json inputs{{"ship", ship.name()},
                                {"forces", model_flags_.describe()},
                                {"lambda_over_l", lambda_over_l},
                                {"steepness", steepness_},
                                {"heading_deg", heading_deg_}};
    const nlohmann::json results{
        {"line", rows},
        {"first_bracket", {line.front().bracket_lo, line.front().bracket_hi}},
        {"failures", failures},
        {"method", curve ? "pseudo-arclength in (steepness, Fn)" : "natural continuation"},
        {"curve_stop", curve ? nlohmann::json(curve->stop_reason) : nlohmann::json()},
        {"seconds", clock.seconds()}};
    if (out) {
      analyses::CsvWriter csv(out->file("threshold_line.csv"),
                              {"heading_deg", "steepness", "fn_cr", "bvp"});
      for (const auto& t : line) {
        csv << t.course / kDeg << t.steepness << t.fn_cr << static_cast<int>(t.bvp);
        csv.end_row();
      }
      csv.close();
      nlohmann::json files = {"metadata.json", "threshold_line.csv"};
      if (curve) {
        analyses::CsvWriter traced(out->file("threshold_curve.csv"), {"steepness", "fn_cr"});
        for (std::size_t k = 0; k < curve->steepness.size(); ++k) {
          traced << curve->steepness[k] << curve->fn_cr[k];
          traced.end_row();
        }
        traced.close();
        files.push_back("threshold_curve.csv");
      }
      nlohmann::json meta = analyses::run_metadata("broaching", invocation.arguments);
      meta["inputs"] = inputs;
      meta["results"] = results;
      meta["outputs"] = files;
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (output_.json) {
      print_json(invocation.out, nlohmann::json{{"inputs", inputs}, {"results", results}});
    } else {
      std::ostringstream os;
      os << std::setprecision(10) << "heading_deg,steepness,fn_cr\n";
      for (const auto& t : line)
        os << t.course / kDeg << ',' << t.steepness << ',' << t.fn_cr << '\n';
      if (out) os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    if (failures == 0) return kExitOk;
    print_error(invocation.err, "broaching: the continuation failed at " +
                                    std::to_string(failures) +
                                    " conditions (NaN; the others are kept)");
    return kExitNumericalError;
  }

  int run_worst_case(const Invocation& invocation) const {
    analyses::Stopwatch clock;
    if (manifolds_) throw cont::InputError("--manifolds", "", "not with --worst-case");
    const auto [lambda_lo, lambda_hi] = interval(lambda_over_l_, "--lambda-over-l");
    if (!(lambda_lo > 0.0))
      throw cont::InputError("--lambda-over-l", lambda_over_l_, "must be > 0");
    const auto [heading_lo, heading_hi] = interval(heading_deg_, "--heading-deg");
    if (!(std::abs(heading_lo) < 90.0 && std::abs(heading_hi) < 90.0))
      throw cont::InputError("--heading-deg", heading_deg_,
                             "must be within (-90, 90): surf-riding needs a following sea");
    const double steepness = steepness_flag(steepness_);
    analyses::WorstCaseSettings settings;
    model_flags_.apply(steepness, settings.model);
    settings.course_min = heading_lo * kDeg;
    settings.course_max = heading_hi * kDeg;
    settings.lambda_min = lambda_lo;
    settings.lambda_max = lambda_hi;
    if (!max_evaluations_.empty())
      settings.max_evaluations =
          analyses::parse_integer(max_evaluations_, "--max-evaluations", 1, 100000);
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);
    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    const analyses::WorstCase w = analyses::worst_broaching_condition(ship, steepness, settings);
    const analyses::BroachingThreshold& t = w.threshold;
    const nlohmann::json inputs{{"ship", ship.name()},
                                {"forces", model_flags_.describe()},
                                {"lambda_over_l", {lambda_lo, lambda_hi}},
                                {"steepness", steepness},
                                {"heading_deg", {heading_lo, heading_hi}}};
    const nlohmann::json results{{"worst_heading_deg", w.course / kDeg},
                                 {"worst_lambda_over_l", w.lambda_over_l},
                                 {"fn_cr", t.fn_cr},
                                 {"bracket", {t.bracket_lo, t.bracket_hi}},
                                 {"bvp", t.bvp},
                                 {"optimiser", w.optimiser},
                                 {"stop_reason", w.stop_reason},
                                 {"evaluations", w.history.size()},
                                 {"seconds", clock.seconds()}};
    if (out) {
      analyses::CsvWriter csv(out->file("worst_case.csv"),
                              {"evaluation", "heading_deg", "lambda_over_l", "fn_cr", "failed"});
      for (std::size_t k = 0; k < w.history.size(); ++k) {
        const auto& e = w.history[k];
        csv << static_cast<int>(k + 1) << e.course / kDeg << e.lambda_over_l << e.fn_cr
            << static_cast<int>(e.failed);
        csv.end_row();
      }
      csv.close();
      nlohmann::json meta = analyses::run_metadata("broaching", invocation.arguments);
      meta["inputs"] = inputs;
      meta["results"] = results;
      meta["outputs"] = {"metadata.json", "worst_case.csv"};
      analyses::write_json(out->file("metadata.json"), meta);
      out->commit();
    }
    if (output_.json) {
      print_json(invocation.out, nlohmann::json{{"inputs", inputs}, {"results", results}});
    } else {
      std::ostringstream os;
      os << std::setprecision(10) << ship.name() << ", H/lambda " << number_text(steepness)
         << ": worst case chi_c " << w.course / kDeg << " deg, lambda/L " << w.lambda_over_l
         << ": broaching threshold Fn_cr = " << t.fn_cr << " (bracket [" << t.bracket_lo << ", "
         << t.bracket_hi << "]); " << w.optimiser << ", " << w.history.size() << " evaluations, "
         << w.stop_reason << '\n';
      if (out) os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    return kExitOk;
  }

  std::string certificate_radius_;
  LoadingFlags loading_;
  std::string ship_, lambda_over_l_, steepness_, heading_deg_, max_time_, max_evaluations_,
      overtaken_fn_;
  bool manifolds_ = false, worst_case_ = false, arclength_ = false;
  FourDofModelFlags model_flags_;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_broaching_command() {
  return std::make_unique<BroachingCommand>();
}

}  // namespace capsize_cli
