#pragma once
// What `capsize ship check SHIP --json` prints: the ship's particulars, coefficients with their
// provenance, and the values derived for the analyses (thrust polynomial, virtual mass in surge,
// calm-water speed at the maximum propeller rate). Also what fuzz/fuzz_ship_file.cpp checks.

#include <nlohmann/json.hpp>

#include "ship/definition/ship.hpp"

namespace capsize_cli {

nlohmann::json ship_check_json(const ship::Ship& s);

}  // namespace capsize_cli
