// The whole local planner on the bench builders: path, collision-free path, target pose and
// speed decision together.

#include "planning/local_planner.h"

#include <gtest/gtest.h>

#include "core/polyline.h"
#include "tests/planning/planner_scene.h"

namespace jointsim::planning {
namespace {

struct Fixture {
  std::vector<Eigen::Vector2d> route = scene::TurnRoute(80.0, 25.0, 0.5 * core::kPi);
  core::Obstacles obstacles;
  PlannerInput Input(const core::Pose2& T_world_ego, double speed) const {
    PlannerInput input;
    input.route_world = route;
    input.T_world_ego = T_world_ego;
    input.ego_speed_mps = speed;
    input.speed_limit_mps = 8.33;
    input.obstacles_ego = obstacles;
    return input;
  }
};

TEST(LocalPlanner, FreeRoadIntoTheTurn) {
  const Fixture f;
  const core::Pose2 T_world_ego{60.0, 0.0, 0.0};  // 20 m before the turn, at 8 m/s
  const PlannerResult r = PlanLocal(f.Input(T_world_ego, 8.0), PlannerConfig{});
  EXPECT_EQ(r.path.waypoints.m, 23u);
  EXPECT_FALSE(r.path.collision.blocked());
  EXPECT_EQ(r.path.collision.collision_free_path_ego.size(), r.path.path_ego.size());
  // 46 m of route after the ego's waypoint (the origin is on it): the path's arc length.
  EXPECT_NEAR(r.path.collision_free_length_m, 46.0, 0.3);
  EXPECT_NEAR(r.path.path_ego.front().norm(), 0.0, 1e-12);
  // Every path point lies on the route (within the spline's corner cutting).
  const core::Polyline route_world(f.route);
  for (const auto& p : r.path.path_ego) {
    EXPECT_LT(route_world.Project(T_world_ego * p).distance_m, 0.1);
  }
  // Target pose 0.9 s * 8 m/s = 7.2 m ahead on the straight, facing +x.
  EXPECT_NEAR(r.path.target_distance_m, 7.2, 1e-12);
  EXPECT_NEAR(r.path.target_pose_ego.x_m, 7.2, 0.01);
  EXPECT_NEAR(r.path.target_pose_ego.y_m, 0.0, 1e-6);
  EXPECT_NEAR(r.path.target_pose_world.x_m, 67.2, 0.01);
  EXPECT_NEAR(r.path.target_pose_ego.yaw_rad, 0.0, 1e-6);
  // Free road at 8 m/s under 8.33: v + a_max dt.
  EXPECT_EQ(r.speed.speed_case, SpeedCase::kFree);
  EXPECT_NEAR(r.speed.target_speed_mps, 8.125, 1e-9);
}

TEST(LocalPlanner, TargetPoseInTheTurnFacesAlongIt) {
  const Fixture f;
  // In the arc, 45 degrees through it, facing along the route.
  const double a = 0.25 * core::kPi;
  const core::Pose2 T_world_ego{80.0 + 25.0 * std::sin(a), 25.0 * (1.0 - std::cos(a)), a};
  const PlannerResult r = PlanLocal(f.Input(T_world_ego, 5.0), PlannerConfig{});
  // 4.5 m further along a 25 m radius: 0.18 rad more heading.
  EXPECT_NEAR(r.path.target_pose_world.yaw_rad, a + 4.5 / 25.0, 0.03);
  const core::Polyline route_world(f.route);
  const Eigen::Vector2d target = r.path.target_pose_world.translation();
  EXPECT_LT(route_world.Project(target).distance_m, 0.1);
}

TEST(LocalPlanner, LeadVehicleOnTheRouteIsFollowed) {
  Fixture f;
  f.obstacles = {scene::Car(77, 20.0, 0.0, 0.0, {6.0, 0.0})};  // 20 m ahead at 6 m/s
  const PlannerResult r = PlanLocal(f.Input({40.0, 0.0, 0.0}, 8.0), PlannerConfig{});
  ASSERT_TRUE(r.path.collision.blocked());
  EXPECT_EQ(r.path.collision.blocking.id, 77);
  EXPECT_TRUE(r.path.collision.blocking.is_lead);
  EXPECT_NEAR(r.path.collision.blocking.distance_along_path_m, 17.75, 1e-6);
  EXPECT_NEAR(r.path.collision_free_length_m, 17.5, 1e-6);
  EXPECT_EQ(r.speed.speed_case, SpeedCase::kFollowing);
  // d_lead runs from the ego's front bumper: 17.75 - 4.69 / 2 = 15.405 m.
  const double d_safe = 64.0 / 6.86 + 5.0;
  EXPECT_NEAR(r.speed.target_speed_mps, 6.0 + 0.3 * (15.405 - d_safe), 1e-6);
}

TEST(LocalPlanner, ParkedCarIsAnObstacle) {
  Fixture f;
  f.obstacles = {scene::Car(5, 25.0, 0.3)};
  const PlannerResult r = PlanLocal(f.Input({40.0, 0.0, 0.0}, 8.0), PlannerConfig{});
  EXPECT_EQ(r.speed.speed_case, SpeedCase::kObstacle);
  const double d_safe = 64.0 / 6.86 + 5.0;  // d_obs from the front bumper: 22.75 - 2.345
  EXPECT_NEAR(r.speed.target_speed_mps, 3.0 + (20.405 - d_safe) / d_safe * 3.0, 1e-6);
  // The target pose stays on the collision-free path.
  EXPECT_LE(r.path.target_distance_m, r.path.collision_free_length_m);
}

TEST(LocalPlanner, StopLineAhead) {
  const Fixture f;
  PlannerInput input = f.Input({40.0, 0.0, 0.0}, 8.0);
  input.stop_distance_m = 15.0;
  const PlannerResult r = PlanLocal(input, PlannerConfig{});
  EXPECT_EQ(r.speed.speed_case, SpeedCase::kStop);
  EXPECT_NEAR(r.speed.target_speed_mps, std::sqrt(2.0 * 2.0 * (15.0 - 3.35)), 1e-9);
}

TEST(LocalPlanner, OffsetEgoPathLeadsBackOntoTheRoute) {
  const Fixture f;
  const core::Pose2 T_world_ego{40.0, 1.0, 0.0};  // 1 m left of the route
  const PlannerResult r = PlanLocal(f.Input(T_world_ego, 5.0), PlannerConfig{});
  EXPECT_NEAR(r.path.path_ego.front().norm(), 0.0, 1e-12);
  // The waypoint beside the ego (x = 40, 1 m to its right) is not ahead and is dropped: the
  // path merges through the next one and ends on the last kept one.
  EXPECT_NEAR((r.path.waypoints.points_ego[1] - Eigen::Vector2d(2.0, -1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.path.path_ego.back() - r.path.waypoints.points_ego.back()).norm(), 0.0, 1e-9);
  const core::Polyline route_world(f.route);
  EXPECT_LT(route_world.Project(T_world_ego * r.path.path_ego[20]).distance_m, 0.1);  // 10 m on
  EXPECT_LT(r.path.target_pose_ego.y_m, 0.0);  // steering back toward it
}

TEST(LocalPlanner, RouteEndShortensThePath) {
  const Fixture f;
  const Eigen::Vector2d last = f.route.back();
  const core::Pose2 T_world_ego{last.x(), last.y() - 10.0, 0.5 * core::kPi};
  const PlannerResult r = PlanLocal(f.Input(T_world_ego, 5.0), PlannerConfig{});
  EXPECT_NEAR(r.path.collision_free_length_m, 10.0, 0.3);
  EXPECT_LT(r.path.waypoints.count, r.path.waypoints.m);
}

TEST(LocalPlanner, DeterministicAndSplitEqualsCombined) {
  const scene::BenchScene sc = scene::MakeBenchScene(3);
  PlannerInput input;
  input.route_world = sc.route_world;
  input.T_world_ego = sc.T_world_ego;
  input.ego_speed_mps = sc.ego_speed_mps;
  input.obstacles_ego = sc.obstacles_ego;
  const PlannerConfig config;
  const PlannerResult a = PlanLocal(input, config);
  const PathResult path = GeneratePath(input, config);
  const SpeedResult speed = PlanSpeed(path, input, config);
  ASSERT_EQ(a.path.path_ego.size(), path.path_ego.size());
  for (size_t i = 0; i < path.path_ego.size(); ++i) {
    EXPECT_EQ(a.path.path_ego[i], path.path_ego[i]);  // bit-identical
  }
  EXPECT_EQ(a.path.collision.blocking.index, path.collision.blocking.index);
  EXPECT_EQ(a.speed.target_speed_mps, speed.target_speed_mps);
  EXPECT_EQ(a.speed.speed_case, speed.speed_case);
}

TEST(LocalPlanner, LookaheadDistance) {
  const PlannerConfig config;
  EXPECT_DOUBLE_EQ(LookaheadDistance(0.0, config), 3.0);
  EXPECT_DOUBLE_EQ(LookaheadDistance(10.0, config), 9.0);
}

}  // namespace
}  // namespace jointsim::planning
