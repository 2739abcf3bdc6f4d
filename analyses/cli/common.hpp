#pragma once
// Pieces every subcommand shares: exit codes, the one-line error, `--json` / `--out DIR`,
// progress on a terminal.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "ship/definition/ship_file.hpp"
#include "ship/math/constants.hpp"
#include "ship/waves/irregular_wave.hpp"

namespace ship {
struct FourDofOptions;
}
namespace analyses {
struct ModelInstance;
}

namespace capsize_cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitInputError = 2;
inline constexpr int kExitNumericalError = 3;

/// "capsize: error: <message>" as exactly one line (line breaks inside become "; ").
void print_error(std::ostream& err, std::string_view message);

/// The one JSON object of `--json`, on its own (indented) on stdout.
void print_json(std::ostream& out, const nlohmann::json& json);

/// `--json` and `--out DIR`, declared the same way by every analysis.
struct OutputOptions {
  bool json = false;
  std::string out_dir;

  void declare(CLI::App& app);
  bool writes_files() const { return !out_dir.empty(); }
};

/// A one-line progress counter on stderr, drawn only when stderr is a terminal (and erased at
/// the end), so that pipes and logs never see it.
class Progress {
 public:
  Progress(std::ostream& err, bool enabled, std::string label, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void update(std::size_t done);

 private:
  std::ostream& err_;
  bool enabled_;
  std::string label_;
  std::size_t total_, shown_percent_ = 101;
};

/// A finite number > 0 given to `flag`; throws cont::InputError(flag, text, reason) otherwise.
double positive_number(const std::string& text, const char* flag);

/// The model's parameter defaults with each `--set NAME=VALUE` of `sets` applied and checked by
/// the model; throws cont::InputError("--set", assignment, reason) for a malformed assignment, an
/// unknown name, a value the model rejects or a name set twice.
Eigen::VectorXd parameters_with_sets(const std::vector<std::string>& sets,
                                     const analyses::ModelInstance& instance);

/// --lambda-over-l: the wavelength over L_bp, in [0.2, 10] (surf_riding/wave_checks.hpp).
double lambda_over_l_flag(const std::string& text);

/// --steepness: a regular wave's H/lambda below the breaking limit 1/7 (ship/waves/breaking.hpp),
/// in (0, 1/7), or [0, 1/7) with `calm_allowed` (0: calm water).
double steepness_flag(const std::string& text, bool calm_allowed = false);

/// The number of worker threads given to --threads, in [0, 1024] (0: one per hardware thread);
/// `fallback` if not given.
int threads_flag(const std::string& text, int fallback);

/// "1.5" for 1.5: numbers as users typed them in messages (shortest round-trip form).
std::string number_text(double v);

/// The force options of the 4-DOF model that `simulate --model 4dof`, `broaching` and `chart`
/// share: --restoring calm|wave (GZ in calm water, or varying along the wave with the run's
/// steepness as the table's reference) and --wave-lift (the slender-body lift due to the wave
/// particle velocity); see ship/models/four_dof.hpp.
struct FourDofModelFlags {
  std::string restoring;
  bool wave_lift = false;

  void add_to(CLI::App& app);
  /// Sets them in `options`; `steepness` is H/lambda of the run (NaN: several, which GZ on the
  /// wave cannot take). Throws cont::InputError(flag, value, reason).
  void apply(double steepness, ship::FourDofOptions& options) const;
  /// {"restoring": "calm"|"wave", "wave_particle_lift": bool} for the metadata.
  nlohmann::json describe() const;
};

/// A long-crested irregular sea from the command line (waves/irregular_wave.hpp):
/// --spectrum jonswap|pierson-moskowitz|bretschneider, --hs [m], --tp [s] (JONSWAP, and the
/// default reference wavelength), --t1 [s] (Bretschneider), --gamma (JONSWAP, default 3.3),
/// --components N (default 50), --seed S (default 1).
struct SeaFlags {
  std::string spectrum, hs, tp, t1, gamma, components, seed;

  void add_to(CLI::App& app);
  bool given() const { return !spectrum.empty(); }
  /// Throws cont::InputError for a sea flag given without --spectrum.
  void check_unused() const;
  /// Throws cont::InputError(flag, value, reason) for a missing, unknown or unphysical value, or a
  /// sea flag without --spectrum.
  ship::WaveSpectrum spectrum_model() const;
  ship::IrregularWaveOptions wave_options() const;
  /// The realisation of `seed` (wave_options() otherwise).
  ship::LongCrestedSea realisation(std::uint64_t seed) const;
  /// The peak period's deep-water wavelength [m].
  double peak_wavelength() const;
  nlohmann::json describe() const;
};

/// --kg [m] or --gm [m]: load the ship with G elsewhere than its file says, e.g. at a limiting KG
/// that `capsize ship hydrostatics` prints (ship/definition/ship_file.hpp, LoadingOverride).
struct LoadingFlags {
  std::string kg, gm;

  void add_to(CLI::App& app);
  /// Throws cont::InputError(flag, value, reason) for both flags, a non-number or a value
  /// outside (0, 100) m.
  ship::LoadingOverride loading() const;
};

}  // namespace capsize_cli
