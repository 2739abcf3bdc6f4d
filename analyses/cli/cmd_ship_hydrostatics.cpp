// capsize ship hydrostatics SHIP [--lambda-over-l R --steepness S] [--heading-deg CHI]
//                          [--heel-max-deg A] [--heel-step-deg D] [--smith] [--json] [--out DIR]
// Calm-water hydrostatics of the ship (upright table over draughts, floating equilibrium, GM)
// and GZ curves with free sinkage and trim: in calm water and, with a wave, with the crest and
// the trough amidships, plus GM along the wave (libship/hydrostatics). --out DIR writes
// hydrostatics.csv, gz.csv, gm_wave.csv (with a wave), metadata.json and gz.png.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "analyses/io/csv.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/hydrostatics/intact_stability.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"
#include "ship/waves/breaking.hpp"

namespace capsize_cli {

namespace {

using ship::kDeg;

struct Curve {
  std::string name;  // calm, crest, trough
  double xi_g = 0.0;
  std::vector<ship::RightingLeverPoint> points;
  double gm = 0.0;
};

// Largest GZ, its heel, the angle of vanishing stability (NaN if the curve stays positive) and
// the areas under GZ to 30 and 40 deg (NaN if the curve stops short), from
// ship::righting_lever_properties.
struct CurveSummary {
  double gz_max = 0.0, heel_max = 0.0, vanishing = std::numeric_limits<double>::quiet_NaN();
  double area30 = std::numeric_limits<double>::quiet_NaN(), area40 = area30;
};

CurveSummary summarise(const std::vector<ship::RightingLeverPoint>& p, double gm) {
  const ship::RightingLeverProperties q = ship::righting_lever_properties(p, gm);
  CurveSummary s;
  s.gz_max = q.gz_max;
  s.heel_max = q.heel_of_gz_max;
  if (p.back().gz <= 0.0 || q.vanishing_angle < p.back().heel) s.vanishing = q.vanishing_angle;
  if (p.back().heel >= 30.0 * kDeg - 1e-12) s.area30 = q.area_to_30;
  if (p.back().heel >= 40.0 * kDeg - 1e-12) s.area40 = q.area_to_40;
  return s;
}

// The criteria's requirements at the ship's KG and its limiting KG, as JSON.
nlohmann::json criteria_json(const ship::Ship& s, const ship::ShipHydrostatics& hs,
                             const ship::RightingLeverProperties& gz,
                             ship::StabilityCriteria criteria) {
  const auto requirements = ship::stability_criterion(s, hs, criteria)(gz, hs.loading().kg);
  nlohmann::json list = nlohmann::json::array();
  bool met = true;
  for (const auto& r : requirements) {
    list.push_back(
        {{"clause", r.clause}, {"value", r.value}, {"minimum", r.minimum}, {"met", r.met()}});
    met = met && r.met();
  }
  nlohmann::json j{{"met", met}, {"requirements", list}};
  try {
    const ship::LimitingKg limit = ship::limiting_kg(s, hs, criteria);
    j["limiting_kg"] = limit.kg;
    j["limiting_gm"] = limit.gm0;
    j["governing"] = limit.governing;
  } catch (const cont::NumericalError& e) {
    j["limiting_kg"] = nullptr;
    j["limiting_kg_error"] = e.what();
  }
  if (criteria == ship::StabilityCriteria::ContainerShip) {
    const ship::FormFactorParticulars f = ship::form_factor_particulars(s, hs);
    j["form_factor"] = ship::container_form_factor(f, hs.loading().kg);
    j["form_factor_particulars"] = {{"draught", f.draught}, {"depth", f.depth},
                                    {"breadth", f.breadth}, {"length", f.length},
                                    {"block", f.block},     {"waterplane", f.waterplane}};
  }
  return j;
}

class ShipHydrostaticsCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Built-in ship name or ship file (TOML)")->required();
    loading_.add_to(app);
    app.add_option("--lambda-over-l", lambda_over_l_,
                   "Wavelength / L_bp of the wave (with --steepness)");
    app.add_option("--steepness", steepness_, "Wave steepness H/lambda (with --lambda-over-l)");
    app.add_option("--heading-deg", heading_deg_,
                   "Heading from the wave direction [deg], 0 following sea")
        ->default_val(0.0);
    app.add_option("--heel-max-deg", heel_max_deg_,
                   "Largest heel of the GZ curves [deg], at most 180")
        ->default_val(180.0);
    app.add_option("--heel-step-deg", heel_step_deg_, "Heel step of the GZ curves [deg]")
        ->default_val(2.5);
    app.add_option("--positions", positions_, "Wave positions for GM along the wave (with a wave)")
        ->default_val(40);
    app.add_flag("--smith", smith_,
                 "On the wave, integrate the Froude-Krylov pressure (Smith effect) instead of the "
                 "buoyancy of the volume below the wave profile");
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    check_flags();
    const ship::Ship s = ship::load_ship(ship_, loading_.loading());
    ship::EquilibriumOptions eq;
    eq.model = smith_ ? ship::RestoringModel::FroudeKrylov : ship::RestoringModel::Buoyancy;
    const ship::ShipHydrostatics hs(s, {}, eq);
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    // Upright table over even-keel draughts from 20 % of the draught to the depth (or 1.2 T).
    const double t_design = s.draught();
    const double t_top = std::min(s.depth(), 1.5 * t_design);
    std::vector<ship::UprightHydrostatics> table;
    for (int i = 0; i <= 24; ++i) {
      const double t = t_design * 0.2 + (t_top - 0.2 * t_design) * i / 24.0;
      table.push_back(ship::upright_hydrostatics(hs.integrator(), s.length(), t, t));
    }
    const ship::FloatingEquilibrium calm = hs.upright();
    const auto [d_aft, d_fore] = ship::draughts_of(hs.loading(), calm.attitude, s.length());
    const ship::UprightHydrostatics at_eq =
        ship::upright_hydrostatics(hs.integrator(), s.length(), d_aft, d_fore);

