#include "common.hpp"

#include <cmath>
#include <ostream>

#include "analyses/io/csv.hpp"
#include "analyses/io/value_range.hpp"
#include "cont/core/errors.hpp"
#include "ship/models/four_dof.hpp"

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
                 "Write CSV, JSON metadata and PNG into this directory (replaced atomically)");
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
  const double v = analyses::parse_number(text, flag);
  if (!(v > 0.0) || !std::isfinite(v)) throw cont::InputError(flag, text, "must be finite and > 0");
  return v;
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

}  // namespace capsize_cli
