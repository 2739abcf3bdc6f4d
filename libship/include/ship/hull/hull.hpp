#pragma once
// The immersed hull in calm water, as the sectional description the linear Froude-Krylov
// surge force needs: stations x (from midship, + forward, ascending), waterline breadth B(x),
// local draught d(x) and immersed sectional area S(x).
//
// Between stations S(x) and d(x) are taken piecewise linear; volume(), lcb() and the
// Froude-Krylov integrals (forces/froude_krylov_surge.hpp) integrate that interpolant exactly.
// The box and Wigley hulls also know their exact volume.

#include <string>
#include <vector>

namespace ship {

enum class HullForm {
  Box,         // rectangular barge, S(x) = B d(x)
  Wigley,      // y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2), even keel
  Sections,    // stations given in the ship file
  Parametric,  // stations generated from the particulars (hull/sectional_area_curve.hpp)
  Offsets,     // offsets table of a CSV file (hull/offsets_table.hpp)
};

/// "box", "wigley", "sections", "parametric".
std::string to_string(HullForm form);

class Hull {
 public:
  /// Box barge of length L centred on midship; the draught varies linearly from d_aft at
  /// x = -L/2 to d_fore at x = +L/2 (trim). Two stations describe it exactly.
  static Hull box(double length, double breadth, double draught_aft, double draught_fore);

  /// Wigley hull y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2), z down from the waterline, at even keel:
  /// S(x) = (2/3) B T (1 - (2x/L)^2), d(x) = T, volume 4 L B T / 9. `stations` >= 3 equally
  /// spaced stations from -L/2 to L/2.
  static Hull wigley(double length, double breadth, double draught, int stations);

  /// Stations as given (validated by the caller: same lengths, x strictly increasing,
  /// non-negative breadth, draught and area).
  static Hull from_sections(std::vector<double> x, std::vector<double> breadth,
                            std::vector<double> draught, std::vector<double> area,
                            HullForm form = HullForm::Sections);

  /// The same stations with the volume and LCB known more accurately (from the 3-D hull,
  /// hull/hull_geometry.hpp) than the trapezoidal rule over the stations gives.
  Hull with_volume_and_lcb(double volume, double lcb) const {
    Hull h = *this;
    h.exact_volume_ = volume;
    h.exact_lcb_ = lcb;
    h.has_exact_lcb_ = true;
    return h;
  }

  HullForm form() const { return form_; }
  int size() const { return static_cast<int>(x_.size()); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& breadth() const { return breadth_; }
  const std::vector<double>& draught() const { return draught_; }
  const std::vector<double>& area() const { return area_; }

  /// Immersed volume [m^3]: exact for box and Wigley, else the integral of the piecewise-linear
  /// S(x) (trapezoidal rule over the stations).
  double volume() const;
  /// Longitudinal centre of buoyancy [m from midship, + forward]: centroid of S(x).
  double lcb() const;
  /// Waterplane area [m^2], integral of the piecewise-linear B(x).
  double waterplane_area() const;
  /// Largest sectional area [m^2] (midship section for the usual hulls).
  double max_area() const;
  /// Extent of the stations x_last - x_first [m].
  double extent() const { return x_.back() - x_.front(); }

 private:
  HullForm form_ = HullForm::Sections;
  std::vector<double> x_, breadth_, draught_, area_;
  double exact_volume_ = -1.0;  // < 0: not known in closed form
  double exact_lcb_ = 0.0;      // used when exact_volume_ >= 0 and set by with_volume_and_lcb
  bool has_exact_lcb_ = false;
};

}  // namespace ship
