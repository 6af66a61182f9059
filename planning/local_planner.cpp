#include "planning/local_planner.h"

#include <algorithm>
#include <cmath>

#include "planning/bspline.h"

namespace jointsim::planning {

double LookaheadDistance(double ego_speed_mps, const PlannerConfig& config) {
  return std::max(config.lookahead_min_m, config.lookahead_time_s * std::abs(ego_speed_mps));
}

core::Pose2 PoseAlong(std::span<const Eigen::Vector2d> points, std::span<const double> s_m,
                      double at_s_m) {
  if (points.empty()) return {};
  if (points.size() == 1) return {points[0].x(), points[0].y(), 0.0};
  const double s = std::clamp(at_s_m, s_m.front(), s_m.back());
  const auto it = std::upper_bound(s_m.begin(), s_m.end(), s);
  const size_t i = std::min(static_cast<size_t>(std::max<std::ptrdiff_t>(it - s_m.begin() - 1, 0)),
                            points.size() - 2);
  const Eigen::Vector2d d = points[i + 1] - points[i];
  const double length = s_m[i + 1] - s_m[i];
  const Eigen::Vector2d p = points[i] + (length > 0.0 ? (s - s_m[i]) / length : 0.0) * d;
  return {p.x(), p.y(), std::atan2(d.y(), d.x())};
}

PathResult GeneratePath(const PlannerInput& input, const PlannerConfig& config) {
  PathResult out;
  // Step 1, eqs. 9-12.
  out.waypoints = SelectEgoWaypoints(input.route_world, input.T_world_ego, input.ego_speed_mps,
                                     config, input.route_search_from);
  // Step 2, eq. 13.
  out.path_ego = SmoothPath(out.waypoints.points_ego, config.resample_step_m,
                            config.spline_eval_step_m, &out.path_s_m);
  // Steps 3-4, eqs. 14-15 and Algorithms 1-2.
  out.collision = CheckCollisions(out.path_ego, out.path_s_m, input.obstacles_ego, config);
  const size_t kept = out.collision.collision_free_path_ego.size();
  out.collision_free_length_m = kept > 0 ? out.path_s_m[kept - 1] : 0.0;
  // Step 6: the target pose on the collision-free path.
  const std::span<const double> kept_s(out.path_s_m.data(), kept);
  out.target_distance_m =
      std::min(LookaheadDistance(input.ego_speed_mps, config), out.collision_free_length_m);
  out.target_pose_ego =
      PoseAlong(out.collision.collision_free_path_ego, kept_s, out.target_distance_m);
  out.target_pose_world = input.T_world_ego * out.target_pose_ego;
  return out;
}

SpeedResult PlanSpeed(const PathResult& path, const PlannerInput& input,
                      const PlannerConfig& config) {
  const Blocking& blocking = path.collision.blocking;
  SpeedQuery query;
  query.ego_speed_mps = input.ego_speed_mps;
  query.speed_limit_mps = input.speed_limit_mps;
  query.d_pose_m =
      config.free_speed_toward_path_end ? path.collision_free_length_m : path.target_distance_m;
  query.blocked = path.collision.blocked();
  // d_obs and d_lead from the ego's front bumper (the paper's D(Bound, RWpList[0]) runs from the
  // ego origin): d_safe = d_brake + d_buffer then keeps d_buffer as the least bumper gap.
  query.obstacle_distance_m =
      std::max(0.0, blocking.distance_along_path_m - 0.5 * config.ego_length_m);
  query.obstacle_speed_mps = blocking.speed_mps;
  query.obstacle_is_lead = blocking.is_lead;
  query.stop_distance_m = input.stop_distance_m;
  return PlanSpeed(query, config);
}

PlannerResult PlanLocal(const PlannerInput& input, const PlannerConfig& config) {
  PlannerResult result;
  result.path = GeneratePath(input, config);
  result.speed = PlanSpeed(result.path, input, config);
  return result;
}

}  // namespace jointsim::planning
