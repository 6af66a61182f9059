// Eqs. 9-12: the ego-frame transform, the braking distance and the waypoint window.

#include "planning/waypoints.h"

#include <gtest/gtest.h>

#include "tests/planning/planner_scene.h"

namespace jointsim::planning {
namespace {

constexpr double kTol = 1e-9;

TEST(Waypoints, EgoFrameOfKnownPoints) {
  // Ego at (10, 5) facing +y: ahead is +y, its left is -x.
  const core::Pose2 T_world_ego{10.0, 5.0, 0.5 * core::kPi};
  const std::vector<Eigen::Vector2d> world = {{10, 7}, {8, 5}, {12, 5}, {10, 3}, {10, 5}};
  const auto ego = ToEgoFrame(world, T_world_ego);
  ASSERT_EQ(ego.size(), 5u);
  EXPECT_NEAR(ego[0].x(), 2.0, kTol);  // ahead
  EXPECT_NEAR(ego[0].y(), 0.0, kTol);
  EXPECT_NEAR(ego[1].x(), 0.0, kTol);  // left
  EXPECT_NEAR(ego[1].y(), 2.0, kTol);
  EXPECT_NEAR(ego[2].x(), 0.0, kTol);  // right
  EXPECT_NEAR(ego[2].y(), -2.0, kTol);
  EXPECT_NEAR(ego[3].x(), -2.0, kTol);  // behind
  EXPECT_NEAR(ego[3].y(), 0.0, kTol);
  EXPECT_NEAR(ego[4].norm(), 0.0, kTol);  // the ego itself is the origin
}

TEST(Waypoints, EgoFrameRotatedAndShifted) {
  // Ego at (-3, 4) facing 45 degrees: the world point 1 m along that heading is (1, 0).
  const core::Pose2 T_world_ego{-3.0, 4.0, 0.25 * core::kPi};
  const double h = std::sqrt(0.5);
  const std::vector<Eigen::Vector2d> world = {{-3.0 + h, 4.0 + h}, {-3.0 - h, 4.0 + h}};
  const auto ego = ToEgoFrame(world, T_world_ego);
  EXPECT_NEAR(ego[0].x(), 1.0, kTol);
  EXPECT_NEAR(ego[0].y(), 0.0, kTol);
  EXPECT_NEAR(ego[1].x(), 0.0, kTol);
  EXPECT_NEAR(ego[1].y(), 1.0, kTol);
}

TEST(Waypoints, BrakingDistanceBothForms) {
  PlannerConfig config;
  const double two_mu_g = 2.0 * 0.35 * 9.8;                            // 6.86 m/s^2
  EXPECT_NEAR(BrakingDistance(10.0, config), 100.0 / two_mu_g, kTol);  // 14.577 m
  EXPECT_NEAR(BrakingDistance(-10.0, config), 100.0 / two_mu_g, kTol);
  config.braking_distance_squared = false;                            // as printed: v / (2 mu g)
  EXPECT_NEAR(BrakingDistance(10.0, config), 10.0 / two_mu_g, kTol);  // 1.458 m
}

TEST(Waypoints, CountFromSpeed) {
  const PlannerConfig config;                   // d_wp 2 m, f_safe 1.5, min horizon 30 m
  EXPECT_EQ(WaypointCount(0.0, config), 23u);   // d = 30: 22.5 -> 23
  EXPECT_EQ(WaypointCount(10.0, config), 23u);  // d_brake 14.6 < 30
  EXPECT_EQ(WaypointCount(15.0, config), 25u);  // d_brake 32.80: 24.6 -> 25
  EXPECT_EQ(WaypointCount(20.0, config), 44u);  // d_brake 58.31: 43.7 -> 44
  PlannerConfig printed = config;
  printed.braking_distance_squared = false;
  EXPECT_EQ(WaypointCount(20.0, printed), 23u);  // d_brake 2.9 m: the horizon floor rules
  PlannerConfig no_floor = config;
  no_floor.min_horizon_m = 0.0;
  EXPECT_EQ(WaypointCount(10.0, no_floor), 11u);  // 14.577 / 2 * 1.5 = 10.93 -> 11
}

TEST(Waypoints, DropsWaypointsBehindAndKeepsM) {
  const auto route = scene::StraightRoute({-20.0, 0.0}, 120.0);  // x = -20, -18, ..., 100
  const PlannerConfig config;
  const core::Pose2 T_world_ego{0.9, 0.0, 0.0};  // just past the waypoint at x = 0 (index 10)
  const EgoWaypoints w = SelectEgoWaypoints(route, T_world_ego, 10.0, config);
  EXPECT_EQ(w.closest_index, 10u);
  EXPECT_EQ(w.first_index, 11u);  // the closest one is already behind
  EXPECT_EQ(w.m, 23u);
  EXPECT_EQ(w.count, 23u);
  ASSERT_EQ(w.points_ego.size(), 24u);  // the ego origin, then m waypoints
  EXPECT_NEAR(w.points_ego[0].norm(), 0.0, kTol);
  EXPECT_NEAR(w.points_ego[1].x(), 1.1, kTol);
  EXPECT_NEAR(w.points_ego.back().x(), 1.1 + 22 * 2.0, kTol);
  EXPECT_TRUE(w.braking_distance_squared);
  EXPECT_NEAR(w.braking_distance_m, 14.5773, 1e-4);
  EXPECT_NEAR(w.horizon_m, 30.0, kTol);
}

TEST(Waypoints, KeepsClosestWhenAheadButDropsNearDuplicate) {
  const auto route = scene::StraightRoute({-20.0, 0.0}, 120.0);
  const PlannerConfig config;
  // 0.8 m before the waypoint at x = 0: it is ahead and kept.
  EgoWaypoints w = SelectEgoWaypoints(route, {-0.8, 0.0, 0.0}, 5.0, config);
  EXPECT_EQ(w.closest_index, 10u);
  EXPECT_EQ(w.first_index, 10u);
  EXPECT_NEAR(w.points_ego[1].x(), 0.8, kTol);
  // 0.3 m before it: closer than min_first_waypoint_gap_m to the origin, dropped.
  w = SelectEgoWaypoints(route, {-0.3, 0.0, 0.0}, 5.0, config);
  EXPECT_EQ(w.first_index, 11u);
  EXPECT_NEAR(w.points_ego[1].x(), 2.3, kTol);
  // 1 m beside it: not ahead (x = 0 in the ego frame), dropped; the path merges further on.
  w = SelectEgoWaypoints(route, {0.0, 1.0, 0.0}, 5.0, config);
  EXPECT_EQ(w.closest_index, 10u);
  EXPECT_EQ(w.first_index, 11u);
  EXPECT_NEAR(w.points_ego[1].y(), -1.0, kTol);
}

TEST(Waypoints, RouteEndKeepsWhatIsLeft) {
  const auto route = scene::StraightRoute({0.0, 0.0}, 40.0);  // 21 waypoints, x = 0..40
  const EgoWaypoints w = SelectEgoWaypoints(route, {31.2, 0.0, 0.0}, 10.0, PlannerConfig{});
  EXPECT_EQ(w.first_index, 16u);  // x = 32, the closest, still ahead
  EXPECT_EQ(w.count, 5u);         // 32, 34, ..., 40
  // Past the last waypoint nothing is left but the origin.
  const EgoWaypoints past = SelectEgoWaypoints(route, {41.0, 0.0, 0.0}, 10.0, PlannerConfig{});
  EXPECT_EQ(past.count, 0u);
  EXPECT_EQ(past.points_ego.size(), 1u);
}

TEST(Waypoints, SearchStartsAtHint) {
  // A route that comes back past its start: from the hint on, the later pass is found.
  std::vector<Eigen::Vector2d> route = scene::StraightRoute({0.0, 0.0}, 20.0);
  for (int i = 10; i >= 0; --i) route.emplace_back(2.0 * i, 0.5);
  EXPECT_EQ(ClosestWaypoint(route, {4.0, 0.1}), 2u);
  EXPECT_EQ(ClosestWaypoint(route, {4.0, 0.1}, 11), 19u);
}

}  // namespace
}  // namespace jointsim::planning
