#include "ship/models/four_dof.hpp"

#include <cmath>

#include "cont/core/errors.hpp"
#include "ship/hull/lewis_section.hpp"
#include "ship/hydrostatics/ship_hydrostatics.hpp"
#include "ship/manoeuvring/rudder_normal_force.hpp"
#include "ship/waves/breaking.hpp"

namespace ship {

namespace {

double positive_or_throw(double value, const std::string& source, const std::string& key,
                         const std::string& what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw cont::InputError(source, key, what + " must be positive for the 4-DOF model");
  return value;
}

}  // namespace

FourDof::WaveNumberForces FourDof::wave_number_forces(const Hull& hull, double lcg,
                                                      const LinearFroudeKrylov& fk, double k,
                                                      int headings) {
  WaveNumberForces w;
  w.k = k;
  // Filon intervals of g(x) = S(x) e^{-k d(x)/2}, x from G (forces/froude_krylov_surge.hpp).
  const auto& xs = hull.x();
  const auto& area = hull.area();
  const auto& draught = hull.draught();
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double g0 = area[i] * std::exp(-0.5 * k * draught[i]);
    const double g1 = area[i + 1] * std::exp(-0.5 * k * draught[i + 1]);
    w.surge.push_back({0.5 * (xs[i + 1] - xs[i]), 0.5 * (xs[i + 1] + xs[i]) - lcg, 0.5 * (g0 + g1),
                       0.5 * (g1 - g0)});
  }
  w.lateral = FroudeKrylovHeadingTable(fk, k, headings);
  return w;
}

