#pragma once
// A ship as the models see it: particulars, hull stations, resistance polynomial, propeller,
// added masses, inertia, rudder, autopilot, roll damping and manoeuvring derivatives, each
// number with its provenance (coefficients()). Built by load_ship() / parse_ship()
// (definition/ship_file.hpp) from a TOML ship file; immutable afterwards.

#include <string>
#include <vector>

#include "ship/definition/dynamics.hpp"
#include "ship/definition/particulars.hpp"
#include "ship/definition/provenance.hpp"
#include "ship/forces/resistance.hpp"
#include "ship/hull/hull.hpp"
#include "ship/hull/hull_geometry.hpp"
#include "ship/hydrostatics/attitude.hpp"
#include "ship/propulsion/propeller.hpp"

namespace ship {

class Ship {
 public:
  struct Data {
    std::string name;
    std::string source;  // file path or "builtin:<name>"
    std::string description;
    Particulars particulars;
    Hull hull;              // calm-water sections S(x), B(x), d(x)
    HullGeometry geometry;  // the hull up to the deck
    // Centre of gravity: x from midship (given, or the LCB) and the height that gives the hull its
    // GM (given KG, or KM - GM when GM is given; NaN if neither is).
    double lcg = 0.0;
    double kg = 0.0;
    Resistance resistance;
    Propeller propeller;
    double surge_added_mass = 0.0;            // m_x [kg]
    Dynamics dynamics;                        // inertia, rudder, autopilot, damping, derivatives
    double water_density = 1025.0;            // rho [kg/m^3]
    double kinematic_viscosity = 1.18831e-6;  // nu [m^2/s]
    std::vector<Coefficient> coefficients;
    std::vector<std::string> warnings;  // estimates used outside their accuracy, one line each
  };

  explicit Ship(Data data) : d_(std::move(data)) {}

  const std::string& name() const { return d_.name; }
  const std::string& source() const { return d_.source; }
  const std::string& description() const { return d_.description; }

  const Particulars& particulars() const { return d_.particulars; }
  double length() const { return d_.particulars.length_bp; }               // L_bp [m]
  double breadth() const { return d_.particulars.breadth; }                // B [m]
  double depth() const { return d_.particulars.depth; }                    // D [m]
  double draught() const { return d_.particulars.draught(); }              // mean draught [m]
  double mass() const { return d_.particulars.displacement; }              // displacement [kg]
  double displacement_volume() const { return mass() / water_density(); }  // [m^3]
  double block_coefficient() const { return d_.particulars.block_coefficient; }
  double surge_added_mass() const { return d_.surge_added_mass; }        // m_x [kg]
  double water_density() const { return d_.water_density; }              // rho [kg/m^3]
  double kinematic_viscosity() const { return d_.kinematic_viscosity; }  // nu [m^2/s]

  const Resistance& resistance() const { return d_.resistance; }
  const Dynamics& dynamics() const { return d_.dynamics; }
  const Inertia& inertia() const { return d_.dynamics.inertia; }
  const Rudder& rudder() const { return d_.dynamics.rudder; }
  const Autopilot& autopilot() const { return d_.dynamics.autopilot; }
  const std::optional<RollDamping>& roll_damping() const { return d_.dynamics.roll_damping; }
  /// A prime-system manoeuvring derivative ("Y_v", ...), or nullopt if the model has none.
  std::optional<double> manoeuvring_derivative(const std::string& key) const;
  const Propeller& propeller() const { return d_.propeller; }
  const Hull& hull() const { return d_.hull; }
  const HullGeometry& geometry() const { return d_.geometry; }
  /// Mass and centre of gravity for hydrostatics (hydrostatics/attitude.hpp). Throws
  /// cont::InputError(source, "particulars.kg", ...) if the file gives neither KG nor GM.
  Loading loading() const;
  /// The calm-water attitude of the given draughts (heel 0) for G of loading().
  Attitude design_attitude() const;

  /// Every number of the definition with unit and provenance, for `capsize ship check`.
  const std::vector<Coefficient>& coefficients() const { return d_.coefficients; }
  /// Estimates that the definition uses although they miss their accuracy (e.g. a resistance fit
  /// worse than 5 %), one line each, starting with the dotted key; also in coefficients().
  const std::vector<std::string>& warnings() const { return d_.warnings; }
  /// The coefficient with this dotted key, or nullptr.
  const Coefficient* find_coefficient(const std::string& key) const;

 private:
  Data d_;
};

}  // namespace ship
