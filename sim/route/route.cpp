#include "sim/route/route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace jointsim::sim {

std::optional<std::vector<int>> FindLanePath(const Town& town, int from_lane, int to_lane) {
  if (from_lane == to_lane) return std::vector<int>{from_lane};
  const size_t n = town.lanes.size();
  const Eigen::Vector2d goal = town.lane(to_lane).centre.points().front();
  const auto heuristic = [&](int lane) {
    return (town.lane(lane).centre.points().back() - goal).norm();
  };
  // cost[l]: length driven to reach the end of lane l, not counting the start lane.
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, int>;  // (f, lane); ties broken by lane id via the pair order
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[static_cast<size_t>(from_lane)] = 0.0;
  open.push({heuristic(from_lane), from_lane});
  while (!open.empty()) {
    const int lane = open.top().second;
    open.pop();
    if (closed[static_cast<size_t>(lane)]) continue;
    closed[static_cast<size_t>(lane)] = 1;
    if (lane == to_lane) break;
    for (int next : town.lane(lane).successors) {
      const double c = cost[static_cast<size_t>(lane)] + town.lane(next).centre.length();
      if (next == from_lane || c >= cost[static_cast<size_t>(next)]) continue;
      cost[static_cast<size_t>(next)] = c;
      parent[static_cast<size_t>(next)] = lane;
      open.push({c + heuristic(next), next});
    }
  }
  if (parent[static_cast<size_t>(to_lane)] < 0) return std::nullopt;
  std::vector<int> path;
  for (int lane = to_lane; lane != -1; lane = parent[static_cast<size_t>(lane)]) {
    path.push_back(lane);
    if (lane == from_lane) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

Route MakeRoute(const Town& town, const std::vector<int>& lanes, double start_s_m,
                double goal_s_on_last_lane_m) {
  Route route;
  route.start_s_m = start_s_m;
  route.Extend(town, lanes, goal_s_on_last_lane_m);
  return route;
}

void Route::Extend(const Town& town, const std::vector<int>& more_lanes,
                   double goal_s_on_last_lane) {
  for (size_t i = 0; i < more_lanes.size(); ++i) {
    if (i == 0 && !lanes.empty() && more_lanes[0] == lanes.back()) continue;
    const double start =
        lanes.empty() ? 0.0 : lane_start_m.back() + town.lane(lanes.back()).centre.length();
    lanes.push_back(more_lanes[i]);
    lane_start_m.push_back(start);
  }
  if (lanes.empty()) throw std::invalid_argument("Route::Extend: empty route");
  goal_s_m = lane_start_m.back() + goal_s_on_last_lane;
}

size_t Route::LaneIndexAt(double route_s_m) const {
  const auto it = std::upper_bound(lane_start_m.begin(), lane_start_m.end(), route_s_m);
  return static_cast<size_t>(std::max<std::ptrdiff_t>(it - lane_start_m.begin() - 1, 0));
}

Eigen::Vector2d Route::PointAt(const Town& town, double route_s_m) const {
  const double s = std::clamp(route_s_m, start_s_m, goal_s_m);
  const size_t k = LaneIndexAt(s);
  return town.lane(lanes[k]).centre.PointAt(s - lane_start_m[k]);
}

void Route::Waypoints(const Town& town, double from_s_m, double ahead_m, double spacing_m,
                      std::vector<Eigen::Vector2d>& out) const {
  out.clear();
  const double end = std::min(from_s_m + ahead_m, goal_s_m);
  // Waypoints sit on a fixed 2 m grid of route arc length, as a waypoint publisher's would.
  for (double s = std::ceil(from_s_m / spacing_m) * spacing_m; s <= end + 1e-9; s += spacing_m) {
    out.push_back(PointAt(town, s));
  }
}

}  // namespace jointsim::sim
