#pragma once
// The hull as a solid up to the deck: what hydrostatics at any heel, trim and wave needs
// (hull.hpp holds only the calm-water sections S(x), B(x), d(x) of the linear surge force).
//
// Geometry frame (naval-architecture convention, DESIGN.md "ship"): x from midship, positive
// forward; y positive to starboard; h height above the keel (base line). The hull is symmetric
// about y = 0. At each station the starboard contour runs from the keel (on the centreline) up to
// the deck edge; the section is closed by a flat deck at the deck-at-side height (no camber;
// bulwarks and superstructures are taken as not watertight and left out).
//
// Every station carries a contour of the same number of points; between stations each point
// (y_k, h_k) and the deck height are interpolated by PCHIP (math/pchip.hpp), i.e.
// shape-preserving in x. Offsets tables are first refined in h by PCHIP at each station.
// Hull forms: offsets tables (hull/offsets_table.hpp), box, Wigley, and Lewis sections generated
// from B(x), d(x), S(x) (hull/lewis_section.hpp) for ships without published lines.

#include <string>
#include <vector>

#include "ship/hull/hull.hpp"
#include "ship/hull/offsets_table.hpp"
#include "ship/math/pchip.hpp"
#include "ship/math/polygon.hpp"

namespace ship {

/// Calm, upright section properties below a horizontal waterline at height h.
struct SectionProperties {
  double breadth = 0.0;     // waterline breadth [m] (both sides)
  double area = 0.0;        // immersed area [m^2]
  double centroid_h = 0.0;  // height of the centroid of the immersed area above the keel [m]
};

class HullGeometry {
 public:
  HullGeometry() = default;

  /// Offsets table; each waterline interval is refined into `subdivisions` PCHIP pieces.
  static HullGeometry from_offsets(const OffsetsTable& table, int subdivisions = 4);
  /// Rectangular barge L x B with depth D, centred on midship.
  static HullGeometry box(double length, double breadth, double depth);
  /// Wigley hull y = (B/2)(1 - (2x/L)^2)(1 - ((T - h)/T)^2) below the waterline h = T and
  /// wall-sided above it, y = (B/2)(1 - (2x/L)^2), up to the deck at h = D; sampled as offsets at
  /// `stations` equally spaced stations and `waterlines` equally spaced waterlines in [0, T]
  /// (plus the deck), then interpolated like any offsets table.
  static HullGeometry wigley(double length, double breadth, double draught, double depth,
                             int stations, int waterlines, int subdivisions = 4);
  /// Lewis sections through the given stations: half the waterline breadth B(x)/2, local draught
  /// d(x) and immersed area S(x) below the design waterline h_wl(x), linear from d_aft at
  /// x = -L/2 to d_fore at x = +L/2 (each section's keel at h_wl - d >= 0); wall-sided from the
  /// waterline up to the deck at h = depth. `points` per Lewis contour.
  static HullGeometry lewis(const Hull& sections, double length, double draught_aft,
                            double draught_fore, double depth, int points = 25);

  const std::vector<double>& stations() const { return x_; }
  double x_aft() const { return x_.front(); }
  double x_fore() const { return x_.back(); }
  double deck_height(double x) const { return deck_(x); }
  /// Largest half-breadth of all station contours [m].
  double max_half_breadth() const;
  /// Stations whose Lewis area coefficient had to be moved into the valid range (lewis only).
  int adjusted_sections() const { return adjusted_; }

  /// Starboard contour at x (interpolated), from the keel to the deck edge.
  std::vector<SectionPoint> contour(double x) const;
  /// The closed section at x, counter-clockwise in (y, h): starboard side up, deck, port down.
  std::vector<SectionPoint> section(double x) const;
  /// Height above the keel where the contour leaves the centreline (the section's keel).
  double keel_height(double x) const;
  /// Breadth, immersed area and its centroid below the horizontal waterline at height h.
  SectionProperties section_properties(double x, double waterline_height) const;

  /// Calm-water sections at the stations for the design waterline h(x) linear from d_aft at
  /// x = -L/2 to d_fore at x = +L/2 (the linear Froude-Krylov surge force, hull.hpp).
  Hull calm_water_sections(double length, double draught_aft, double draught_fore,
                           HullForm form) const;

 private:
  static HullGeometry from_contours(std::vector<double> x,
                                    std::vector<std::vector<SectionPoint>> contours,
                                    std::vector<double> deck);
  std::vector<double> x_;
  std::vector<Pchip> y_, h_;  // per contour point k, over the stations
  Pchip deck_;
  std::vector<std::vector<SectionPoint>> station_contours_;
  int adjusted_ = 0;
};

}  // namespace ship
