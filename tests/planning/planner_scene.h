#pragma once
// Scene builders shared by the planning tests and tests/bench/planner_bench.cpp: routes of
// 2 m waypoints, vehicles as obstacles, and the recorded-like bench scene.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/obstacle.h"
#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::planning::scene {

/// Waypoints every spacing_m along +x from `from` for length_m.
inline std::vector<Eigen::Vector2d> StraightRoute(const Eigen::Vector2d& from, double length_m,
                                                  double spacing_m = 2.0) {
  std::vector<Eigen::Vector2d> route;
  const int count = static_cast<int>(std::round(length_m / spacing_m));
  for (int i = 0; i <= count; ++i) route.push_back(from + Eigen::Vector2d(i * spacing_m, 0.0));
  return route;
}

/// Waypoints every spacing_m: straight_m along +x from the origin, a left arc of radius_m
/// through turn_rad, then straight_m along the new heading. Evenly spaced in arc length.
inline std::vector<Eigen::Vector2d> TurnRoute(double straight_m, double radius_m, double turn_rad,
                                              double spacing_m = 2.0) {
  const double arc_m = radius_m * turn_rad;
  const double total_m = 2.0 * straight_m + arc_m;
  const Eigen::Vector2d arc_end(straight_m + radius_m * std::sin(turn_rad),
                                radius_m * (1.0 - std::cos(turn_rad)));
  const Eigen::Vector2d exit_dir(std::cos(turn_rad), std::sin(turn_rad));
  std::vector<Eigen::Vector2d> route;
  for (double s = 0.0; s <= total_m + 1e-9; s += spacing_m) {
    if (s <= straight_m) {
      route.emplace_back(s, 0.0);
    } else if (s <= straight_m + arc_m) {
      const double a = (s - straight_m) / radius_m;
      route.emplace_back(straight_m + radius_m * std::sin(a), radius_m * (1.0 - std::cos(a)));
    } else {
      route.push_back(arc_end + (s - straight_m - arc_m) * exit_dir);
    }
  }
  return route;
}

/// A car-sized obstacle in the ego frame.
inline core::Obstacle Car(int id, double x_m, double y_m, double yaw_rad = 0.0,
                          Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero(),
                          double length_m = 4.5, double width_m = 1.8) {
  core::Obstacle o;
  o.id = id;
  o.box.centre = {x_m, y_m};
  o.box.yaw_rad = yaw_rad;
  o.box.length_m = length_m;
  o.box.width_m = width_m;
  o.velocity_mps = velocity_mps;
  return o;
}

inline double DistanceToWaypoints(const std::vector<Eigen::Vector2d>& route,
                                  const Eigen::Vector2d& p) {
  double best = INFINITY;
  for (const auto& w : route) best = std::min(best, (w - p).norm());
  return best;
}

/// The bench scene: a 200 m route with a 90-degree left turn (radius 25 m), the ego 40 m in
/// at 10 m/s, and 50 vehicles within 60 m of it: 10 on the route ahead (in lane, driving it,
/// some beyond the look-ahead), 10 in the opposite lane (3.5 m left), 30 scattered at random
/// at least 4 m off the route (some of them, moving, sweep across it).
struct BenchScene {
  std::vector<Eigen::Vector2d> route_world;
  core::Pose2 T_world_ego;
  double ego_speed_mps = 10.0;
  core::Obstacles obstacles_ego;
};

inline BenchScene MakeBenchScene(uint64_t seed = 1) {
  BenchScene sc;
  const double straight_m = 80.0, radius_m = 25.0, turn_rad = 0.5 * core::kPi;
  sc.route_world = TurnRoute(straight_m, radius_m, turn_rad);
  sc.T_world_ego = {40.0, 0.2, 0.02};
  const core::Pose2 T_ego_world = sc.T_world_ego.inverse();
  const core::CounterRng rng(seed, core::RandomPurpose::kSpawn, 77);
  uint64_t counter = 0;
  for (int i = 0; i < 20; ++i) {
    // Along the route 12..60 m ahead of the ego; odd ones in the opposite lane, driving back.
    const size_t index = 20 + 6 + static_cast<size_t>(rng.Below(counter++, 24));
    const Eigen::Vector2d p = sc.route_world[index];
    const Eigen::Vector2d d = (sc.route_world[index + 1] - p).normalized();
    const Eigen::Vector2d left(-d.y(), d.x());
    const bool oncoming = i % 2 == 1;
    const Eigen::Vector2d centre_world = p + (oncoming ? 3.5 : 0.0) * left;
    const double yaw_world = std::atan2(d.y(), d.x()) + (oncoming ? core::kPi : 0.0);
    const double speed = rng.Uniform(counter++, 0.0, 9.0);
    const Eigen::Vector2d c = T_ego_world * centre_world;
    const double yaw = yaw_world - sc.T_world_ego.yaw_rad;
    sc.obstacles_ego.push_back(
        Car(100 + i, c.x(), c.y(), yaw, speed * Eigen::Vector2d(std::cos(yaw), std::sin(yaw))));
  }
  for (int i = 0; i < 30; ++i) {
    // Parked or moving off the road: redrawn while within 4 m of a route waypoint.
    double r = 0.0, bearing = 0.0;
    do {
      r = rng.Uniform(counter++, 8.0, 60.0);
      bearing = rng.Uniform(counter++, -core::kPi, core::kPi);
    } while (DistanceToWaypoints(sc.route_world,
                                 sc.T_world_ego * Eigen::Vector2d(r * std::cos(bearing),
                                                                  r * std::sin(bearing))) < 4.0);
    const double yaw = rng.Uniform(counter++, -core::kPi, core::kPi);
    const double speed = rng.Uniform(counter++) < 0.5 ? 0.0 : rng.Uniform(counter++, 1.0, 8.0);
    sc.obstacles_ego.push_back(Car(200 + i, r * std::cos(bearing), r * std::sin(bearing), yaw,
                                   speed * Eigen::Vector2d(std::cos(yaw), std::sin(yaw))));
  }
  return sc;
}

}  // namespace jointsim::planning::scene
