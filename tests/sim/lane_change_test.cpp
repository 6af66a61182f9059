// Lane changes on hand-built straight lanes: which lane is the neighbour, and the lateral
// profile (smoothstep) of the blended pose.

#include "sim/traffic/lane_change.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointsim::sim {
namespace {

constexpr double kTol = 1e-9;  // m, rad; closed forms in double

Lane RoadLane(int id, Eigen::Vector2d from, Eigen::Vector2d to) {
  Lane lane;
  lane.id = id;
  lane.road_id = 0;
  lane.width_m = 3.5;
  lane.centre = core::Polyline({from, to});
  return lane;
}

// One road: lane 0 eastbound at y = 0, lane 1 eastbound at y = 3.5 (its left), lane 2
// westbound at y = -3.5, lane 3 eastbound at y = -3.5 but starting 50 m further east.
Town ThreeLaneRoad() {
  Town town;
  using V = Eigen::Vector2d;
  town.lanes.push_back(RoadLane(0, V(0, 0), V(100, 0)));
  town.lanes.push_back(RoadLane(1, V(0, 3.5), V(100, 3.5)));
  town.lanes.push_back(RoadLane(2, V(100, -3.5), V(0, -3.5)));
  town.lanes.push_back(RoadLane(3, V(50, -3.5), V(150, -3.5)));
  return town;
}

TEST(LaneChange, NeighbourLaneIsBesideAndSameDirection) {
  const Town town = ThreeLaneRoad();
  EXPECT_EQ(NeighbourLane(town, 0, +1), 1);
  EXPECT_EQ(NeighbourLane(town, 1, -1), 0);
  EXPECT_EQ(NeighbourLane(town, 1, +1), -1);
  // Right of lane 0: lane 2 runs the other way, lane 3 starts 50 m further on.
  EXPECT_EQ(NeighbourLane(town, 0, -1), -1);
}

TEST(LaneChange, ConnectorsHaveNoNeighbour) {
  Town town = ThreeLaneRoad();
  town.lanes[0].kind = LaneKind::kConnector;
  EXPECT_EQ(NeighbourLane(town, 0, +1), -1);
}

TEST(LaneChange, SmoothstepWeightAndRate) {
  EXPECT_DOUBLE_EQ(LaneChangeWeight(0.0), 0.0);
  EXPECT_DOUBLE_EQ(LaneChangeWeight(0.25), 0.15625);  // 3/16 - 2/64
  EXPECT_DOUBLE_EQ(LaneChangeWeight(0.5), 0.5);
  EXPECT_DOUBLE_EQ(LaneChangeWeight(1.0), 1.0);
  EXPECT_DOUBLE_EQ(LaneChangeWeightRate(0.0, 4.0), 0.0);  // no lateral speed at the ends
  EXPECT_DOUBLE_EQ(LaneChangeWeightRate(1.0, 4.0), 0.0);
  EXPECT_DOUBLE_EQ(LaneChangeWeightRate(0.5, 4.0), 0.375);  // 6 * 0.25 / 4 1/s
}

TEST(LaneChange, BlendHalfwayIsHalfTheOffsetTurnedTowardTheTarget) {
  const Town town = ThreeLaneRoad();
  // At x = 10 on lane 0 heading east, halfway through a 4 s change to lane 1 at 10 m/s:
  // y = 0.5 * 3.5; lateral speed = 3.5 m * 0.375 1/s = 1.3125 m/s, heading atan2(1.3125, 10).
  const LaneChangePose pose =
      BlendTowardLane({10.0, 0.0, 0.0}, town.lanes[1].centre, 0.5, 4.0, 10.0);
  EXPECT_NEAR(pose.T_world_vehicle.x_m, 10.0, kTol);
  EXPECT_NEAR(pose.T_world_vehicle.y_m, 1.75, kTol);
  EXPECT_NEAR(pose.T_world_vehicle.yaw_rad, 0.13050403311038825, kTol);
  EXPECT_NEAR(pose.target_s_m, 10.0, kTol);
}

TEST(LaneChange, BlendAtTheEndsAndAtACrawl) {
  const Town town = ThreeLaneRoad();
  const core::Polyline& left = town.lanes[1].centre;
  const LaneChangePose start = BlendTowardLane({10.0, 0.0, 0.0}, left, 0.0, 4.0, 10.0);
  EXPECT_NEAR(start.T_world_vehicle.y_m, 0.0, kTol);
  EXPECT_NEAR(start.T_world_vehicle.yaw_rad, 0.0, kTol);
  const LaneChangePose end = BlendTowardLane({10.0, 0.0, 0.0}, left, 1.0, 4.0, 10.0);
  EXPECT_NEAR(end.T_world_vehicle.y_m, 3.5, kTol);
  EXPECT_NEAR(end.T_world_vehicle.yaw_rad, 0.0, kTol);
  // Standing still: the forward speed under atan2 is floored at 0.5 m/s.
  const LaneChangePose crawl = BlendTowardLane({10.0, 0.0, 0.0}, left, 0.5, 4.0, 0.0);
  EXPECT_NEAR(crawl.T_world_vehicle.yaw_rad, std::atan2(1.3125, 0.5), kTol);
}

}  // namespace
}  // namespace jointsim::sim
