#pragma once
// Global route waypoints into the ego frame and the look-ahead window (eqs. 9-12).

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "core/pose2.h"
#include "planning/planner_config.h"

namespace jointsim::planning {

/// Eq. 11: d_brake = v^2 / (2 mu g) when config.braking_distance_squared, else v / (2 mu g)
/// (the form the paper prints). Negative speeds count as their magnitude.
double BrakingDistance(double speed_mps, const PlannerConfig& config);

/// The look-ahead distance d = max(d_brake, min_horizon_m).
double HorizonDistance(double speed_mps, const PlannerConfig& config);

/// Eq. 12: m = ceil(d / d_wp * f_safe), the number of route waypoints kept.
size_t WaypointCount(double speed_mps, const PlannerConfig& config);

/// Eq. 9: p_ego = T_world_ego^-1 p_world for every point.
std::vector<Eigen::Vector2d> ToEgoFrame(std::span<const Eigen::Vector2d> points_world,
                                        const core::Pose2& T_world_ego);

/// Index of the route waypoint closest to p_world, searching from first_index on.
size_t ClosestWaypoint(std::span<const Eigen::Vector2d> route_world, const Eigen::Vector2d& p_world,
                       size_t first_index = 0);

struct EgoWaypoints {
  /// The spline's control points in the ego frame: the origin (when config.path_starts_at_ego)
  /// and then up to m route waypoints from the first one ahead of the ego (eq. 10).
  std::vector<Eigen::Vector2d> points_ego;
  size_t closest_index =
      0;  ///< route index of the waypoint closest to the ego (a hint for next tick)
  size_t first_index = 0;                ///< route index of the first kept waypoint
  size_t count = 0;                      ///< route waypoints kept (<= m near the route's end)
  size_t m = 0;                          ///< eq. 12
  double braking_distance_m = 0.0;       ///< eq. 11
  double horizon_m = 0.0;                ///< d
  bool braking_distance_squared = true;  ///< which form of eq. 11 was used
};

/// Eqs. 9-12: the waypoints ahead of the ego (those before the closest one, and the closest one
/// itself when the ego has already passed it, are dropped), m of them, in the ego frame.
/// search_from is where the closest-waypoint search starts (last tick's closest_index, or 0).
EgoWaypoints SelectEgoWaypoints(std::span<const Eigen::Vector2d> route_world,
                                const core::Pose2& T_world_ego, double speed_mps,
                                const PlannerConfig& config, size_t search_from = 0);

}  // namespace jointsim::planning
