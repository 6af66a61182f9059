#pragma once
// Global routes on the lane graph: A* from a lane to a goal lane, and the route's waypoints
// every 2 m (the paper takes these from CARLA's waypoint publisher; we compute them).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/town/town.h"

namespace jointsim::sim {

/// The cheapest lane sequence from `from` to `to` (both included), cost = lane length, with
/// the straight-line distance from a lane's end to the goal lane's start as the A* heuristic.
/// Ties are broken by lane id so the result is deterministic. nullopt when unreachable.
std::optional<std::vector<int>> FindLanePath(const Town& town, int from_lane, int to_lane);

/// A route being driven: lanes, and arc length measured from the start of lanes[0].
struct Route {
  std::vector<int> lanes;
  std::vector<double> lane_start_m;  ///< route arc length where each lane begins
  double start_s_m = 0.0;            ///< where on lanes[0] the route starts
  double goal_s_m = 0.0;             ///< route arc length of the goal (on the last lane)

  double length_m() const { return goal_s_m - start_s_m; }
  /// Appends lanes (the first must be a successor of the current last lane, or equal to it,
  /// in which case it is skipped) and moves the goal to goal_s on the new last lane.
  void Extend(const Town& town, const std::vector<int>& more_lanes, double goal_s_on_last_lane);
  /// World position at route arc length s (clamped to the route).
  Eigen::Vector2d PointAt(const Town& town, double route_s_m) const;
  /// Index into lanes of the lane holding route arc length s.
  size_t LaneIndexAt(double route_s_m) const;
  /// Waypoints every spacing_m from route arc length from_s up to ahead_m further (not past
  /// the goal), appended to out (cleared first).
  void Waypoints(const Town& town, double from_s_m, double ahead_m, double spacing_m,
                 std::vector<Eigen::Vector2d>& out) const;
};

/// A route over a lane path from s on its first lane to goal_s on its last.
Route MakeRoute(const Town& town, const std::vector<int>& lanes, double start_s_m,
                double goal_s_on_last_lane_m);

}  // namespace jointsim::sim
