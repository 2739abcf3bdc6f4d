#include "ship/hydrostatics/intact_stability.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cont/core/errors.hpp"
#include "ship/math/constants.hpp"

namespace ship {

namespace {

// Trapezoidal integral of GZ from 0 to `limit` on the curve's grid, the last interval cut at
// `limit` with GZ interpolated linearly.
double area_to(const std::vector<RightingLeverPoint>& c, double limit) {
  double area = 0.0;
  for (std::size_t i = 1; i < c.size(); ++i) {
    const double a = c[i - 1].heel, b = c[i].heel;
    if (a >= limit) break;
    const double e = std::min(b, limit);
    const double gz_e = c[i - 1].gz + (c[i].gz - c[i - 1].gz) * (e - a) / (b - a);
    area += 0.5 * (e - a) * (c[i - 1].gz + gz_e);
  }
  return area;
}

}  // namespace

RightingLeverProperties righting_lever_properties(const std::vector<RightingLeverPoint>& curve,
                                                  double gm0,
                                                  std::optional<double> flooding_angle) {
  if (curve.size() < 2 || curve.front().heel != 0.0)
    throw cont::InputError("righting lever curve", "heel",
                           "must start at 0 with two points or more");
  for (std::size_t i = 1; i < curve.size(); ++i)
    if (!(curve[i].heel > curve[i - 1].heel))
      throw cont::InputError("righting lever curve", "heel", "must increase");

  RightingLeverProperties p;
  p.gm0 = gm0;
  std::size_t i_max = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (curve[i].gz > curve[i_max].gz) i_max = i;
    if (curve[i].heel >= 30.0 * kDeg - 1e-12)
      p.gz_beyond_30 = std::max(p.gz_beyond_30, curve[i].gz);
  }
  p.gz_max = curve[i_max].gz;
  p.heel_of_gz_max = curve[i_max].heel;
  p.vanishing_angle = curve.back().heel;
  for (std::size_t i = i_max + 1; i < curve.size(); ++i)
    if (curve[i].gz <= 0.0) {
      const auto& a = curve[i - 1];
      const auto& b = curve[i];
      p.vanishing_angle = a.heel + (b.heel - a.heel) * a.gz / (a.gz - b.gz);
      break;
    }
  p.flooding_angle = flooding_angle.value_or(p.vanishing_angle);
  p.area_to_30 = area_to(curve, std::min(30.0 * kDeg, p.flooding_angle));
  p.area_to_40 = area_to(curve, std::min(40.0 * kDeg, p.flooding_angle));
  p.area_30_to_40 = p.area_to_40 - p.area_to_30;
  p.area_to_flooding = area_to(curve, p.flooding_angle);
  return p;
}

std::vector<StabilityRequirement> general_intact_stability(const RightingLeverProperties& gz) {
  const std::string c = "IS Code 2008 A ";
  return {{c + "2.2.1: area 0-30 deg [m rad]", gz.area_to_30, 0.055},
          {c + "2.2.1: area 0-40 deg or phi_f [m rad]", gz.area_to_40, 0.090},
          {c + "2.2.1: area 30-40 deg or phi_f [m rad]", gz.area_30_to_40, 0.030},
          {c + "2.2.2: GZ at 30 deg or more [m]", gz.gz_beyond_30, 0.20},
          {c + "2.2.3: heel of GZ_max [deg]", gz.heel_of_gz_max / kDeg, 25.0},
          {c + "2.2.4: GM_0 [m]", gz.gm0, 0.15}};
}

std::vector<StabilityRequirement> container_ship_intact_stability(const RightingLeverProperties& gz,
                                                                  double form_factor) {
  const std::string c = "IS Code 2008 B ";
  const double k = 1.0 / form_factor;
  return {{c + "2.3.2.1: area 0-30 deg [m rad]", gz.area_to_30, 0.009 * k},
          {c + "2.3.2.1: area 0-40 deg or phi_f [m rad]", gz.area_to_40, 0.016 * k},
          {c + "2.3.2.2: area 30-40 deg or phi_f [m rad]", gz.area_30_to_40, 0.006 * k},
          {c + "2.3.2.3: GZ at 30 deg or more [m]", gz.gz_beyond_30, 0.033 * k},
          {c + "2.3.2.4: GZ_max [m]", gz.gz_max, 0.042 * k},
          {c + "2.3.2.5: area 0-phi_f [m rad]", gz.area_to_flooding, 0.029 * k}};
}