    std::vector<double> heels;
    const int steps = static_cast<int>(std::round(heel_max_deg_ / heel_step_deg_));
    for (int i = 0; i <= steps; ++i)
      heels.push_back(std::min(i * heel_step_deg_, heel_max_deg_) * kDeg);

    std::vector<Curve> curves;
    curves.push_back({"calm", 0.0, hs.righting_levers(heels), hs.metacentric_height()});
    const bool wave = lambda_over_l_ > 0.0;
    ship::RegularWave w{};
    std::vector<std::array<double, 4>> gm_wave;  // xi_G/lambda, GM, heave, trim
    if (wave) {
      w = ship::RegularWave::from_ratios(s.length(), lambda_over_l_, steepness_);
      const double chi = heading_deg_ * kDeg;
      for (const auto& [name, xi_mid] :
           {std::pair{"crest", 0.5 * w.length}, std::pair{"trough", 0.0}}) {
        const double xi_g = hs.xi_g_for_midship_at(xi_mid, chi);
        const ship::WaterSurface surface(w, xi_g, chi);
        curves.push_back(
            {name, xi_g, hs.righting_levers(heels, surface), hs.metacentric_height(surface)});
      }
      Progress progress(invocation.err, invocation.progress, "GM along the wave",
                        static_cast<std::size_t>(positions_));
      for (int j = 0; j < positions_; ++j) {
        const double p = static_cast<double>(j) / positions_;
        const ship::WaterSurface surface(w, p * w.length, chi);
        const ship::FloatingEquilibrium e = hs.upright(surface);
        gm_wave.push_back({p, hs.metacentric_height(surface), e.attitude.heave, e.attitude.trim});
        progress.update(static_cast<std::size_t>(j + 1));
      }
    }
    const double compute_s = clock.seconds();

    nlohmann::json result = result_json(s, hs, calm, d_aft, d_fore, at_eq, curves, w, wave);
    if (out) write_outputs(invocation, *out, s, table, curves, gm_wave, result, clock, compute_s);
    if (output_.json) {
      print_json(invocation.out, result);
    } else {
      print_summary(invocation.out, s, result, curves, wave);
      if (out) invocation.out << "written to " << out->target().string() << '\n';
    }
    return kExitOk;
  }

