#pragma once
// The local planner: path generation (eqs. 9-15, Algorithms 1-2) and speed planning
// (eqs. 16-22), as two functions so the caller can time them apart (the paper's Table I), and
// PlanLocal combining them. Nothing is timed or logged inside.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "core/obstacle.h"
#include "core/pose2.h"
#include "planning/collision_check.h"
#include "planning/planner_config.h"
#include "planning/speed_planner.h"
#include "planning/waypoints.h"

namespace jointsim::planning {

struct PlannerInput {
  std::span<const Eigen::Vector2d> route_world;  ///< global route waypoints, d_wp apart
  core::Pose2 T_world_ego;
  double ego_speed_mps = 0.0;
  double speed_limit_mps = 8.33;                  ///< v_max
  std::span<const core::Obstacle> obstacles_ego;  ///< perception output, ego frame
  /// Distance along the path from the ego origin to a stop line (red light) or the route's
  /// end; nothing when there is none.
  std::optional<double> stop_distance_m;
  size_t route_search_from = 0;  ///< last tick's PathResult::waypoints.closest_index, or 0
};

struct PathResult {
  EgoWaypoints waypoints;                 ///< eqs. 9-12
  std::vector<Eigen::Vector2d> path_ego;  ///< RWpList, eq. 13: every resample_step_m
  std::vector<double> path_s_m;           ///< arc length of each path point
  CollisionResult collision;              ///< CFWpList, side lines, bounds, the blocking obstacle
  double collision_free_length_m = 0.0;   ///< arc length of the collision-free path
  core::Pose2 target_pose_ego;            ///< on the collision-free path at the look-ahead
  core::Pose2 target_pose_world;
  double target_distance_m = 0.0;  ///< arc length from the ego to the target pose
};

struct PlannerResult {
  PathResult path;
  SpeedResult speed;
};

/// The look-ahead distance of the target pose: max(lookahead_min_m, lookahead_time_s * v).
double LookaheadDistance(double ego_speed_mps, const PlannerConfig& config);

/// The pose at arc length s_m along points (clamped to its ends), facing along the segment
/// there. A single point gives that point facing +x (the ego's heading).
core::Pose2 PoseAlong(std::span<const Eigen::Vector2d> points, std::span<const double> s_m,
                      double at_s_m);

/// Steps 1-4: waypoints to the ego frame, the spline, the collision check, the target pose.
PathResult GeneratePath(const PlannerInput& input, const PlannerConfig& config);

/// Step 5: the speed for the path. d_pose is the collision-free path's length when
/// config.free_speed_toward_path_end, else the target pose's distance.
SpeedResult PlanSpeed(const PathResult& path, const PlannerInput& input,
                      const PlannerConfig& config);

/// GeneratePath then PlanSpeed.
PlannerResult PlanLocal(const PlannerInput& input, const PlannerConfig& config);

}  // namespace jointsim::planning
