// Algorithms 1-2: the line-intersection collision check on a straight path, and agreement with
// a literal PopRight implementation of Algorithm 2 on the bench scene.

#include "planning/collision_check.h"

#include <gtest/gtest.h>

#include "planning/local_planner.h"
#include "tests/planning/planner_scene.h"

namespace jointsim::planning {
namespace {

using scene::Car;

// The straight path the planner makes from 2 m waypoints: 0, 0.5, ..., 40 m along +x.
struct StraightPath {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> s;
  StraightPath() {
    for (int i = 0; i <= 80; ++i) {
      points.emplace_back(0.5 * i, 0.0);
      s.push_back(0.5 * i);
    }
  }
};

CollisionResult Check(const core::Obstacles& obstacles, const PlannerConfig& config = {}) {
  static const StraightPath path;
  return CheckCollisions(path.points, path.s, obstacles, config);
}

TEST(CollisionCheck, SideLinesAtHalfWidthPlusMargin) {
  const CollisionResult r = Check({});
  const double half = 0.5 * 1.85 + 0.3;
  ASSERT_EQ(r.left_line_ego.size(), 81u);
  EXPECT_NEAR(r.left_line_ego[10].y(), half, 1e-12);
  EXPECT_NEAR(r.right_line_ego[10].y(), -half, 1e-12);
  EXPECT_FALSE(r.blocked());
  EXPECT_EQ(r.collision_free_path_ego.size(), 81u);
  EXPECT_EQ(r.blocking.index, -1);
}

TEST(CollisionCheck, BoxAcrossThePathCutsBeforeItsNearEdge) {
  // A parked car across the lane, its near edge at x = 20.2 - 0.9 = 19.3.
  const CollisionResult r = Check({Car(42, 20.2, 0.0, 0.5 * core::kPi)});
  ASSERT_TRUE(r.blocked());
  EXPECT_EQ(r.blocking.index, 0);
  EXPECT_EQ(r.blocking.id, 42);
  const double last_x = r.collision_free_path_ego.back().x();
  EXPECT_LT(last_x, 19.3);
  EXPECT_GE(last_x, 19.3 - 0.5);
  EXPECT_NEAR(last_x, 19.0, 1e-12);
  EXPECT_NEAR(r.blocking.distance_along_path_m, 19.3, 1e-9);
  EXPECT_NEAR(r.blocking.distance_euclidean_m, 19.3, 1e-9);
  EXPECT_FALSE(r.blocking.is_lead);  // static
  EXPECT_NEAR(r.blocking.speed_mps, 0.0, 1e-12);
}

TEST(CollisionCheck, BoxOverlappingTheSideLineCutsThere) {
  // Beside the path, its right side at y = 2.0 - 0.9 = 1.1 inside the left side line (1.225):
  // the centre line misses it, the left side line meets its rear edge at x = 17.75.
  const CollisionResult r = Check({Car(5, 20.0, 2.0)});
  ASSERT_TRUE(r.blocked());
  EXPECT_EQ(r.blocking.line, PathLine::kLeft);
  EXPECT_NEAR(r.blocking.point_ego.x(), 17.75, 1e-9);
  EXPECT_NEAR(r.blocking.point_ego.y(), 1.225, 1e-9);
  EXPECT_NEAR(r.blocking.distance_along_path_m, 17.75, 1e-9);
  EXPECT_NEAR(r.blocking.distance_euclidean_m, std::hypot(17.75, 1.225), 1e-9);
  EXPECT_NEAR(r.collision_free_path_ego.back().x(), 17.5, 1e-12);
  // The same on the right.
  const CollisionResult right = Check({Car(6, 20.0, -2.0)});
  ASSERT_TRUE(right.blocked());
  EXPECT_EQ(right.blocking.line, PathLine::kRight);
}

TEST(CollisionCheck, BoxBeyondTheSideLinesDoesNotCut) {
  // Right side at y = 2.2 - 0.9 = 1.3 > 1.225.
  EXPECT_FALSE(Check({Car(5, 20.0, 2.2), Car(6, 20.0, -2.2)}).blocked());
  // A larger lateral margin catches it.
  PlannerConfig wide;
  wide.lateral_margin_m = 0.5;
  EXPECT_TRUE(Check({Car(5, 20.0, 2.2)}, wide).blocked());
}

TEST(CollisionCheck, BoxBeyondTheHorizonDoesNotCut) {
  EXPECT_FALSE(Check({Car(5, 42.5, 0.0)}).blocked());  // rear edge at 40.25 > 40
  EXPECT_TRUE(Check({Car(5, 42.0, 0.0)}).blocked());   // rear edge at 39.75
}

TEST(CollisionCheck, BoxBehindDoesNotCutEvenWhenItsExtensionReachesAhead) {
  // Entirely behind the ego's rear (x < -4.69 / 2): ignored, although it drives at us at
  // 10 m/s and its extension (t_est 2 s) reaches x = 14.25.
  const CollisionResult behind = Check({Car(5, -8.0, 0.0, 0.0, {10.0, 0.0})});
  EXPECT_FALSE(behind.blocked());
  EXPECT_TRUE(behind.bounds.empty());
  // Not entirely behind (its front at -0.75): checked. Its extended box holds the path's
  // start, so, as in Algorithm 2, the first crossing is its extended leading edge at x = 19.25,
  // and it is a lead vehicle driving our way.
  const CollisionResult close = Check({Car(5, -3.0, 0.0, 0.0, {10.0, 0.0})});
  ASSERT_TRUE(close.blocked());
  EXPECT_NEAR(close.blocking.distance_along_path_m, 19.25, 1e-9);
  EXPECT_TRUE(close.blocking.is_lead);
}

TEST(CollisionCheck, NearerOfTwoBoxesWinsWhateverTheOrder) {
  const core::Obstacle far = Car(1, 30.0, 0.0), near = Car(2, 15.0, 0.3);
  for (const auto& list : {core::Obstacles{far, near}, core::Obstacles{near, far}}) {
    const CollisionResult r = Check(list);
    ASSERT_TRUE(r.blocked());
    EXPECT_EQ(r.blocking.id, 2);
    EXPECT_EQ(list[static_cast<size_t>(r.blocking.index)].id, 2);
    EXPECT_NEAR(r.blocking.distance_along_path_m, 12.75, 1e-9);
  }
}

TEST(CollisionCheck, CarAheadSameWayIsALead) {
  // Driving the same way at 8 m/s, slightly yawed: its rear edge (x = 17.75) is the cut.
  const double yaw = 0.1;
  const CollisionResult r =
      Check({Car(9, 20.0, 0.2, yaw, 8.0 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)))});
  ASSERT_TRUE(r.blocked());
  EXPECT_TRUE(r.blocking.is_lead);
  EXPECT_NEAR(r.blocking.speed_mps, 8.0, 1e-12);
  EXPECT_NEAR(r.blocking.yaw_rad, yaw, 1e-12);
  EXPECT_NEAR(r.blocking.heading_difference_rad, yaw, 1e-12);
  EXPECT_NEAR(r.blocking.distance_along_path_m, 17.75, 0.2);
}

