// capsize hydro SHIP [--fn F] [--omega-nd A:B:D] [--strips N] [--sections close-fit|lewis]
//                    [--segments N] [--json] [--out DIR]
// Strip theory of the ship's hull (libship/hydro): 2-D added mass and damping of its sections by
// Frank's close-fit method on the offsets (default) or by the Ursell-Tasai multipoles on their
// Lewis forms (--sections lewis: fast, no irregular frequencies, the shape approximated), the
// global coefficients with the forward-speed terms of Salvesen,
// Tuck & Faltinsen, and the heave and pitch response in head and following seas, against the
// nondimensional frequency omega sqrt(L/g). --out DIR writes sections.csv, global.csv, rao.csv,
// metadata.json and hydro.png. Frequencies where a section is near an irregular frequency of
// the close-fit method (frank_close_fit.hpp), or with Lewis sections where the multipoles did
// not converge, are counted and named in a warning.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "analyses/io/csv.hpp"
#include "analyses/io/metadata.hpp"
#include "analyses/io/output_directory.hpp"
#include "analyses/io/plot_runner.hpp"
#include "analyses/io/value_range.hpp"
#include "command.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/hydro/strip_theory.hpp"

namespace capsize_cli {

namespace {

using ship::kPi;
// A section is flagged near an irregular frequency when its pressure damping departs from its
// radiated-energy damping by more than this (away from them: below 2 % with 12 segments).
constexpr double kIrregularMismatch = 0.05;

class HydroCommand : public Command {
 public:
  void declare(CLI::App& app) override {
    app.add_option("SHIP", ship_, "Built-in ship name or ship file (TOML)")->required();
    loading_.add_to(app);
    app.add_option("--fn", fn_, "Froude number of the forward speed U / sqrt(g L)")
        ->default_val(0.0);
    app.add_option("--omega-nd", omega_text_,
                   "Encounter frequencies omega sqrt(L/g): a number or first:last:step")
        ->default_val("1:8:0.25");
    app.add_option("--strips", strips_, "Sections over the length")->default_val(20);
    app.add_option("--sections", sections_,
                   "Section coefficients: close-fit (Frank, on the offsets) or lewis (Ursell-Tasai "
                   "multipoles on the Lewis forms)")
        ->default_val("close-fit");
    app.add_option("--segments", segments_, "Close-fit segments per half section")->default_val(12);
    output_.declare(app);
  }

