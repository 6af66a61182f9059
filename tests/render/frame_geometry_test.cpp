// The overlay of a frame: what is drawn, in which colour and order, and what is left out.

#include "sim/render/frame_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/render/render_scenes.h"

namespace jointsim::sim {
namespace {

size_t CountColour(const std::vector<ColourVertex>& vertices, Rgba colour) {
  return static_cast<size_t>(std::count_if(
      vertices.begin(), vertices.end(), [&](const ColourVertex& v) { return v.colour == colour; }));
}

// Index of the first vertex of a colour, or the size when there is none.
size_t FirstOf(const std::vector<ColourVertex>& vertices, Rgba colour) {
  return static_cast<size_t>(
      std::find_if(vertices.begin(), vertices.end(),
                   [&](const ColourVertex& v) { return v.colour == colour; }) -
      vertices.begin());
}

TEST(FrameGeometry, BevStyleWidthsArePixels) {
  const OverlayStyle s = BevOverlayStyle(0.1);
  EXPECT_DOUBLE_EQ(s.box_width_m, 0.2);
  EXPECT_DOUBLE_EQ(s.path_width_m, 0.5);
  EXPECT_DOUBLE_EQ(s.path_outline_m, 0.1);
  EXPECT_TRUE(s.truth_boxes);
  EXPECT_FALSE(ChaseOverlayStyle().truth_boxes);
  EXPECT_TRUE(ChaseOverlayStyle().signal_heads);
}

TEST(FrameGeometry, TruthPerceivedPathsAndOrder) {
  render_scenes::KnownScene scene;
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {5, 0}, {10, 0}};
  const std::vector<Eigen::Vector2d> free = {{0, 0}, {5, 0}};
  scene.frame.path_ego = path;
  scene.frame.collision_free_path_ego = free;
  OverlayGeometry out;
  BuildOverlay(scene.frame, BevOverlayStyle(0.1), &out);
  EXPECT_TRUE(out.under_points.empty());                                // no signals
  EXPECT_EQ(CountColour(out.over_points, colours::kGroundTruth), 24u);  // one box, not the ego
  EXPECT_EQ(CountColour(out.over_points, colours::kPerceived), 24u);
  EXPECT_EQ(CountColour(out.over_points, colours::kPath), 12u);
  // The path lies on a dark rim, one pixel wider each side, drawn just before it.
  const size_t path_start = FirstOf(out.over_points, colours::kPath);
  ASSERT_GE(path_start, 12u);
  EXPECT_LT(out.over_points[path_start - 1].colour.r, 20);
  EXPECT_EQ(CountColour(out.over_points, colours::kCollisionFreePath), 6u);
  EXPECT_EQ(CountColour(out.over_points, colours::kVelocityExtension), 0u);  // nothing moves
  EXPECT_EQ(CountColour(out.over_points, colours::kBlocking), 0u);
  // Truth under perceived under the path under the collision-free path.
  EXPECT_LT(FirstOf(out.over_points, colours::kGroundTruth),
            FirstOf(out.over_points, colours::kPerceived));
  EXPECT_LT(FirstOf(out.over_points, colours::kPerceived),
            FirstOf(out.over_points, colours::kPath));
  EXPECT_LT(FirstOf(out.over_points, colours::kPath),
            FirstOf(out.over_points, colours::kCollisionFreePath));
  // The chase view leaves the truth to the meshes.
  BuildOverlay(scene.frame, ChaseOverlayStyle(), &out);
  EXPECT_EQ(CountColour(out.over_points, colours::kGroundTruth), 0u);
}

TEST(FrameGeometry, MovingObstaclesExtendAndTheBlockingOneIsHighlighted) {
  render_scenes::KnownScene scene;
  std::vector<core::Obstacle> obstacles = scene.perceived;
  obstacles[0].velocity_mps = {3.0, 0.0};
  scene.frame.planner_obstacles = obstacles;
  scene.frame.blocking_obstacle = 0;
  scene.frame.blocking_point_ego = {1.0, -4.0};
  OverlayGeometry out;
  BuildOverlay(scene.frame, BevOverlayStyle(0.1), &out);
  EXPECT_EQ(CountColour(out.over_points, colours::kVelocityExtension), 18u);  // three segments
  EXPECT_EQ(CountColour(out.over_points, colours::kBlocking), 24u + 6u);      // outline and square
  // The halo goes under the boxes, the intersection square over them.
  EXPECT_LT(FirstOf(out.over_points, colours::kBlocking),
            FirstOf(out.over_points, colours::kGroundTruth));
  EXPECT_EQ(out.over_points.back().colour, colours::kBlocking);
  // The extension runs along the velocity: 2 s x 3 m/s beyond the box's front.
  float max_x_ego = -1e9f;
  const core::Pose2 T_ego_world = scene.T_world_ego.inverse();
  for (const ColourVertex& v : out.over_points) {
    if (v.colour != colours::kVelocityExtension) continue;
    max_x_ego =
        std::max(max_x_ego, static_cast<float>((T_ego_world * Eigen::Vector2d(v.x, v.y)).x()));
  }
  const auto corners = obstacles[0].box.Corners();
  const double front_x = std::max(corners[1].x(), corners[2].x());
  EXPECT_NEAR(max_x_ego, front_x + 6.0, 0.2);
}

TEST(FrameGeometry, SignalsAreStopLinesAndInTheChaseViewHeads) {
  render_scenes::KnownScene scene;
  scene.frame.signals = {{{30.0, 10.0}, 0.0, 3.5, SignalState::kGreen},
                         {{10.0, 30.0}, 1.0, 3.5, SignalState::kRed}};
  OverlayGeometry out;
  BuildOverlay(scene.frame, BevOverlayStyle(0.1), &out);
  EXPECT_EQ(CountColour(out.under_points, SignalColour(SignalState::kGreen)), 6u);
  EXPECT_EQ(CountColour(out.under_points, SignalColour(SignalState::kRed)), 6u);
  BuildOverlay(scene.frame, ChaseOverlayStyle(), &out);
  EXPECT_EQ(CountColour(out.under_points, SignalColour(SignalState::kRed)), 6u + 36u);  // a head
  EXPECT_EQ(out.under_points.size(), 2 * (6u + 36u + 36u));  // and its pole
}

}  // namespace
}  // namespace jointsim::sim
