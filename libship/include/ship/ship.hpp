#pragma once
// Everything of libship in one include: ship definitions (files, built-ins, provenance), hull
// geometry and sections, hydrostatics and GZ (calm water and waves, tables), Froude-Krylov
// forces (SGISC surge, linear six modes; the exact pressure integration is in
// hydrostatics/hull_integrator.hpp), resistance, propeller and the calm-water speed conversions,
// waves (regular, spectra, irregular, scatter tables) and the surge model.

#include "ship/definition/particulars.hpp"
#include "ship/definition/provenance.hpp"
#include "ship/definition/ship.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/forces/froude_krylov_linear.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/forces/resistance.hpp"
#include "ship/hull/hull.hpp"
#include "ship/hull/hull_geometry.hpp"
#include "ship/hull/offsets_table.hpp"
#include "ship/hydrostatics/righting_lever_table.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"
#include "ship/models/surge_1dof.hpp"
#include "ship/propulsion/calm_water_speed.hpp"
#include "ship/propulsion/propeller.hpp"
#include "ship/waves/irregular_wave.hpp"
#include "ship/waves/regular_wave.hpp"
#include "ship/waves/scatter_table.hpp"
#include "ship/waves/wave_spectrum.hpp"