  int run(const Invocation& invocation) override {
    analyses::Stopwatch clock;
    if (!(fn_ >= 0.0 && fn_ < 1.0))
      throw cont::InputError("--fn", number_text(fn_), "must lie in [0, 1)");
    if (strips_ < 2 || strips_ > 200)
      throw cont::InputError("--strips", std::to_string(strips_), "must lie in 2..200");
    if (segments_ < 2 || segments_ > 200)
      throw cont::InputError("--segments", std::to_string(segments_), "must lie in 2..200");
    if (sections_ != "close-fit" && sections_ != "lewis")
      throw cont::InputError("--sections", sections_, "must be close-fit or lewis");
    const bool lewis = sections_ == "lewis";
    const auto omegas = analyses::parse_value_range(omega_text_, "--omega-nd");
    for (double w : omegas.values)
      if (!(w > 0.0))
        throw cont::InputError("--omega-nd", number_text(w), "frequencies must be positive");
    const ship::Ship ship = ship::load_ship(ship_, loading_.loading());
    std::unique_ptr<analyses::OutputDirectory> out;
    if (output_.writes_files()) out = std::make_unique<analyses::OutputDirectory>(output_.out_dir);

    ship::StripTheorySettings settings;
    settings.strips = strips_;
    settings.segments = segments_;
    settings.section.water_density = ship.water_density();
    settings.method = lewis ? ship::SectionMethod::lewis : ship::SectionMethod::close_fit;
    const ship::StripTheory strips(ship, settings);
    const double g = settings.section.gravity, L = ship.length();
    const double U = fn_ * std::sqrt(g * L), scale = std::sqrt(g / L);

    struct Row {
      double omega_nd;
      ship::GlobalCoefficients global;
      std::vector<ship::SectionHydrodynamics> sections;
    };
    std::vector<Row> rows;
    std::size_t flagged = 0;
    std::string first_flag;
    for (double wnd : omegas.values) {
      const double w = wnd * scale;
      Row r{wnd, strips.global(w, U), strips.sectional(w)};
      for (std::size_t i = 0; i < r.sections.size(); ++i) {
        if (strips.sections()[i].empty()) continue;
        if (r.sections[i].energy_mismatch(1) > kIrregularMismatch ||
            r.sections[i].energy_mismatch(0) > kIrregularMismatch) {
          ++flagged;
          if (first_flag.empty()) {
            std::ostringstream os;
            os << "x = " << number_text(strips.stations()[i])
               << " m, omega sqrt(L/g) = " << number_text(wnd);
            first_flag = os.str();
          }
        }
      }
      rows.push_back(std::move(r));
    }
    // Heave and pitch in head and following seas over the same range of wave frequencies.
    struct Rao {
      double omega_nd, lambda_over_l;
      ship::HeavePitchResponse head, following;
      bool following_ok;
    };
    std::vector<Rao> raos;
    for (double wnd : omegas.values) {
      const double w0 = wnd * scale, k = w0 * w0 / g;
      Rao r{wnd, 2 * kPi / k / L, strips.heave_pitch(w0, kPi, U), {}, true};
      try {
        r.following = strips.heave_pitch(w0, 0.0, U);
      } catch (const std::invalid_argument&) {
        r.following_ok = false;  // the ship runs at the wave speed: no encounter
      }
      raos.push_back(r);
    }
    const double compute_s = clock.seconds();

    nlohmann::json result = {{"ship", ship.name()},   {"fn", fn_},
                             {"strips", strips_},     {"sections", sections_},
                             {"segments", segments_}, {"irregular_frequency_flags", flagged}};
    const auto index = [](int j) { return std::to_string(j + 1); };
    nlohmann::json table = nlohmann::json::array();
    for (const Row& r : rows) {
      nlohmann::json e{{"omega_nd", r.omega_nd}};
      for (int j = 1; j < 6; ++j)
        for (int k = 1; k < 6; ++k) {
          if (r.global.added_mass(j, k) == 0.0 && r.global.damping(j, k) == 0.0) continue;
          e["A" + index(j) + index(k)] = r.global.added_mass(j, k);
          e["B" + index(j) + index(k)] = r.global.damping(j, k);
        }
      table.push_back(e);
    }
    result["global"] = table;
    if (out) write_outputs(invocation, *out, ship, strips, rows, raos, result, clock, compute_s);
    if (output_.json) {
      print_json(invocation.out, result);
    } else {
      std::ostringstream os;
      os << std::setprecision(4) << ship.name() << ": strip theory, " << strips_ << " strips x ";
      if (lewis)
        os << "Lewis sections (Ursell-Tasai multipoles)";
      else
        os << segments_ << " close-fit segments";
      os << ", Fn = " << fn_ << '\n'
         << "  omega sqrt(L/g)    A33/m   B33/(m omega)   A55/(m L^2)   |heave|/zeta (head)  "
            "|pitch|/(k zeta) (head)\n";
      const double m = ship.mass();
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& c = rows[i].global;
        const double w = rows[i].omega_nd * scale;
        os << "  " << std::setw(15) << rows[i].omega_nd << std::setw(9) << c.added_mass(2, 2) / m
           << std::setw(16) << c.damping(2, 2) / (m * w) << std::setw(14)
           << c.added_mass(4, 4) / (m * L * L) << std::setw(21) << std::abs(raos[i].head.heave)
           << std::setw(24) << std::abs(raos[i].head.pitch) / raos[i].head.wave_number << '\n';
      }
      if (out) os << "written to " << out->target().string() << '\n';
      invocation.out << os.str();
    }
    if (flagged > 0)
      invocation.err << "capsize: warning: " << flagged
                     << (lewis ? " section-frequency pairs did not converge in the multipoles "
                               : " section-frequency pairs are near an irregular frequency of the "
                                 "close-fit method ")
                     << "(damping from pressures and from radiated energy differ by more than "
                        "5 %); first at "
                     << first_flag << '\n';
    return kExitOk;
  }

