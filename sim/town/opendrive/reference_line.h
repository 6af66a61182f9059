#pragma once
// Private to sim/town: points of an OpenDRIVE road's reference line and of lines offset from it.

#include <Eigen/Core>
#include <vector>

#include "sim/town/opendrive/odr_map.h"

namespace jointsim::sim::opendrive {

struct RefPoint {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< world frame, m
  double hdg_rad = 0.0;                         ///< tangent heading
};

/// The point of one geometry record at ds in [0, length] from its start. Lines and arcs in
/// closed form; spirals (heading quadratic in ds) by composite 8-point Gauss-Legendre
/// quadrature of (cos, sin) over panels of at most 2 m, accurate far below 1e-9 m; poly3 with
/// its local u found from the arc length by Newton steps; paramPoly3 at p = ds or ds / length.
RefPoint EvaluateGeometry(const Geometry& g, double ds);

/// Reference-line position of a road at s (the last geometry starting at or before s).
RefPoint ReferencePoint(const Road& road, double s);

/// The point at lateral offset t (left positive) from the reference line at s.
Eigen::Vector2d OffsetPoint(const RefPoint& ref, double t_m);

}  // namespace jointsim::sim::opendrive