TEST(CollisionCheck, CrossingCarIsAnObstacle) {
  // From the right, across the path at 8 m/s: its extension reaches y = -6 + 2.25 + 8.
  const CollisionResult r = Check({Car(3, 20.0, -6.0, 0.5 * core::kPi, {0.0, 8.0})});
  ASSERT_TRUE(r.blocked());
  EXPECT_FALSE(r.blocking.is_lead);
  EXPECT_NEAR(r.blocking.heading_difference_rad, 0.5 * core::kPi, 1e-12);
  EXPECT_NEAR(r.blocking.distance_along_path_m, 19.1, 1e-9);  // its side at x = 20 - 0.9
  // Without the extension it would not reach the path.
  PlannerConfig no_extension;
  no_extension.t_est_s = 0.0;
  EXPECT_FALSE(Check({Car(3, 20.0, -6.0, 0.5 * core::kPi, {0.0, 8.0})}, no_extension).blocked());
}

TEST(CollisionCheck, OncomingCarIsAnObstacleAndSlowLeadIsNot) {
  const CollisionResult oncoming = Check({Car(3, 25.0, 0.0, core::kPi, {-6.0, 0.0})});
  ASSERT_TRUE(oncoming.blocked());
  EXPECT_FALSE(oncoming.blocking.is_lead);
  EXPECT_NEAR(oncoming.blocking.distance_along_path_m, 25.0 - 2.25 - 6.0 * 2.0, 1e-9);  // t_est 2 s
  const CollisionResult crawling = Check({Car(4, 20.0, 0.0, 0.0, {0.3, 0.0})});
  ASSERT_TRUE(crawling.blocked());
  EXPECT_FALSE(crawling.blocking.is_lead);  // 0.3 m/s < lead_min_speed_mps
}

TEST(CollisionCheck, UnconfirmedTracksAreIgnoredByDefault) {
  core::Obstacle tentative = Car(8, 20.0, 0.0);
  tentative.confirmed = false;
  EXPECT_FALSE(Check({tentative}).blocked());
  PlannerConfig config;
  config.use_unconfirmed_obstacles = true;
  EXPECT_TRUE(Check({tentative}, config).blocked());
}

// Algorithm 2 as printed: for each VBoundSet, for each Bound, PopRight while any line of the
// remaining list (path and side lines, trimmed with it) crosses the Bound.
struct Literal {
  size_t kept = 0;
  int index = -1;
};
Literal LiteralAlgorithm2(const std::vector<Eigen::Vector2d>& path, const CollisionResult& r) {
  size_t kept = path.size();
  int v_index = -1;
  const auto intersects = [&](const Segment& bound) {
    for (size_t k = 0; k + 1 < kept; ++k) {
      for (const auto* line : {&path, &r.left_line_ego, &r.right_line_ego}) {
        if (IntersectSegments({(*line)[k], (*line)[k + 1]}, bound)) return true;
      }
    }
    return false;
  };
  for (size_t b = 0; b < r.bounds.size(); ++b) {
    for (const Segment& bound : r.bounds[b].lines) {
      while (kept > 0 && intersects(bound)) {
        --kept;  // PopRight
        v_index = r.bound_obstacle[b];
      }
    }
  }
  return {kept, v_index};
}

TEST(CollisionCheck, AgreesWithLiteralAlgorithm2OnBenchScenes) {
  const PlannerConfig config;
  int blocked_scenes = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const scene::BenchScene sc = scene::MakeBenchScene(seed);
    PlannerInput input;
    input.route_world = sc.route_world;
    input.T_world_ego = sc.T_world_ego;
    input.ego_speed_mps = sc.ego_speed_mps;
    input.obstacles_ego = sc.obstacles_ego;
    const PathResult path = GeneratePath(input, config);
    const Literal literal = LiteralAlgorithm2(path.path_ego, path.collision);
    EXPECT_EQ(path.collision.collision_free_path_ego.size(), literal.kept) << "seed " << seed;
    EXPECT_EQ(path.collision.blocking.index, literal.index) << "seed " << seed;
    blocked_scenes += path.collision.blocked() ? 1 : 0;
  }
  EXPECT_GT(blocked_scenes, 10);  // the scenes exercise the cut
}

}  // namespace
}  // namespace jointsim::planning
