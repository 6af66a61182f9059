#pragma once
// Private to sim/town: small builders of closed, outward-facing solids and flat surfaces that
// are appended to world-frame triangle meshes.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "sim/town/town.h"

namespace jointsim::sim::town_detail {

/// One mesh per semantic class, so the lidar and renderer get a handful of large meshes.
struct MeshSet {
  std::array<TriangleMesh, 9> by_class;
  TriangleMesh& operator[](SemanticClass c) { return by_class[static_cast<size_t>(c)]; }
};

/// Appends a convex solid; each triangle is turned to face away from the vertex centroid, so
/// callers need not order indices.
void AddConvexSolid(const std::vector<Eigen::Vector3d>& vertices,
                    const std::vector<std::array<uint32_t, 3>>& triangles, TriangleMesh* mesh);

/// A box standing on z0 up to z1; centre and yaw in the plane, half sizes along / across yaw.
void AddBox(const Eigen::Vector2d& centre, double yaw_rad, double half_length_m,
            double half_width_m, double z0_m, double z1_m, TriangleMesh* mesh);

/// An upright prism with a regular polygon section (poles, trunks).
void AddPrism(const Eigen::Vector2d& centre, double radius_m, int sides, double z0_m, double z1_m,
              TriangleMesh* mesh);

/// A house: box walls up to wall_top_m, pitched roof with its ridge along yaw at ridge_m.
void AddHouse(const Eigen::Vector2d& centre, double yaw_rad, double half_length_m,
              double half_width_m, double wall_top_m, double ridge_m, TriangleMesh* mesh);

/// A low-poly tree crown: an octagonal ring between two apexes.
void AddCrown(const Eigen::Vector2d& centre, double radius_m, double z0_m, double z1_m,
              TriangleMesh* mesh);

/// A prism over a convex polygon given counter-clockwise (sidewalk pieces).
void AddPolygonPrism(const std::vector<Eigen::Vector2d>& polygon, double z0_m, double z1_m,
                     TriangleMesh* mesh);

/// A flat, upward-facing convex polygon at height z (road and ground surfaces).
void AddFlatPolygon(const std::vector<Eigen::Vector2d>& polygon, double z_m, TriangleMesh* mesh);

/// Convex hull (counter-clockwise, Andrew's monotone chain) of points in the plane.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points);

}  // namespace jointsim::sim::town_detail