 private:
  template <class Row, class Rao>
  void write_outputs(const Invocation& invocation, analyses::OutputDirectory& out,
                     const ship::Ship& ship, const ship::StripTheory& strips,
                     const std::vector<Row>& rows, const std::vector<Rao>& raos,
                     const nlohmann::json& result, const analyses::Stopwatch& clock,
                     double compute_s) {
    {
      analyses::CsvWriter csv(out.file("sections.csv"),
                              {"x", "omega_nd", "a22", "a24", "a44", "a33", "b22", "b24", "b44",
                               "b33", "energy_mismatch_sway", "energy_mismatch_heave"});
      for (const Row& r : rows)
        for (std::size_t i = 0; i < r.sections.size(); ++i) {
          const auto& s = r.sections[i];
          const bool dry = strips.sections()[i].empty();
          csv << strips.stations()[i] << r.omega_nd << s.added_mass(0, 0) << s.added_mass(0, 2)
              << s.added_mass(2, 2) << s.added_mass(1, 1) << s.damping(0, 0) << s.damping(0, 2)
              << s.damping(2, 2) << s.damping(1, 1) << (dry ? 0.0 : s.energy_mismatch(0))
              << (dry ? 0.0 : s.energy_mismatch(1));
          csv.end_row();
        }
      csv.close();
    }
    {
      std::vector<std::string> columns{"omega_nd", "omega"};
      const char* names[] = {"22", "24", "26", "44", "46", "62",
                             "64", "66", "33", "35", "53", "55"};
      for (const char* n : names) columns.push_back(std::string("A") + n);
      for (const char* n : names) columns.push_back(std::string("B") + n);
      analyses::CsvWriter csv(out.file("global.csv"), columns);
      const double scale = std::sqrt(9.80665 / ship.length());
      for (const Row& r : rows) {
        csv << r.omega_nd << r.omega_nd * scale;
        for (int pass = 0; pass < 2; ++pass)
          for (const char* n : names) {
            const int j = n[0] - '1', k = n[1] - '1';
            csv << (pass == 0 ? r.global.added_mass(j, k) : r.global.damping(j, k));
          }
        csv.end_row();
      }
      csv.close();
    }
    {
      analyses::CsvWriter csv(out.file("rao.csv"),
                              {"omega_nd", "lambda_over_l", "heave_head", "pitch_head",
                               "heave_following", "pitch_following"});
      for (const Rao& r : raos) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        csv << r.omega_nd << r.lambda_over_l << std::abs(r.head.heave)
            << std::abs(r.head.pitch) / r.head.wave_number
            << (r.following_ok ? std::abs(r.following.heave) : nan)
            << (r.following_ok ? std::abs(r.following.pitch) / r.following.wave_number : nan);
        csv.end_row();
      }
      csv.close();
    }
    nlohmann::json meta = analyses::run_metadata("hydro", invocation.arguments);
    meta["inputs"] = {{"ship", ship.name()}, {"ship_source", ship.source()}, {"fn", fn_}};
    meta["settings"] = {
        {"sections", sections_ == "lewis"
                         ? "Lewis forms (breadth, draught, area), Ursell-Tasai multipoles, deep "
                           "water"
                         : "Frank close-fit, deep water, constant sources on straight segments"},
        {"section_method", sections_},
        {"strip_theory", "Salvesen-Tuck-Faltinsen 1970, forward-speed terms, no transom terms"},
        {"excitation", "Froude-Krylov + diffraction by the Haskind relation per section"},
        {"strips", strips_},
        {"segments", segments_}};
    meta["results"] = result;
    meta["units"] = {{"a22, a33", "kg/m"},
                     {"a24", "kg m/m"},
                     {"a44", "kg m^2/m"},
                     {"A22, A33", "kg"},
                     {"A24, A26, A35", "kg m"},
                     {"A44, A55, A66", "kg m^2"},
                     {"heave", "m/m (|eta3|/zeta_a)"},
                     {"pitch", "-(|eta5|/(k zeta_a))"}};
    meta["outputs"] = {"sections.csv", "global.csv", "rao.csv", "metadata.json"};
    meta["timings_s"] = {{"compute", compute_s}};
    analyses::write_json(out.file("metadata.json"), meta);
    analyses::PlotRunner plots(invocation.err);
    if (plots.run("plot_hydro.py",
                  {"--global", out.file("global.csv").string(), "--rao",
                   out.file("rao.csv").string(), "--meta", out.file("metadata.json").string(),
                   "--png", out.file("hydro.png").string()}))
      meta["outputs"].push_back("hydro.png");
    meta["timings_s"]["total"] = clock.seconds();
    analyses::write_json(out.file("metadata.json"), meta);
    out.commit();
  }

  LoadingFlags loading_;
  std::string ship_, omega_text_ = "1:8:0.25", sections_ = "close-fit";
  double fn_ = 0.0;
  int strips_ = 20, segments_ = 12;
  OutputOptions output_;
};

}  // namespace

std::unique_ptr<Command> make_hydro_command() {
  return std::make_unique<HydroCommand>();
}

}  // namespace capsize_cli