 private:
  void check_flags() const {
    const bool has_l = lambda_over_l_ != 0.0, has_s = steepness_ != 0.0;
    if (has_l != has_s)
      throw cont::InputError(has_l ? "--steepness" : "--lambda-over-l", "missing",
                             "a wave needs both --lambda-over-l and --steepness");
    if (has_l && !(lambda_over_l_ > 0.05 && lambda_over_l_ <= 20.0))
      throw cont::InputError("--lambda-over-l", number_text(lambda_over_l_),
                             "must lie in (0.05, 20]");
    if (has_s && !(steepness_ > 0.0 && steepness_ < ship::kBreakingSteepness))
      throw cont::InputError("--steepness", number_text(steepness_),
                             "must lie in (0, 1/7): H/lambda of a wave that does not break");
    if (!(heel_max_deg_ > 0.0 && heel_max_deg_ <= 180.0))
      throw cont::InputError("--heel-max-deg", number_text(heel_max_deg_), "must lie in (0, 180]");
    if (!(heel_step_deg_ >= 0.1 && heel_step_deg_ <= heel_max_deg_))
      throw cont::InputError("--heel-step-deg", number_text(heel_step_deg_),
                             "must lie in [0.1, --heel-max-deg]");
    if (!(std::abs(heading_deg_) <= 180.0))
      throw cont::InputError("--heading-deg", number_text(heading_deg_), "must lie in [-180, 180]");
    if (positions_ < 4 || positions_ > 360)
      throw cont::InputError("--positions", std::to_string(positions_), "must lie in [4, 360]");
    if (smith_ && !has_l)
      throw cont::InputError("--smith", "set", "needs a wave (--lambda-over-l, --steepness)");
  }

  nlohmann::json result_json(const ship::Ship& s, const ship::ShipHydrostatics& hs,
                             const ship::FloatingEquilibrium& calm, double d_aft, double d_fore,
                             const ship::UprightHydrostatics& u, const std::vector<Curve>& curves,
                             const ship::RegularWave& w, bool wave) const {
    nlohmann::json j{{"ship", s.name()},
                     {"source", s.source()},
                     {"mass", hs.loading().mass},
                     {"lcg", hs.loading().lcg},
                     {"kg", hs.loading().kg},
                     {"kg_from_gm", s.particulars().gm.has_value()},
                     {"equilibrium",
                      {{"draught_aft", d_aft},
                       {"draught_fore", d_fore},
                       {"trim_deg", calm.attitude.trim / kDeg},
                       {"kb", u.kb},
                       {"bm", u.bm_transverse},
                       {"km", u.km_transverse},
                       {"waterplane_area", u.waterplane_area},
                       {"lcf", u.lcf},
                       {"lcb", u.lcb}}}};
    for (const Curve& c : curves) {
      const CurveSummary m = summarise(c.points, c.gm);
      nlohmann::json cj{
          {"gm", c.gm},
          {"gz_max", m.gz_max},
          {"heel_at_gz_max_deg", m.heel_max / kDeg},
          {"vanishing_angle_deg",
           std::isnan(m.vanishing) ? nlohmann::json(nullptr) : nlohmann::json(m.vanishing / kDeg)},
          {"area_to_30_deg",
           std::isnan(m.area30) ? nlohmann::json(nullptr) : nlohmann::json(m.area30)},
          {"area_to_40_deg",
           std::isnan(m.area40) ? nlohmann::json(nullptr) : nlohmann::json(m.area40)}};
      if (c.name != "calm") cj["xi_g"] = c.xi_g;
      j["gz"][c.name] = cj;
    }
    // Criteria on the calm-water curve at 1-deg steps to 180 deg (the IS Code's grid need not be
    // the plotted one).
    std::vector<double> heels;
    for (int i = 0; i <= 180; ++i) heels.push_back(i * kDeg);
    const ship::RightingLeverProperties gz =
        ship::righting_lever_properties(hs.righting_levers(heels), curves.front().gm);
    j["intact_stability"] = {
        {"flooding_angle", "the angle of vanishing stability (no openings in the ship file)"},
        {"vanishing_angle_deg", gz.vanishing_angle / kDeg},
        {"general", criteria_json(s, hs, gz, ship::StabilityCriteria::General)},
        {"container_ship", criteria_json(s, hs, gz, ship::StabilityCriteria::ContainerShip)}};
    if (wave)
      j["wave"] = {{"lambda_over_l", lambda_over_l_},
                   {"steepness", steepness_},
                   {"length", w.length},
                   {"height", w.height},
                   {"heading_deg", heading_deg_},
                   {"pressure",
                    smith_ ? "froude-krylov (Smith effect)" : "buoyancy below the wave profile"}};
    return j;
  }

