#include "common.hpp"

#include <cmath>
#include <ostream>
#include <tuple>

#include "analyses/io/csv.hpp"
#include "analyses/io/value_range.hpp"
#include "analyses/models/model_catalogue.hpp"
#include "analyses/surf_riding/wave_checks.hpp"
#include "cont/core/errors.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/waves/breaking.hpp"

namespace capsize_cli {

void print_error(std::ostream& err, std::string_view message) {
  std::string line;
  for (std::size_t i = 0; i < message.size(); ++i) {
    const char ch = message[i];
    if (ch == '\n' || ch == '\r') {
      while (i + 1 < message.size() && (message[i + 1] == '\n' || message[i + 1] == '\r')) ++i;
      if (i + 1 < message.size()) line += "; ";
    } else {
      line += ch;
    }
  }
  err << "capsize: error: " << line << '\n' << std::flush;
}

void print_json(std::ostream& out, const nlohmann::json& json) {
  out << json.dump(2) << '\n';
}

void OutputOptions::declare(CLI::App& app) {
  app.add_flag("--json", json, "Print the result as one JSON object on stdout");
  app.add_option("--out", out_dir,
                 "Write CSV, JSON metadata and PNG into this directory (replaced atomically)")
      ->check(CLI::Validator(
          [](std::string& dir) { return dir.empty() ? std::string("must name a directory") : ""; },
          "DIR"));
}

Progress::Progress(std::ostream& err, bool enabled, std::string label, std::size_t total)
    : err_(err), enabled_(enabled && total > 1), label_(std::move(label)), total_(total) {}

Progress::~Progress() {
  if (enabled_ && shown_percent_ <= 100) err_ << "\r\033[K" << std::flush;
}

void Progress::update(std::size_t done) {
  if (!enabled_) return;
  const std::size_t percent = total_ ? 100 * done / total_ : 100;
  if (percent == shown_percent_) return;
  shown_percent_ = percent;
  err_ << '\r' << label_ << ' ' << percent << " %" << std::flush;
}

std::string number_text(double v) {
  return analyses::format_number(v);
}

double positive_number(const std::string& text, const char* flag) {
  return analyses::parse_number_in(text, flag, cont::Interval::positive());
}

double lambda_over_l_flag(const std::string& text) {
  return analyses::parse_number_in(
      text, "--lambda-over-l",
      cont::Interval::closed(analyses::kMinLambdaOverL, analyses::kMaxLambdaOverL),
      "wavelength over L_bp");
}

double steepness_flag(const std::string& text, bool calm_allowed) {
  return analyses::parse_number_in(
      text, "--steepness", cont::Interval{0.0, ship::kBreakingSteepness, !calm_allowed, true},
      "wave steepness H/lambda; 1/7 = 0.1429 is the breaking limit of a regular wave");
}

int threads_flag(const std::string& text, int fallback) {
  return text.empty() ? fallback : analyses::parse_integer(text, "--threads", 0, 1024);
}

Eigen::VectorXd parameters_with_sets(const std::vector<std::string>& sets,
                                     const analyses::ModelInstance& instance) {
  const cont::Parameters& parameters = instance.field->parameters();
  cont::Vec p = parameters.defaults();
  std::vector<std::string> given(static_cast<std::size_t>(p.size()));  // the assignment of each
  for (const auto& assignment : sets) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
      throw cont::InputError("--set", assignment, "expected NAME=VALUE");
    const int i = parameters.index(assignment.substr(0, eq), "--set");
    std::string& first = given[static_cast<std::size_t>(i)];
    if (!first.empty())
      throw cont::InputError("--set", assignment,
                             assignment.substr(0, eq) + " is already set by --set " + first);
    first = assignment;
    p[i] = analyses::parse_number(assignment.substr(eq + 1), "--set");
    if (instance.check_parameter) instance.check_parameter(i, p[i]);
  }
  return p;
}

void FourDofModelFlags::add_to(CLI::App& app) {
  app.add_option("--restoring", restoring,
                 "4-DOF restoring: calm (calm-water GZ, the default) or wave (GZ varying along the "
                 "wave; its table takes some seconds)");
  app.add_flag("--wave-lift", wave_lift,
               "4-DOF: add the slender-body lift due to the wave particle velocity");
}

void FourDofModelFlags::apply(double steepness, ship::FourDofOptions& options) const {
  options.wave_particle_lift = wave_lift;
  if (restoring.empty() || restoring == "calm") return;
  if (restoring != "wave")
    throw cont::InputError("--restoring", restoring, "expected calm or wave");
  if (std::isnan(steepness))
    throw cont::InputError("--restoring", restoring,
                           "GZ on the wave needs a single --steepness (its reference height)");
  if (!(steepness > 0.0))
    throw cont::InputError("--restoring", restoring, "GZ on the wave needs --steepness > 0");
  options.restoring = ship::Restoring::OnTheWave;
  options.restoring_steepness = steepness;
}

nlohmann::json FourDofModelFlags::describe() const {
  return {{"restoring", restoring == "wave" ? "wave" : "calm"}, {"wave_particle_lift", wave_lift}};
}

void SeaFlags::add_to(CLI::App& app) {
  app.add_option("--spectrum", spectrum,
                 "Irregular long-crested sea: jonswap, pierson-moskowitz or bretschneider");
  app.add_option("--hs", hs, "Irregular sea: significant wave height H_s [m]");
  app.add_option("--tp", tp, "Irregular sea: peak period T_p [s] (JONSWAP)");
  app.add_option("--t1", t1, "Irregular sea: mean period T_1 [s] (Bretschneider)");
  app.add_option("--gamma", gamma, "Irregular sea: JONSWAP peak enhancement (default 3.3)");
  app.add_option("--components", components,
                 "Irregular sea: number of regular components (default 50)");
  app.add_option("--seed", seed, "Irregular sea: seed of the random phases (default 1)");
}

