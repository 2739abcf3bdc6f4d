#pragma once
// Integrals over the immersed hull for any heave, heel, trim and water surface: the engine of
// hydrostatics, GZ curves and the exact (nonlinear) Froude-Krylov forces.
//
// Method (the 2-D sectional integration of Hamamoto & Kim 1992 used by seed 001, with exact
// section polygons): the hull is cut into transverse sections at the Gauss-Legendre points of
// every station interval (hull/hull_geometry.hpp). In the plane of a section the water surface
// is the curve "depth below the local surface = 0" (a straight line in calm water); the wet
// part of the section polygon is found by clipping (math/polygon.hpp), with points inserted
// along a curved cut. Since the volume element of body sections is dx dy dz exactly, the
// immersed volume and its moments are sum_q w_q (area, first moments of the wet polygon):
// exact for the interpolated sections up to the Gauss rule in x, for any attitude.
//
// Pressure forces: with p = 0 on the surface (water_surface.hpp), F = -int_V grad p dV and
// M_G = -int_V r x grad p dV (Gauss' theorem; r from G). The hydrostatic part rho g Z gives the
// buoyancy -rho g V e_z through the centroid exactly; the wave part is integrated over each wet
// polygon by a fan of triangles with Radon's 7-point degree-5 rule, each triangle refined until
// k times its size is below `triangle_scale`. Not templated: it builds tables and serves as the
// reference for the linear sectional forces, which models evaluate.

#include <Eigen/Dense>
#include <vector>

#include "ship/hull/hull_geometry.hpp"
#include "ship/hydrostatics/attitude.hpp"
#include "ship/hydrostatics/water_surface.hpp"

namespace ship {

struct HullIntegratorOptions {
  int gauss_points = 3;    // per station interval
  int min_intervals = 40;  // station intervals are split evenly until there are this many
  double cut_tolerance =
      1e-7;  // curved cuts: midpoint sagitta tolerance, relative to the hull depth
  double triangle_scale = 0.25;  // k x triangle size below which wave pressure is integrated as is
};

/// Immersed volume and its centroid; waterplane properties of the cut (upright attitudes).
struct ImmersedVolume {
  double volume = 0.0;                                            // [m^3]
  Eigen::Vector3d centroid_body = Eigen::Vector3d::Zero();        // B in body axes [m]
  Eigen::Vector3d centroid_horizontal = Eigen::Vector3d::Zero();  // B in the horizontal frame
  // Waterplane (meaningful for heel = 0): area, x_h of its centroid (from G), second moments
  // about the centreline and about the transverse horizontal axis through G.
  double waterplane_area = 0.0;       // [m^2]
  double waterplane_x = 0.0;          // [m], horizontal frame
  double waterplane_inertia_t = 0.0;  // int y^2 dA [m^4]
  double waterplane_inertia_x = 0.0;  // int x_h^2 dA about G [m^4]
};

class HullIntegrator {
 public:
  HullIntegrator(const HullGeometry& hull, double water_density,
                 const HullIntegratorOptions& options = {});

  double water_density() const { return rho_; }
  /// Depth of the hull from the keel to the highest deck point [m].
  double depth() const { return depth_; }

  /// Immersed volume for G at (lcg, kg) of the geometry frame and attitude a.
  ImmersedVolume immersed(const Loading& g, const Attitude& a,
                          const WaterSurface& surface = {}) const;

  /// Buoyancy of the volume below the surface: -rho g V e_z through its centroid (about G,
  /// horizontal frame). The hydrostatic pressure model, without its horizontal part in waves.
  Wrench buoyancy(const Loading& g, const Attitude& a, const WaterSurface& surface = {}) const;

  /// Hydrostatic plus incident-wave pressure integrated over the wetted hull (about G,
  /// horizontal frame), exactly up to the quadrature described above.
  Wrench pressure(const Loading& g, const Attitude& a, const WaterSurface& surface,
                  WavePressure model) const;

  /// Sections at the integration points: x [m from midship], weight [m], closed polygon.
  struct Station {
    double x = 0.0, weight = 0.0;
    std::vector<SectionPoint> polygon;
  };
  const std::vector<Station>& stations() const { return stations_; }

 private:
  double rho_;
  HullIntegratorOptions options_;
  double depth_ = 0.0;
  std::vector<Station> stations_;
};

}  // namespace ship