  void write_outputs(const Invocation& invocation, analyses::OutputDirectory& out,
                     const ship::Ship& s, const std::vector<ship::UprightHydrostatics>& table,
                     const std::vector<Curve>& curves,
                     const std::vector<std::array<double, 4>>& gm_wave,
                     const nlohmann::json& result, const analyses::Stopwatch& clock,
                     double compute_s) const {
    {
      analyses::CsvWriter csv(
          out.file("hydrostatics.csv"),
          {"draught", "volume", "displacement", "lcb", "kb", "waterplane_area", "lcf", "bm",
           "bm_longitudinal", "km", "tonnes_per_cm", "moment_to_trim_cm"});
      for (const auto& h : table) {
        csv << h.draught_aft << h.volume << h.displacement << h.lcb << h.kb << h.waterplane_area
            << h.lcf << h.bm_transverse << h.bm_longitudinal << h.km_transverse << h.tonnes_per_cm
            << h.moment_to_trim_cm;
        csv.end_row();
      }
      csv.close();
    }
    {
      std::vector<std::string> columns{"heel_deg"};
      for (const Curve& c : curves)
        for (const char* q : {"gz_", "heave_", "trim_deg_"}) columns.push_back(q + c.name);
      analyses::CsvWriter csv(out.file("gz.csv"), columns);
      for (std::size_t i = 0; i < curves.front().points.size(); ++i) {
        csv << curves.front().points[i].heel / kDeg;
        for (const Curve& c : curves)
          csv << c.points[i].gz << c.points[i].attitude.heave << c.points[i].attitude.trim / kDeg;
        csv.end_row();
      }
      csv.close();
    }
    nlohmann::json meta = analyses::run_metadata("ship hydrostatics", invocation.arguments);
    meta["inputs"] = {{"ship", s.name()},
                      {"ship_source", s.source()},
                      {"length_m", s.length()},
                      {"breadth_m", s.breadth()}};
    meta["settings"] = {
        {"gz", "free sinkage and trim at constant displacement (damped Newton)"},
        {"gm", "slope of GZ at zero heel, Richardson-extrapolated central differences"},
        {"sections", "Gauss-Legendre points per station interval: 3"}};
    meta["results"] = result;
    meta["outputs"] = {"hydrostatics.csv", "gz.csv", "metadata.json"};
    meta["units"] = {{"draught", "m"},
                     {"volume", "m^3"},
                     {"displacement", "kg"},
                     {"lcb", "m"},
                     {"kb", "m"},
                     {"waterplane_area", "m^2"},
                     {"lcf", "m"},
                     {"bm", "m"},
                     {"km", "m"},
                     {"tonnes_per_cm", "t/cm"},
                     {"moment_to_trim_cm", "t m/cm"},
                     {"gz", "m"},
                     {"heave", "m (depth of G below the calm-water plane)"},
                     {"trim_deg", "deg, + bow up"}};
    if (!gm_wave.empty()) {
      analyses::CsvWriter csv(out.file("gm_wave.csv"),
                              {"xi_over_lambda", "gm", "heave", "trim_deg"});
      for (const auto& r : gm_wave) {
        csv << r[0] << r[1] << r[2] << r[3] / kDeg;
        csv.end_row();
      }
      csv.close();
      meta["outputs"].push_back("gm_wave.csv");
    }
    meta["timings_s"] = {{"compute", compute_s}};
    analyses::write_json(out.file("metadata.json"), meta);
    analyses::PlotRunner plots(invocation.err);
    std::vector<std::string> args{"--gz",   out.file("gz.csv").string(),
                                  "--meta", out.file("metadata.json").string(),
                                  "--png",  out.file("gz.png").string()};
    if (!gm_wave.empty()) {
      args.push_back("--gm-wave");
      args.push_back(out.file("gm_wave.csv").string());
    }
    if (plots.run("plot_hydrostatics.py", args)) meta["outputs"].push_back("gz.png");
    meta["timings_s"]["total"] = clock.seconds();
    analyses::write_json(out.file("metadata.json"), meta);
    out.commit();
  }

