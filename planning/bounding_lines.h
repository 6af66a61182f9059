#pragma once
// Bounding lines (eqs. 14-15): an obstacle's box with the leading corners swept along its
// motion for t_est seconds as four lines, the path's side lines, and the segment test between
// them that the collision check (Algorithm 2) runs.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "core/obstacle.h"

namespace jointsim::planning {

/// A line segment from a to b.
struct Segment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

/// Axis-aligned bounding box, for the early reject of the intersection check.
struct Aabb {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(INFINITY);
  Eigen::Vector2d max = Eigen::Vector2d::Constant(-INFINITY);
  void Extend(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool Overlaps(const Aabb& other) const {
    return min.x() <= other.max.x() && other.min.x() <= max.x() && min.y() <= other.max.y() &&
           other.min.y() <= max.y();
  }
};

/// Segment-segment intersection: the parameter t in [0, 1] along `path` (path.a + t (b - a))
/// of the crossing with `bound`, or nothing (parallel segments never intersect here: a box
/// edge lying along a path line is caught by the box's other edges at its ends).
std::optional<double> IntersectSegments(const Segment& path, const Segment& bound);

/// The polyline offset by offset_m along its left normal (negative: to the right). The normal
/// at a vertex is that of the chord between its neighbours.
std::vector<Eigen::Vector2d> OffsetPolyline(std::span<const Eigen::Vector2d> points,
                                            double offset_m);

struct ExtendedBound {
  /// Corners c1..c4 of eq. 15 in the ego frame: c1 rear-left, c2 rear-right, c3 front-left,
  /// c4 front-right, where "front" is the leading edge (the box's rear when it moves against
  /// its yaw). The leading corners c3, c4 are the extended ones.
  std::array<Eigen::Vector2d, 4> corners;
  /// Eq. 15: VBound = [L1, L2, L3, L4] = [c1->c2, c1->c3, c2->c4, c3->c4]: trailing edge, the
  /// two sides, leading edge.
  std::array<Segment, 4> lines;
  Eigen::Vector2d extension = Eigen::Vector2d::Zero();  ///< (E_x, E_y) of eq. 14
  Aabb aabb;
};

/// Eq. 14: E = speed * t_est * (cos theta_c, sin theta_c) with theta_c the direction of motion
/// (the velocity's direction; the paper's assumption is that a vehicle drives toward its
/// heading, when both agree). The leading corners are those on the side the velocity points to
/// along the box axis: the front corners, or the rear ones for a vehicle reversing (or a lidar
/// box whose yaw is flipped by 180 degrees). A static obstacle keeps its box.
ExtendedBound MakeExtendedBound(const core::Obstacle& obstacle, double t_est_s);

}  // namespace jointsim::planning
