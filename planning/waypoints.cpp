#include "planning/waypoints.h"

#include <algorithm>
#include <cmath>

namespace jointsim::planning {

double BrakingDistance(double speed_mps, const PlannerConfig& config) {
  const double v = std::abs(speed_mps);
  const double numerator = config.braking_distance_squared ? v * v : v;
  return numerator / (2.0 * config.mu * config.g_mps2);  // eq. 11
}

double HorizonDistance(double speed_mps, const PlannerConfig& config) {
  return std::max(BrakingDistance(speed_mps, config), config.min_horizon_m);
}

size_t WaypointCount(double speed_mps, const PlannerConfig& config) {
  const double d = HorizonDistance(speed_mps, config);
  // eq. 12; the small tolerance keeps an exact multiple (30 / 2 * 1.5 = 22.5 -> 23) stable.
  const double m = std::ceil(d / config.waypoint_spacing_m * config.f_safe - 1e-9);
  return static_cast<size_t>(std::max(m, 1.0));
}

std::vector<Eigen::Vector2d> ToEgoFrame(std::span<const Eigen::Vector2d> points_world,
                                        const core::Pose2& T_world_ego) {
  const core::Pose2 T_ego_world = T_world_ego.inverse();  // eq. 9
  std::vector<Eigen::Vector2d> points_ego;
  points_ego.reserve(points_world.size());
  for (const auto& p : points_world) points_ego.push_back(T_ego_world * p);
  return points_ego;
}

size_t ClosestWaypoint(std::span<const Eigen::Vector2d> route_world, const Eigen::Vector2d& p_world,
                       size_t first_index) {
  size_t best = std::min(first_index, route_world.empty() ? 0 : route_world.size() - 1);
  double best_d2 = INFINITY;
  for (size_t i = best; i < route_world.size(); ++i) {
    const double d2 = (route_world[i] - p_world).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

namespace {

// The first route index strictly ahead of the ego: the closest waypoint, or the one after it
// when the ego already projects past it onto the next route segment.
size_t FirstAhead(std::span<const Eigen::Vector2d> route_world, const Eigen::Vector2d& p_world,
                  size_t closest) {
  if (closest + 1 >= route_world.size()) {
    return (p_world - route_world[closest]).dot(route_world[closest] - route_world[closest - 1]) >
                   0.0
               ? route_world.size()
               : closest;
  }
  const Eigen::Vector2d forward = route_world[closest + 1] - route_world[closest];
  return (p_world - route_world[closest]).dot(forward) > 0.0 ? closest + 1 : closest;
}

}  // namespace

EgoWaypoints SelectEgoWaypoints(std::span<const Eigen::Vector2d> route_world,
                                const core::Pose2& T_world_ego, double speed_mps,
                                const PlannerConfig& config, size_t search_from) {
  EgoWaypoints out;
  out.m = WaypointCount(speed_mps, config);
  out.braking_distance_m = BrakingDistance(speed_mps, config);
  out.horizon_m = HorizonDistance(speed_mps, config);
  out.braking_distance_squared = config.braking_distance_squared;
  if (config.path_starts_at_ego) out.points_ego.push_back(Eigen::Vector2d::Zero());
  if (route_world.empty()) return out;

  const Eigen::Vector2d p_world = T_world_ego.translation();
  out.closest_index = ClosestWaypoint(route_world, p_world, search_from);
  size_t first = route_world.size() == 1 ? out.closest_index
                                         : FirstAhead(route_world, p_world, out.closest_index);
  const core::Pose2 T_ego_world = T_world_ego.inverse();
  // Next to the origin a waypoint not clearly ahead would make the spline hook sideways.
  while (config.path_starts_at_ego && first < route_world.size() &&
         (T_ego_world * route_world[first]).x() < config.min_first_waypoint_gap_m) {
    ++first;
  }
  out.first_index = std::min(first, route_world.size());
  const size_t last = std::min(route_world.size(), out.first_index + out.m);
  out.count = last - out.first_index;
  out.points_ego.reserve(out.points_ego.size() + out.count);
  for (size_t i = out.first_index; i < last; ++i)
    out.points_ego.push_back(T_ego_world * route_world[i]);  // eq. 9
  return out;
}

}  // namespace jointsim::planning