double container_form_factor(const FormFactorParticulars& p, double kg) {
  const double kg_used = std::max(kg, p.draught);
  return p.draught * p.depth / (p.breadth * p.breadth) * (p.block / p.waterplane) *
         std::sqrt(p.draught / kg_used) * std::sqrt(100.0 / p.length);
}

LimitingKg limiting_kg(const std::vector<RightingLeverPoint>& reference, double kg_ref,
                       double gm_ref, double km, const StabilityCriterion& criterion,
                       double tolerance) {
  // The requirements at KG, from the reference curve by GZ = KN - KG sin(phi).
  auto at = [&](double kg) {
    std::vector<RightingLeverPoint> c = reference;
    for (auto& point : c) point.gz -= (kg - kg_ref) * std::sin(point.heel);
    return criterion(righting_lever_properties(c, gm_ref - (kg - kg_ref)), kg);
  };
  auto passes = [&](double kg) {
    const auto r = at(kg);
    return std::all_of(r.begin(), r.end(), [](const StabilityRequirement& q) { return q.met(); });
  };
  double lo = kg_ref, hi = km;
  while (!passes(lo)) {
    lo -= 0.5;
    if (lo < kg_ref - 0.5 * km)
      throw cont::NumericalError(
          "limiting KG", "the criteria fail even at KG = " + std::to_string(lo + 0.5) + " m");
  }
  while (passes(hi)) {
    hi += 0.5;
    if (hi > 2.0 * km)
      throw cont::NumericalError("limiting KG", "the criteria still hold at KG = " +
                                                    std::to_string(hi - 0.5) + " m, twice KM");
  }
  // lo passes and hi fails; monotonicity puts the limit between them.
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (passes(mid) ? lo : hi) = mid;
  }
  LimitingKg out;
  out.kg = lo;
  out.gm0 = gm_ref - (lo - kg_ref);
  out.requirements = at(lo);
  // The governing requirement fails just above the limit.
  const auto above = at(hi);
  for (std::size_t i = 0; i < above.size(); ++i)
    if (!above[i].met()) {
      out.governing = above[i].clause;
      break;
    }
  return out;
}

FormFactorParticulars form_factor_particulars(const Ship& ship, const ShipHydrostatics& hs) {
  const auto [aft, fore] = draughts_of(hs.loading(), hs.upright().attitude, ship.length());
  const UprightHydrostatics u = upright_hydrostatics(hs.integrator(), ship.length(), aft, fore);
  FormFactorParticulars p;
  p.draught = 0.5 * (aft + fore);
  p.depth = ship.depth();
  p.breadth = ship.breadth();
  p.length = ship.length();
  p.block = u.volume / (p.length * p.breadth * p.draught);
  p.waterplane = u.waterplane_area / (p.length * p.breadth);
  return p;
}

StabilityCriterion stability_criterion(const Ship& ship, const ShipHydrostatics& hs,
                                       StabilityCriteria criteria) {
  if (criteria == StabilityCriteria::General)
    return [](const RightingLeverProperties& gz, double) { return general_intact_stability(gz); };
  const FormFactorParticulars p = form_factor_particulars(ship, hs);
  return [p](const RightingLeverProperties& gz, double kg) {
    return container_ship_intact_stability(gz, container_form_factor(p, kg));
  };
}

LimitingKg limiting_kg(const Ship& ship, const ShipHydrostatics& hs, StabilityCriteria criteria) {
  std::vector<double> heels;
  for (int i = 0; i <= 180; ++i) heels.push_back(i * kDeg);
  const auto [aft, fore] = draughts_of(hs.loading(), hs.upright().attitude, ship.length());
  const double km = upright_hydrostatics(hs.integrator(), ship.length(), aft, fore).km_transverse;
  return limiting_kg(hs.righting_levers(heels), hs.loading().kg, hs.metacentric_height(), km,
                     stability_criterion(ship, hs, criteria));
}

}  // namespace ship