FourDof::FourDof(const Ship& ship, const FourDofOptions& options)
    : options_(options),
      frozen_(options.rudder == RudderMode::Frozen),
      length_(ship.length()),
      rho_(ship.water_density()),
      mass_(ship.mass()),
      sqrt_gl_(std::sqrt(kGravity * ship.length())),
      rudder_(ship.rudder()),
      autopilot_(ship.autopilot()),
      resistance_(ship.resistance()),
      thrust_(ship.propeller().thrust_polynomial(ship.water_density())) {
  const std::string& source = ship.source();
  if (!(options.lambda_over_l > 0.0) || !std::isfinite(options.lambda_over_l))
    throw cont::InputError("FourDofOptions", "lambda_over_l", "must be positive");
  if (options.righting_lever_heels < 8 || options.righting_lever_heels % 2 != 0)
    throw cont::InputError("FourDofOptions", "righting_lever_heels", "must be even and >= 8");
  if (options.wave_force_headings < 8)
    throw cont::InputError("FourDofOptions", "wave_force_headings", "must be >= 8");
  if (options.restoring == Restoring::OnTheWave) {
    if (!(options.restoring_steepness > 0.0 &&
          options.restoring_steepness < ship::kBreakingSteepness))
      throw cont::InputError("FourDofOptions", "restoring_steepness",
                             "GZ on the wave needs a reference steepness H/lambda in (0, 1/7)");
    if (!(options.restoring_cut_tolerance > 0.0 && options.restoring_cut_tolerance < 1e-2))
      throw cont::InputError("FourDofOptions", "restoring_cut_tolerance", "must be in (0, 1e-2)");
    if (options.restoring_heels < 8 || options.restoring_heels % 2 != 0)
      throw cont::InputError("FourDofOptions", "restoring_heels", "must be even and >= 8");
    if (options.restoring_positions < 4)
      throw cont::InputError("FourDofOptions", "restoring_positions", "must be >= 4");
    if (options.restoring_headings < 4 || options.restoring_headings % 2 != 0)
      throw cont::InputError("FourDofOptions", "restoring_headings", "must be even and >= 4");
  }

  const Inertia& in = ship.inertia();
  ixx_ = mass_ * in.roll_radius * in.roll_radius;
  izz_ = mass_ * in.yaw_radius * in.yaw_radius;
  positive_or_throw(ixx_, source, "loading.roll_radius_of_gyration", "k_xx");
  positive_or_throw(izz_, source, "loading.yaw_radius_of_gyration", "k_zz");
  added_.surge = ship.surge_added_mass();
  added_.sway = in.sway_added_mass;
  added_.roll = in.roll_added_inertia;
  added_.yaw = in.yaw_added_inertia;
  positive_or_throw(autopilot_.time_constant, source, "autopilot.time_constant", "T_E");
  positive_or_throw(rudder_.max_angle, source, "rudder.max_angle_deg", "the rudder limit");
  if (!(options.integral_gain >= 0.0) || !std::isfinite(options.integral_gain))
    throw cont::InputError("FourDofOptions", "integral_gain", "must be >= 0 (K_I [1/s])");
  if (options.integral_gain > 0.0) {
    if (frozen_)
      throw cont::InputError("FourDofOptions", "integral_gain", "needs the autopilot variant");
    if (!(autopilot_.proportional_gain > 0.0))
      throw cont::InputError(source, "autopilot.proportional_gain",
                             "a PID autopilot needs K_P > 0 (its anti-windup time is set by it)");
    pid_ = true;
    const double ti = autopilot_.proportional_gain / options.integral_gain;
    const double td = autopilot_.derivative_gain / autopilot_.proportional_gain;
    tracking_time_ = td > 0.0 ? std::sqrt(ti * td) : ti;
  }

  // yaw_fixed combines with every variant (four_dof.hpp): with a frozen rudder the restrained
  // ship keeps the rudder angle of the parameter delta (a captive test at a given rudder angle),
  // with the PID autopilot the integral is held like the rudder. Nothing to reject.

  const RegularWave wave{options.lambda_over_l * length_, 0.0};
  lambda_ = wave.length;
  k_ = wave.wave_number();
  c_ = wave.celerity();

  const Loading g = ship.loading();  // throws if neither KG nor GM is given
  const double slope = rudder_.normal_force_slope > 0.0
                           ? rudder_.normal_force_slope
                           : fujii_normal_force_slope(rudder_.aspect_ratio);
  rudder_coefficient_ = 0.5 * rho_ * rudder_.area * slope;
  x_r_ = rudder_.x - g.lcg;
  z_r_ = g.kg - rudder_.height;
  z_h_ = g.kg - 0.5 * ship.draught();

  const auto d = [&ship](const char* key) {
    return ship.manoeuvring_derivative(key).value_or(0.0);
  };
  x_vv_ = d("X_vv");
  x_vr_ = d("X_vr");
  x_rr_ = d("X_rr");
  x_phiphi_ = d("X_phiphi");
  const auto lateral = [&d](const std::string& m) {
    LateralDerivatives l;
    l.v = d((m + "_v").c_str());
    l.r = d((m + "_r").c_str());
    l.p = d((m + "_p").c_str());
    l.phi = d((m + "_phi").c_str());
    l.vvv = d((m + "_vvv").c_str());
    l.rrr = d((m + "_rrr").c_str());
    l.vvr = d((m + "_vvr").c_str());
    l.vrr = d((m + "_vrr").c_str());
    l.vvphi = d((m + "_vvphi").c_str());
    l.vphiphi = d((m + "_vphiphi").c_str());
    l.rrphi = d((m + "_rrphi").c_str());
    l.rphiphi = d((m + "_rphiphi").c_str());
    return l;
  };
  y_ = lateral("Y");
  k_h_ = lateral("K");
  n_ = lateral("N");

  const std::optional<RollDamping>& damping =
      options.roll_damping ? options.roll_damping : ship.roll_damping();
  if (damping) {
    roll_alpha_ = damping->alpha;
    roll_beta_ = damping->beta;
  }
  if (!(roll_alpha_ > 0.0 || roll_beta_ > 0.0 || k_h_.p < 0.0))
    throw cont::InputError(source, "roll_damping",
                           "the 4-DOF model needs roll damping: give [roll_damping] (extinction "
                           "coefficients) or the derivative manoeuvring.K_p < 0");

  const Hull& hull = ship.hull();
  const auto& xs = hull.x();
  const auto& area = hull.area();
  const auto& draught = hull.draught();
  // Points of the slender-body lift quadrature: m(x) e^{-k d(x)/2} from the Lewis section of each
  // station (zero-frequency sway added mass), linear between stations, integrated by the
  // trapezoidal rule on at least 60 points per ship length and per wavelength (relative error
  // ~ (k h)^2 / 12 < 1e-3).
  std::vector<double> lift_mass(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double breadth = hull.breadth()[i], depth = draught[i];
    double m = 0.0;
    if (breadth > 0.0 && depth > 0.0 && area[i] > 0.0)
      m = lewis_section(0.5 * breadth, depth, std::min(area[i] / (breadth * depth), 1.0))
              .sway_added_mass(rho_);
    lift_mass[i] = m * std::exp(-0.5 * k_ * depth);
  }
  const double spacing = std::min(length_, lambda_) / 60.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((xs[i + 1] - xs[i]) / spacing)));
    for (int j = 0; j < pieces; ++j) {
      const double t = static_cast<double>(j) / pieces;
      lift_stations_.push_back({(1 - t) * xs[i] + t * xs[i + 1] - g.lcg, 0.0,
                                (1 - t) * lift_mass[i] + t * lift_mass[i + 1]});
    }
  }
  lift_stations_.push_back({xs.back() - g.lcg, 0.0, lift_mass.back()});
  for (std::size_t i = 0; i + 1 < lift_stations_.size(); ++i) {
    const double h = lift_stations_[i + 1].x - lift_stations_[i].x;
    lift_stations_[i].weight += 0.5 * h;
    lift_stations_[i + 1].weight += 0.5 * h;
  }

  const ShipHydrostatics hydrostatics(ship);
  const Attitude upright = hydrostatics.upright().attitude;
  const LinearFroudeKrylov fk(hydrostatics.integrator(), hydrostatics.loading(), upright,
                              DepthAttenuation::Exact);
  regular_ = wave_number_forces(hull, g.lcg, fk, k_, options.wave_force_headings);
  if (options.sea) {
    if (options.wave_particle_lift)
      throw cont::InputError("FourDofOptions", "sea",
                             "the wave-particle lift is modelled for the regular wave only");
    if (options.restoring == Restoring::OnTheWave)
      throw cont::InputError("FourDofOptions", "sea",
                             "GZ on the wave is tabulated for the regular wave only");
    for (const WaveComponent& w : options.sea->components()) {
      if (!(w.wave_number > 0.0 && w.frequency > 0.0 && w.amplitude >= 0.0))
        throw cont::InputError("FourDofOptions", "sea", "components need k, omega > 0, a >= 0");
      if (std::abs(w.frequency * w.frequency / (kGravity * w.wave_number) - 1.0) > 1e-6)
        throw cont::InputError("FourDofOptions", "sea",
                               "the wave forces assume deep water (omega^2 = g k)");
      SeaComponent c;
      c.forces = wave_number_forces(hull, g.lcg, fk, w.wave_number, options.wave_force_headings);
      c.amplitude = w.amplitude;
      c.drift = c_ - w.frequency / w.wave_number;
      c.offset = (w.phase - kPi) / w.wave_number;
      sea_.push_back(std::move(c));
    }
  }
  gz_ = CalmWaterRightingLever(hydrostatics.integrator(), hydrostatics.loading(),
                               options.righting_lever_heels, upright,
                               hydrostatics.equilibrium_options());
  if (options.restoring == Restoring::OnTheWave) {
    // Curved waterline cuts to 1e-5 of the hull depth (instead of 1e-7): ten times fewer
    // surface points per section, GZ changes below 1e-4 m (tests/ship/test_four_dof.cpp);
    // calm-water cuts are straight and unaffected.
    HullIntegratorOptions coarse;
    coarse.cut_tolerance = options.restoring_cut_tolerance;
    const ShipHydrostatics wave_hydrostatics(ship, coarse, hydrostatics.equilibrium_options());
    // The calm-water GZ on the table's own heel grid (the change is subtracted node by node).
    const CalmWaterRightingLever calm_on_grid =
        options.restoring_heels == options.righting_lever_heels
            ? gz_
            : CalmWaterRightingLever(hydrostatics.integrator(), hydrostatics.loading(),
                                     options.restoring_heels, upright,
                                     hydrostatics.equilibrium_options());
    gz_wave_ = WaveRightingLeverVariation(
        wave_hydrostatics.integrator(), wave_hydrostatics.loading(),
        RegularWave::from_ratios(length_, options.lambda_over_l, options.restoring_steepness),
        calm_on_grid, options.restoring_positions, options.restoring_headings, upright,
        hydrostatics.equilibrium_options());
  }

  std::vector<cont::Parameter> list{
      {"fn", 0.3, "-", "nominal Froude number of the propeller rate (calm-water speed)"},
      {"chi_c", 0.0, "rad", "autopilot course from the wave direction, + to starboard"},
      {"steepness", 0.05, "-", "wave steepness H / lambda"}};
  if (frozen_) list.push_back({"delta", 0.0, "rad", "frozen rudder angle, + turns to starboard"});
  parameters_ = cont::Parameters(std::move(list));
}

