#pragma once
// Collision checking by line intersection (Algorithms 1 and 2): the path and its two side lines
// against every obstacle's velocity-extended bounding lines; the path is cut back before the
// first intersection.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "core/obstacle.h"
#include "planning/bounding_lines.h"
#include "planning/planner_config.h"

namespace jointsim::planning {

/// Which of the three checked lines an intersection lies on.
enum class PathLine { kCentre, kLeft, kRight };

/// The obstacle that blocks the path first.
struct Blocking {
  int index = -1;      ///< into the obstacle list given to CheckCollisions (-1: path free)
  int id = -1;         ///< core::Obstacle::id
  size_t segment = 0;  ///< path segment [segment, segment + 1] holding the first intersection
  PathLine line = PathLine::kCentre;
  Eigen::Vector2d point_ego = Eigen::Vector2d::Zero();  ///< the first intersection point
  /// D(Bound, RWpList[0]) of Algorithm 2, as the arc length along the path from its first point
  /// (the ego origin) to the first intersection ...
  double distance_along_path_m = INFINITY;
  double distance_euclidean_m = INFINITY;  ///< ... and as the straight distance to it
  double speed_mps = 0.0;                  ///< over the ground
  double yaw_rad = 0.0;             ///< box yaw in the ego frame (relative to the ego's heading)
  double motion_heading_rad = 0.0;  ///< direction of the velocity in the ego frame
  double path_heading_rad = 0.0;    ///< heading of the path segment at the cut, ego frame
  double heading_difference_rad = 0.0;  ///< motion (or yaw when static) minus path heading
  /// Moves faster than lead_min_speed_mps within same_direction_deg of the path: a vehicle to
  /// follow (eq. 20); otherwise an obstacle (eq. 18).
  bool is_lead = false;
};

struct CollisionResult {
  std::vector<Eigen::Vector2d> collision_free_path_ego;  ///< CFWpList: path[0 .. cut]
  std::vector<Eigen::Vector2d> left_line_ego;            ///< side line at + (w/2 + margin)
  std::vector<Eigen::Vector2d> right_line_ego;           ///< side line at - (w/2 + margin)
  std::vector<ExtendedBound> bounds;  ///< BoundingList of Algorithm 1 (obstacles checked)
  std::vector<int> bound_obstacle;    ///< index into the obstacle list of each bound
  Blocking blocking;
  bool blocked() const { return blocking.index >= 0; }
};

/// Algorithm 1 with Algorithm 2 inside. Obstacles are skipped when unconfirmed (unless
/// config.use_unconfirmed_obstacles) or entirely behind the ego (every corner at
/// x < -ego_length_m / 2). path_s_m holds the arc length of each path point.
///
/// Algorithm 2 pops the last path point while any segment of the remaining path (or its side
/// lines) crosses one bounding line, obstacle after obstacle. That leaves path[0 .. k] where k
/// is the lowest segment crossed by any bound, and VIndex names the obstacle that owns it. This
/// computes the same directly: per obstacle, the lowest crossed segment, scanning only segments
/// below the best cut so far, with an axis-aligned-box reject before the exact segment tests.
/// Two obstacles crossing the same 0.5 m segment are told apart by the arc length of their
/// crossing (Algorithm 2 would keep the first listed; the cut path is the same).
CollisionResult CheckCollisions(std::span<const Eigen::Vector2d> path_ego,
                                std::span<const double> path_s_m,
                                std::span<const core::Obstacle> obstacles_ego,
                                const PlannerConfig& config);

}  // namespace jointsim::planning