void SeaFlags::check_unused() const {
  if (given()) return;
  for (const auto& [flag, value] : {std::pair<const char*, const std::string*>{"--hs", &hs},
                                    {"--tp", &tp},
                                    {"--t1", &t1},
                                    {"--gamma", &gamma},
                                    {"--components", &components},
                                    {"--seed", &seed}})
    if (!value->empty()) throw cont::InputError(flag, *value, "only with --spectrum");
}

ship::WaveSpectrum SeaFlags::spectrum_model() const {
  if (!given()) {
    for (const auto& [flag, value] : {std::pair<const char*, const std::string*>{"--hs", &hs},
                                      {"--tp", &tp},
                                      {"--t1", &t1},
                                      {"--gamma", &gamma},
                                      {"--components", &components},
                                      {"--seed", &seed}})
      if (!value->empty()) throw cont::InputError(flag, *value, "only with --spectrum");
    throw cont::InputError("--spectrum", "", "is required for an irregular sea");
  }
  const auto positive = [](const std::string& text, const char* flag) {
    if (text.empty()) throw cont::InputError(flag, "", "is required with this --spectrum");
    return positive_number(text, flag);
  };
  const auto unused = [](const std::string& text, const char* flag, const char* why) {
    if (!text.empty()) throw cont::InputError(flag, text, why);
  };
  const double h = positive(hs, "--hs");
  if (spectrum == "jonswap") {
    unused(t1, "--t1", "not with JONSWAP (give --tp)");
    const double g = gamma.empty() ? 3.3 : positive(gamma, "--gamma");
    if (!(g >= 1.0 && g <= 10.0)) throw cont::InputError("--gamma", gamma, "must be in [1, 10]");
    const double t = positive(tp, "--tp");
    // Breaking limit of the sea state: H_s / lambda_p below 1/10 (steep seas are ~1/15).
    if (!(h / (ship::kGravity * t * t / (2.0 * ship::kPi)) < 0.1))
      throw cont::InputError("--hs", hs, "too steep for --tp " + tp + " (H_s / lambda_p >= 1/10)");
    return ship::WaveSpectrum::jonswap(h, t, g);
  }
  unused(gamma, "--gamma", "only with --spectrum jonswap");
  if (spectrum == "pierson-moskowitz") {
    unused(tp, "--tp", "not with Pierson-Moskowitz (its period follows from H_s)");
    unused(t1, "--t1", "not with Pierson-Moskowitz (its period follows from H_s)");
    return ship::WaveSpectrum::pierson_moskowitz(h);
  }
  if (spectrum == "bretschneider") {
    unused(tp, "--tp", "not with Bretschneider (give --t1)");
    return ship::WaveSpectrum::bretschneider(h, positive(t1, "--t1"));
  }
  throw cont::InputError("--spectrum", spectrum,
                         "expected jonswap, pierson-moskowitz or bretschneider");
}

ship::IrregularWaveOptions SeaFlags::wave_options() const {
  ship::IrregularWaveOptions o;
  o.components =
      components.empty()
          ? 50
          : static_cast<int>(analyses::parse_integer(components, "--components", 1, 2000));
  if (!seed.empty())
    o.seed = static_cast<std::uint64_t>(analyses::parse_integer(seed, "--seed", 0, 2'000'000'000));
  return o;
}

ship::LongCrestedSea SeaFlags::realisation(std::uint64_t s) const {
  ship::IrregularWaveOptions o = wave_options();
  o.seed = s;
  return ship::LongCrestedSea(spectrum_model(), o);
}

double SeaFlags::peak_wavelength() const {
  const double t = spectrum_model().peak_period();
  return ship::kGravity * t * t / (2.0 * ship::kPi);
}

nlohmann::json SeaFlags::describe() const {
  const ship::WaveSpectrum s = spectrum_model();
  const ship::IrregularWaveOptions o = wave_options();
  return {{"spectrum", s.name()},
          {"significant_height", s.significant_height()},
          {"peak_period", s.peak_period()},
          {"mean_period", s.mean_period()},
          {"gamma", s.gamma()},
          {"components", o.components},
          {"frequency_spacing", "equal energy"},
          {"seed", o.seed}};
}

void LoadingFlags::add_to(CLI::App& app) {
  app.add_option("--kg", kg,
                 "Load the ship with G this high above the keel [m] instead of the file's KG/GM");
  app.add_option("--gm", gm, "Load the ship at this metacentric height [m] instead of the file's");
}

ship::LoadingOverride LoadingFlags::loading() const {
  if (!kg.empty() && !gm.empty())
    throw cont::InputError("--kg", kg, "give either --kg or --gm, not both");
  ship::LoadingOverride out;
  for (const auto& [flag, text, target] :
       {std::tuple{"--kg", &kg, &out.kg}, std::tuple{"--gm", &gm, &out.gm}}) {
    if (text->empty()) continue;
    const double v = analyses::parse_number(*text, flag);
    if (!(v > 0.0 && v < 100.0)) throw cont::InputError(flag, *text, "must lie in (0, 100) m");
    *target = v;
  }
  return out;
}

}  // namespace capsize_cli
