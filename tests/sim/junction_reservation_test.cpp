// Junction reservation's stateless rules on hand-built junctions and hand-worked numbers
// (default IdmConfig: s0 = 2 m, T = 1.5 s, 2 sqrt(a b) = 3.872983 m/s^2, b = 2.5 m/s^2).

#include "sim/traffic/junction_reservation.h"

#include <gtest/gtest.h>

namespace jointsim::sim {
namespace {

constexpr double kTol = 1e-9;  // m; closed forms in double

Lane MakeLane(int id, LaneKind kind, Eigen::Vector2d from, Eigen::Vector2d to) {
  Lane lane;
  lane.id = id;
  lane.kind = kind;
  lane.centre = core::Polyline({from, to});
  return lane;
}

// Two approaches into one junction, each with one straight connector and an exit lane:
// 0 -> connector 2 -> 4 from the west, 1 -> connector 3 -> 5 from the south (crossing at the
// origin), or, with `parallel_offset_m` > 0, from the west again that far to the left.
Town TwoConnectorJunction(double parallel_offset_m) {
  Town town;
  const double y = parallel_offset_m;
  const bool crossing = parallel_offset_m <= 0.0;
  using V = Eigen::Vector2d;
  town.lanes.push_back(MakeLane(0, LaneKind::kRoad, V(-30, 0), V(-10, 0)));
  town.lanes.push_back(crossing ? MakeLane(1, LaneKind::kRoad, V(0, -30), V(0, -10))
                                : MakeLane(1, LaneKind::kRoad, V(-30, y), V(-10, y)));
  town.lanes.push_back(MakeLane(2, LaneKind::kConnector, V(-10, 0), V(10, 0)));
  town.lanes.push_back(crossing ? MakeLane(3, LaneKind::kConnector, V(0, -10), V(0, 10))
                                : MakeLane(3, LaneKind::kConnector, V(-10, y), V(10, y)));
  town.lanes.push_back(MakeLane(4, LaneKind::kRoad, V(10, 0), V(30, 0)));
  town.lanes.push_back(crossing ? MakeLane(5, LaneKind::kRoad, V(0, 10), V(0, 30))
                                : MakeLane(5, LaneKind::kRoad, V(10, y), V(30, y)));
  for (int k : {0, 1}) {
    town.lane(k).junction_id = 0;
    town.lane(k).successors = {k + 2};
    town.lane(k + 2).junction_id = 0;
    town.lane(k + 2).predecessors = {k};
    town.lane(k + 2).successors = {k + 4};
    town.lane(k + 4).predecessors = {k + 2};
  }
  Junction junction;
  junction.id = 0;
  junction.incoming_lanes = {0, 1};
  junction.connectors = {2, 3};
  town.junctions.push_back(junction);
  return town;
}

TEST(JunctionReservation, CrossingConnectorsConflict) {
  const Town town = TwoConnectorJunction(0.0);
  const auto conflicts = ConnectorConflicts(town, 4.0, 2.0);
  ASSERT_EQ(conflicts.size(), 6u);
  EXPECT_EQ(conflicts[2], std::vector<int>{3});
  EXPECT_EQ(conflicts[3], std::vector<int>{2});
  for (int road : {0, 1, 4, 5}) EXPECT_TRUE(conflicts[static_cast<size_t>(road)].empty());
}

TEST(JunctionReservation, ParallelConnectorsConflictOnlyWhenFootprintsReach) {
  // Centre lines 5 m apart: 2 m wide footprints keep 3 m apart, 6 m wide ones overlap by 1 m.
  const Town town = TwoConnectorJunction(5.0);
  EXPECT_TRUE(ConnectorConflicts(town, 4.0, 2.0)[2].empty());
  EXPECT_EQ(ConnectorConflicts(town, 4.0, 6.0)[2], std::vector<int>{3});
}

TEST(JunctionReservation, ConnectorsFromOneLaneNeverConflict) {
  Town town = TwoConnectorJunction(5.0);
  town.lanes[3].predecessors = {0};  // both connectors leave lane 0: drivers follow each other
  EXPECT_TRUE(ConnectorConflicts(town, 4.0, 6.0)[2].empty());
}

TEST(JunctionReservation, RequestRange) {
  const IdmConfig idm;
  // At rest s* = s0 = 2 m; 2 + 10 < 15, so the floor.
  EXPECT_DOUBLE_EQ(JunctionRequestRangeM(idm, 0.0), kMinRequestRangeM);
  // At 10 m/s: s* to a standing obstacle = 42.819889 m, plus the 10 m margin.
  EXPECT_NEAR(JunctionRequestRangeM(idm, 10.0), 52.81988897471611, kTol);
}

TEST(JunctionReservation, SignalAllowsEntry) {
  constexpr double kB = 2.5;  // comfortable deceleration, m/s^2
  EXPECT_TRUE(SignalAllowsEntry(SignalState::kGreen, 0.0, 50.0, kB));
  EXPECT_FALSE(SignalAllowsEntry(SignalState::kRed, 10.0, 1.0, kB));
  // Yellow at 10 m/s: stopping in 10 m takes 100 / 20 = 5 m/s^2 > b, so go on.
  EXPECT_TRUE(SignalAllowsEntry(SignalState::kYellow, 10.0, 10.0, kB));
  // ... in 40 m takes 1.25 m/s^2 < b, so stop.
  EXPECT_FALSE(SignalAllowsEntry(SignalState::kYellow, 10.0, 40.0, kB));
  // At exactly b (20 m): not more than b, so stop.
  EXPECT_FALSE(SignalAllowsEntry(SignalState::kYellow, 10.0, 20.0, kB));
  // Past the line: the distance is floored at 1 cm, stopping is impossible, go on.
  EXPECT_TRUE(SignalAllowsEntry(SignalState::kYellow, 1.0, -0.5, kB));
  // Standing at the line: stays.
  EXPECT_FALSE(SignalAllowsEntry(SignalState::kYellow, 0.0, 0.0, kB));
}

TEST(JunctionReservation, AnyConflictTaken) {
  const std::vector<int> conflicts = {1, 3};
  std::vector<int> holders(4, 0), blocked(4, 0);
  EXPECT_FALSE(AnyConflictTaken(conflicts, holders, blocked));
  holders[2] = 1;  // not a conflict of ours
  blocked[0] = 1;
  EXPECT_FALSE(AnyConflictTaken(conflicts, holders, blocked));
  holders[3] = 1;
  EXPECT_TRUE(AnyConflictTaken(conflicts, holders, blocked));
  holders[3] = 0;
  blocked[1] = 1;  // an earlier requester waits for connector 1
  EXPECT_TRUE(AnyConflictTaken(conflicts, holders, blocked));
}

TEST(JunctionReservation, ExitRoom) {
  // A 5 m car with s0 = 2 m needs 5 + 2 + 1 = 8 m.
  EXPECT_TRUE(ExitRoomSuffices(8.0, 5.0, 2.0));
  EXPECT_FALSE(ExitRoomSuffices(7.99, 5.0, 2.0));
  EXPECT_TRUE(ExitRoomSuffices(INFINITY, 5.0, 2.0));  // an empty exit
}

}  // namespace
}  // namespace jointsim::sim