std::vector<std::string> FourDof::state_names() const {
  std::vector<std::string> names{"xi_over_lambda", "u", "v", "chi", "r", "phi", "p"};
  if (!frozen_) names.push_back("delta");
  if (pid_) names.push_back("chi_error_integral");
  return names;
}

std::vector<cont::PeriodicCoordinate> FourDof::periodic_coordinates() const {
  if (frozen_) return {{kPosition, 1.0}, {kHeading, 2.0 * kPi}};
  return {{kPosition, 1.0}};
}

double FourDof::propeller_rate(const cont::Vec& p) const {
  return propeller_rate_for_speed(thrust_, resistance_, p[kFn] * sqrt_gl_);
}

double FourDof::derivative(const std::string& key) const {
  if (key == "X_vv") return x_vv_;
  if (key == "X_vr") return x_vr_;
  if (key == "X_rr") return x_rr_;
  if (key == "X_phiphi") return x_phiphi_;
  const LateralDerivatives* l = key[0] == 'Y'   ? &y_
                                : key[0] == 'K' ? &k_h_
                                : key[0] == 'N' ? &n_
                                                : nullptr;
  const std::string term = key.size() > 2 ? key.substr(2) : "";
  if (l == nullptr || key[1] != '_') return 0.0;
  if (term == "v") return l->v;
  if (term == "r") return l->r;
  if (term == "p") return l->p;
  if (term == "phi") return l->phi;
  if (term == "vvv") return l->vvv;
  if (term == "rrr") return l->rrr;
  if (term == "vvr") return l->vvr;
  if (term == "vrr") return l->vrr;
  if (term == "vvphi") return l->vvphi;
  if (term == "vphiphi") return l->vphiphi;
  if (term == "rrphi") return l->rrphi;
  if (term == "rphiphi") return l->rphiphi;
  return 0.0;
}

double FourDof::roll_damping_slope(double speed) const {
  return (ixx_ + added_.roll) * 2.0 * roll_alpha_ -
         0.5 * rho_ * std::pow(length_, 4) * speed * k_h_.p;
}

}  // namespace ship

template class cont::AutoDiffVectorField<ship::FourDof>;
