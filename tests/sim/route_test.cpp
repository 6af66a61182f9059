#include "sim/route/route.h"

#include <gtest/gtest.h>

namespace jointsim::sim {
namespace {

// Checks that consecutive lanes of a path are linked in the lane graph.
void ExpectConnected(const Town& town, const std::vector<int>& path) {
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const auto& succ = town.lane(path[i]).successors;
    EXPECT_NE(std::find(succ.begin(), succ.end(), path[i + 1]), succ.end())
        << path[i] << " -> " << path[i + 1];
  }
}

TEST(FindLanePath, ConnectsEveryRoadLaneInTown01) {
  const Town town = BuildTown(TownPreset("town01"));
  int checked = 0;
  for (const Lane& to : town.lanes) {
    if (to.kind != LaneKind::kRoad || to.id == 0) continue;
    const auto path = FindLanePath(town, 0, to.id);
    ASSERT_TRUE(path.has_value()) << "no path 0 -> " << to.id;
    EXPECT_EQ(path->front(), 0);
    EXPECT_EQ(path->back(), to.id);
    ExpectConnected(town, *path);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(FindLanePath, IsShortestOnTheRing) {
  const Town town = BuildTown(TownPreset("ring"));
  // A one-lane-each-way ring: from a lane to itself is the lane alone, and the path to any
  // successor is one step.
  const int lane = 0;
  EXPECT_EQ(FindLanePath(town, lane, lane)->size(), 1u);
  const int next = town.lanes[0].successors.front();
  if (next != lane) {
    EXPECT_EQ(FindLanePath(town, lane, next)->size(), 2u);
  }
}

TEST(Route, WaypointsEveryTwoMetresAlongTheLanes) {
  const Town town = BuildTown(TownPreset("town01"));
  const auto path = FindLanePath(town, 0, town.lanes[0].successors.front());
  ASSERT_TRUE(path.has_value());
  const Route route = MakeRoute(town, *path, 5.0, town.lane(path->back()).centre.length() - 1.0);
  std::vector<Eigen::Vector2d> wps;
  route.Waypoints(town, 5.0, 60.0, 2.0, wps);
  ASSERT_GE(wps.size(), 29u);
  for (size_t i = 0; i + 1 < wps.size(); ++i) {
    // Chords of a 2 m arc: at most 2 m, and on curves of radius >= 5 m at least 1.9 m.
    const double d = (wps[i + 1] - wps[i]).norm();
    EXPECT_LE(d, 2.0 + 1e-9);
    EXPECT_GE(d, 1.9);
  }
  EXPECT_NEAR((wps.front() - town.lanes[0].centre.PointAt(6.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(route.length_m(), route.goal_s_m - 5.0, 1e-12);
}

}  // namespace
}  // namespace jointsim::sim