  void print_summary(std::ostream& os, const ship::Ship& s, const nlohmann::json& r,
                     const std::vector<Curve>& curves, bool wave) const {
    const auto& e = r["equilibrium"];
    std::ostringstream o;
    o << std::fixed << std::setprecision(3) << s.name() << ": displacement "
      << r["mass"].get<double>() / 1000.0 << " t, LCG " << r["lcg"].get<double>() << " m, KG "
      << r["kg"].get<double>() << " m"
      << (r["kg_from_gm"].get<bool>() ? " (KM - the given GM)" : "") << "\n"
      << "  floating equilibrium in calm water: draught aft " << e["draught_aft"].get<double>()
      << " m, fore " << e["draught_fore"].get<double>() << " m (trim "
      << e["trim_deg"].get<double>() << " deg)\n"
      << "  KB " << e["kb"].get<double>() << " m, BM " << e["bm"].get<double>() << " m, KM "
      << e["km"].get<double>() << " m, waterplane " << e["waterplane_area"].get<double>()
      << " m^2, LCF " << e["lcf"].get<double>() << " m\n";
    if (wave)
      o << "  wave lambda/L = " << lambda_over_l_ << ", H/lambda = " << steepness_ << " (H "
        << r["wave"]["height"].get<double>() << " m), heading " << heading_deg_ << " deg; "
        << r["wave"]["pressure"].get<std::string>() << "\n";
    for (const Curve& c : curves) {
      const auto& g = r["gz"][c.name];
      o << "  " << std::left << std::setw(28)
        << (c.name == "calm" ? "calm water" : c.name + " amidships") << std::right << " GM "
        << std::setw(7) << g["gm"].get<double>() << " m   GZmax " << std::setw(6)
        << g["gz_max"].get<double>() << " m at " << std::setprecision(1)
        << g["heel_at_gz_max_deg"].get<double>() << " deg   vanishing ";
      if (g["vanishing_angle_deg"].is_null())
        o << "beyond the curve";
      else
        o << g["vanishing_angle_deg"].get<double>() << " deg";
      o << std::setprecision(3) << '\n';
    }
    for (const auto& [key, title] :
         {std::pair{"general", "IS Code 2008 A 2.2 (general criteria)"},
          std::pair{"container_ship", "IS Code 2008 B 2.3 (container ships > 100 m)"}}) {
      const auto& c = r["intact_stability"][key];
      o << "  " << title << ": " << (c["met"].get<bool>() ? "met" : "NOT met");
      if (c.contains("form_factor")) o << " (C = " << c["form_factor"].get<double>() << ")";
      if (c["limiting_kg"].is_null())
        o << "; limiting KG not found: " << c["limiting_kg_error"].get<std::string>() << '\n';
      else
        // Rounded down to the millimetre, so that --kg with the printed value meets the criteria.
        o << "; limiting KG " << std::floor(c["limiting_kg"].get<double>() * 1e3) / 1e3 << " m (GM "
          << std::ceil(c["limiting_gm"].get<double>() * 1e3) / 1e3 << " m), set by "
          << c["governing"].get<std::string>() << '\n';
    }
    os << o.str();
  }

  LoadingFlags loading_;
  std::string ship_;
  double lambda_over_l_ = 0.0, steepness_ = 0.0, heading_deg_ = 0.0;
  double heel_max_deg_ = 180.0, heel_step_deg_ = 2.5;
  int positions_ = 40;
  bool smith_ = false;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_ship_hydrostatics_command() {
  return std::make_unique<ShipHydrostaticsCommand>();
}

}  // namespace capsize_cli
