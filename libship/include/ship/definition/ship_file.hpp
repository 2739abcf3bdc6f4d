#pragma once
// Reading ship definitions: TOML files in SI units (format: libship/SHIP_FORMAT.md) and the
// built-in ships embedded from libship/data/ships/*.toml.
//
// Every problem with the input throws cont::InputError(source, dotted key, reason) with a
// one-line reason that says what was expected: unknown keys (typos never pass silently),
// missing keys, wrong types, non-finite or unphysical values, inconsistent particulars.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ship/definition/ship.hpp"

namespace ship {

/// A loading condition set from outside the ship file (the command line's --kg or --gm, e.g. a
/// limiting KG of hydrostatics/intact_stability.hpp): it replaces the file's particulars.kg and
/// particulars.gm, and everything estimated from them (roll period, roll inertia, roll damping)
/// follows as if the file had given it.
struct LoadingOverride {
  std::optional<double> kg;  // height of G above the keel [m]
  std::optional<double> gm;  // metacentric height [m]
  bool empty() const { return !kg && !gm; }
};

/// A built-in ship name (builtin_ship_names()) or the path of a ship file.
Ship load_ship(std::string_view name_or_path, const LoadingOverride& loading = {});

/// Parse a ship definition from TOML text; `source` names it in errors (file path or
/// "builtin:<name>").
Ship parse_ship(std::string_view toml_text, std::string_view source,
                const LoadingOverride& loading = {});

/// Names of the built-in ships, sorted.
std::vector<std::string> builtin_ship_names();

/// The TOML text of a built-in ship, if `name` is one.
std::optional<std::string_view> builtin_ship_text(std::string_view name);

}  // namespace ship
