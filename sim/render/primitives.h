#pragma once
// Vertex lists the renderer uploads, built on the CPU as plain data: flat-shaded triangles of a
// mesh (one normal per face), and flat coloured bands — the lines of the overlays (boxes, paths,
// stop lines) as triangles of a width in metres, since core-profile OpenGL has no wide lines.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/oriented_box.h"
#include "core/pose2.h"
#include "planning/bounding_lines.h"
#include "sim/render/colour.h"

namespace jointsim::sim {

/// A vertex of a shaded mesh: position and the face normal, 24 bytes.
struct MeshVertex {
  float x, y, z;
  float nx, ny, nz;
};
static_assert(sizeof(MeshVertex) == 24);

/// A vertex of the overlays: position and colour, 16 bytes.
struct ColourVertex {
  float x, y, z;
  Rgba colour;
};
static_assert(sizeof(ColourVertex) == 16);

/// Appends three vertices per triangle, each with its face's normal (counter-clockwise seen from
/// outside gives the outward normal; a degenerate face gets +z).
void AppendFlatShaded(const std::vector<Eigen::Vector3f>& vertices,
                      const std::vector<std::array<uint32_t, 3>>& triangles,
                      std::vector<MeshVertex>* out);

/// A polyline as a flat band of width_m at height z_m: one quad per segment, each lengthened by
/// half the width at both ends so that the joints close. Fewer than two points draw nothing.
void AppendBand(std::span<const Eigen::Vector2d> points_world, double width_m, double z_m,
                Rgba colour, std::vector<ColourVertex>* out);

/// A closed polygon's outline as a band (the last point joins the first).
void AppendOutline(std::span<const Eigen::Vector2d> polygon_world, double width_m, double z_m,
                   Rgba colour, std::vector<ColourVertex>* out);

/// A filled convex polygon at height z_m (a fan from its first point).
void AppendFilledPolygon(std::span<const Eigen::Vector2d> polygon_world, double z_m, Rgba colour,
                         std::vector<ColourVertex>* out);

/// An axis-aligned solid box (12 triangles), unshaded.
void AppendSolidBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Rgba colour,
                    std::vector<ColourVertex>* out);

/// A box's corners in the world frame (rear-right, front-right, front-left, rear-left) from its
/// ego-frame footprint.
std::array<Eigen::Vector2d, 4> BoxCornersWorld(const core::Pose2& T_world_ego,
                                               const core::OrientedBox& box_ego);

/// The velocity extension of eq. 14 as an open polyline in the ego frame: from the leading
/// edge's first corner out to its extended corner, across, and back (c3 - E, c3, c4, c4 - E).
std::array<Eigen::Vector2d, 4> VelocityExtensionEgo(const planning::ExtendedBound& bound);

}  // namespace jointsim::sim
