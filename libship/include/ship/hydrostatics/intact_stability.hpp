#pragma once
// Intact-stability criteria on the calm-water righting-lever curve, and the limiting KG: the
// highest centre of gravity at which a loading still meets them (the "limiting KG curve" of a
// stability booklet, at one displacement).
//
// Two sets of requirements, each a list of (value, minimum) pairs:
//  - the general criteria of the IMO 2008 IS Code (res. MSC.267(85)) Part A 2.2: area under
//    GZ to 30 deg >= 0.055 m rad, to 40 deg (or the flooding angle) >= 0.090 m rad, between them
//    >= 0.030 m rad; GZ >= 0.20 m at a heel of 30 deg or more; the largest GZ at 25 deg or more;
//    GM_0 >= 0.15 m;
//  - the container-ship criteria of Part B 2.3 (res. A.749(18) 4.9) for ships over 100 m, from
//    the capsize model tests of Blume & Hattendorff (1983, 1984) in following and quartering
//    seas: areas 0.009/C (0-30 deg), 0.016/C (0-40 deg), 0.006/C (30-40 deg) m rad, GZ >= 0.033/C
//    m at 30 deg or more, GZ_max >= 0.042/C m, area to the flooding angle >= 0.029/C m rad, with
//    the form factor C of container_form_factor().
//
// The ship file has no openings, so the flooding angle phi_f is taken as the angle of vanishing
// stability unless one is given; "40 deg or phi_f" is min(40 deg, phi_f). Areas are trapezoidal
// sums on the heel grid of the curve (error O(h^2): use steps of 1 deg or less). A curve that
// never returns to zero has phi_f = its last heel.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ship/hydrostatics/righting_lever.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"

namespace ship {

/// What stability criteria read off a calm-water GZ curve. Angles [rad], areas [m rad], GZ [m].
struct RightingLeverProperties {
  double gm0 = 0.0;               // initial metacentric height
  double gz_max = 0.0;            // largest GZ of the curve
  double heel_of_gz_max = 0.0;    // heel of the largest GZ
  double gz_beyond_30 = 0.0;      // largest GZ at heels >= 30 deg
  double vanishing_angle = 0.0;   // first zero of GZ after its maximum (last heel if none)
  double flooding_angle = 0.0;    // phi_f (the vanishing angle unless given)
  double area_to_30 = 0.0;        // int_0^30deg GZ dphi
  double area_to_40 = 0.0;        // int_0^min(40 deg, phi_f) GZ dphi
  double area_30_to_40 = 0.0;     // area_to_40 - area_to_30
  double area_to_flooding = 0.0;  // int_0^phi_f GZ dphi
};

/// Properties of a curve given at increasing heels from 0 (>= 40 deg, or to phi_f).
/// Throws cont::InputError if the heels do not start at 0 or do not increase.
RightingLeverProperties righting_lever_properties(const std::vector<RightingLeverPoint>& curve,
                                                  double gm0,
                                                  std::optional<double> flooding_angle = {});

/// One requirement of a criterion: met when value >= minimum (same units).
struct StabilityRequirement {
  std::string clause;  // e.g. "IS Code 2008 A 2.2.1: area 0-30 deg [m rad]"
  double value = 0.0;
  double minimum = 0.0;
  bool met() const { return value >= minimum; }
};

/// IS Code 2008 Part A 2.2 (general criteria).
std::vector<StabilityRequirement> general_intact_stability(const RightingLeverProperties& gz);

/// IS Code 2008 Part B 2.3 (container ships over 100 m), requirements divided by `form_factor`.
std::vector<StabilityRequirement> container_ship_intact_stability(const RightingLeverProperties& gz,
                                                                  double form_factor);

/// Particulars of the form factor C, at the loading's mean draught.
struct FormFactorParticulars {
  double draught = 0.0;     // d, mean draught [m]
  double depth = 0.0;       // D', moulded depth (with the hatch-coaming correction, if any) [m]
  double breadth = 0.0;     // B, waterline breadth [m]
  double length = 0.0;      // L [m]
  double block = 0.0;       // C_B at d
  double waterplane = 0.0;  // C_W at d
};

/// C = (d D' / B^2) (C_B / C_W) sqrt(d / KG) sqrt(100 / L), the form of Blume & Hattendorff
/// quoted by Kreuzer & Wendt (2000) sec. 2 (seed 000; its "T" read as the draught d), with KG
/// taken no less than d (IS Code 2008 B 2.3.2.6). The IS Code's own formula is recalled as using
/// (C_B / C_W)^2 and the breadth at half draught (digest of seed 000, unverified), so C here is
/// the seed's.
double container_form_factor(const FormFactorParticulars& p, double kg);

/// Requirements of one loading: its calm-water GZ properties and KG.
using StabilityCriterion =
    std::function<std::vector<StabilityRequirement>(const RightingLeverProperties&, double kg)>;

/// The limiting KG and the requirement that sets it.
struct LimitingKg {
  double kg = 0.0;        // [m above the keel]
  double gm0 = 0.0;       // GM_0 at that KG [m]
  std::string governing;  // clause of the requirement that is just met there
  std::vector<StabilityRequirement> requirements;  // all of them, at the limiting KG
};

/// The largest KG at which every requirement of `criterion` holds, found by bisection (to
/// `tolerance` [m]) on GZ(phi; KG) = GZ(phi; KG_ref) - (KG - KG_ref) sin(phi) and
/// GM_0 = GM_ref - (KG - KG_ref): the cross-curve relation GZ = KN - KG sin(phi), exact when the
/// trim at each heel does not depend on KG (test: HydrostaticsLimitingKg.*). Every requirement
/// falls as KG rises, so the set that passes is an interval. Throws cont::NumericalError if even
/// KG = KG_ref - 0.5 KM fails or KG = KM passes.
LimitingKg limiting_kg(const std::vector<RightingLeverPoint>& reference, double kg_ref,
                       double gm_ref, double km, const StabilityCriterion& criterion,
                       double tolerance = 1e-5);

/// C's particulars of the ship at its calm-water floating equilibrium: d the mean draught,
/// C_B = V / (L B d), C_W = A_W / (L B) from the hull, D' the depth (no hatch coamings modelled).
FormFactorParticulars form_factor_particulars(const Ship& ship, const ShipHydrostatics& hs);

enum class StabilityCriteria { General, ContainerShip };  // Part A 2.2, Part B 2.3

/// The criteria's requirement list as a StabilityCriterion for the ship (C from its particulars).
StabilityCriterion stability_criterion(const Ship& ship, const ShipHydrostatics& hs,
                                       StabilityCriteria criteria);

/// The limiting KG of the ship's displacement and LCG, from its calm-water GZ curve at 1-deg
/// steps to 180 deg at the ship's own KG.
LimitingKg limiting_kg(const Ship& ship, const ShipHydrostatics& hs, StabilityCriteria criteria);

}  // namespace ship
