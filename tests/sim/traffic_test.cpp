// Traffic behaviour checked tick by tick in whole towns: junction reservation, red lights and
// progress. The towns and the World are the same builders the scenarios and benchmarks use.

#include "sim/traffic/traffic.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "sim/world.h"
#include "tests/sim/traffic_scenario.h"

namespace jointsim::sim {
namespace {

Scenario TownScenario(const std::string& town, int vehicles, double duration_s) {
  return testing::TrafficScenario("traffic_test", town, vehicles, 21, duration_s);
}

TEST(Traffic, ConflictingConnectorsAreNeverOccupiedTogether) {
  World world(TownScenario("junction", 24, 150.0));
  int connector_ticks = 0;
  while (!world.done()) {
    world.Step();
    const auto& drivers = world.drivers();
    for (size_t i = 0; i < drivers.size(); ++i) {
      const Lane& a = world.town().lane(drivers[i].lane_id);
      if (a.kind != LaneKind::kConnector) continue;
      ++connector_ticks;
      const auto& conflicts = world.traffic().ConflictsOf(a.id);
      for (size_t j = i + 1; j < drivers.size(); ++j) {
        const int b = drivers[j].lane_id;
        ASSERT_FALSE(std::binary_search(conflicts.begin(), conflicts.end(), b))
            << "t = " << world.time_s() << ": actors " << i << " and " << j
            << " on conflicting connectors " << a.id << " and " << b;
      }
    }
  }
  EXPECT_GT(connector_ticks, 1000);  // the junction was really used
}

TEST(Traffic, SweptConflictsIncludeTheTownsAndTruckOverhangs) {
  const Town town = BuildTown(TownPreset("junction"));
  const auto conflicts = ConnectorConflicts(town, 7.8, 2.8);
  size_t town_pairs = 0, swept_pairs = 0;
  for (const Lane& lane : town.lanes) {
    const auto& mine = conflicts[static_cast<size_t>(lane.id)];
    for (int c : lane.conflicts) EXPECT_TRUE(std::binary_search(mine.begin(), mine.end(), c));
    town_pairs += lane.conflicts.size();
    swept_pairs += mine.size();
    for (int c : mine) {  // symmetric, same junction, never from the same incoming lane
      const Lane& other = town.lane(c);
      const auto& back = conflicts[static_cast<size_t>(c)];
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), lane.id));
      EXPECT_EQ(other.junction_id, lane.junction_id);
      EXPECT_NE(other.predecessors, lane.predecessors);
    }
  }
  EXPECT_GT(swept_pairs, town_pairs);  // right turns at neighbouring corners, for one
}

TEST(Traffic, NoTwoVehiclesEverOverlapInADenseJunctionTown) {
  for (const uint64_t seed : {1, 6, 7}) {
    Scenario sc = TownScenario("junction", 50, 300.0);
    sc.seed = seed;
    World world(sc);
    while (!world.done()) {
      world.Step();
      const auto& v = world.vehicles();
      for (size_t i = 0; i < v.size(); ++i) {
        const VehicleModel& mi = *world.actors()[i].model;
        const core::OrientedBox a{v[i].T_world_vehicle.translation(), v[i].T_world_vehicle.yaw_rad,
                                  mi.length_m, mi.width_m};
        for (size_t j = i + 1; j < v.size(); ++j) {
          const VehicleModel& mj = *world.actors()[j].model;
          const core::OrientedBox b{v[j].T_world_vehicle.translation(),
                                    v[j].T_world_vehicle.yaw_rad, mj.length_m, mj.width_m};
          ASSERT_FALSE(core::BoxesOverlap(a, b))
              << "seed " << seed << " t = " << world.time_s() << ": actors " << i << " and " << j;
        }
      }
    }
  }
}

TEST(Traffic, NobodyEntersAJunctionOnRed) {
  World world(TownScenario("town10", 50, 150.0));
  const Town& town = world.town();
  std::vector<int> lane_before;
  for (const auto& d : world.drivers()) lane_before.push_back(d.lane_id);
  int entries = 0;
  while (!world.done()) {
    const double t = world.time_s();
    world.Step();
    for (size_t i = 0; i < world.drivers().size(); ++i) {
      const int now = world.drivers()[i].lane_id;
      const Lane& before = town.lane(lane_before[i]);
      lane_before[i] = now;
      if (before.id == now || before.kind != LaneKind::kRoad || before.junction_id < 0) continue;
      const Junction& junction = town.junction(before.junction_id);
      if (junction.traffic_light < 0) continue;
      ++entries;
      // The grant was given at green or yellow; entering may happen a little later, but never
      // after a whole all-red interval of red.
      const TrafficLight& light = town.traffic_light(junction.traffic_light);
      const bool red_now = light.StateFor(before.id, t) == SignalState::kRed;
      const bool red_before = light.StateFor(before.id, t - light.all_red_s) == SignalState::kRed;
      EXPECT_FALSE(red_now && red_before) << "actor " << i << " entered on red at t = " << t;
    }
  }
  EXPECT_GT(entries, 50);
}

TEST(Traffic, EveryVehicleMakesProgressInTown01) {
  World world(TownScenario("town01", 50, 180.0));
  std::vector<double> distance(world.vehicles().size(), 0.0);
  auto last = world.vehicles();
  while (!world.done()) {
    world.Step();
    for (size_t i = 0; i < distance.size(); ++i) {
      distance[i] += (world.vehicles()[i].T_world_vehicle.translation() -
                      last[i].T_world_vehicle.translation())
                         .norm();
    }
    last = world.vehicles();
  }
  for (size_t i = 0; i < distance.size(); ++i) {
    EXPECT_GT(distance[i], 300.0) << "actor " << i << " drove only " << distance[i] << " m";
  }
}

TEST(Traffic, QueueStopsBehindTheLineWithPositiveGaps) {
  World world(TownScenario("town10", 50, 120.0));
  double min_gap = 1e9;
  while (!world.done()) {
    world.Step();
    for (const auto& d : world.drivers()) {
      if (d.leader_actor >= 0) min_gap = std::min(min_gap, d.leader_gap_m);
    }
  }
  EXPECT_GT(min_gap, 1.0);  // IDM standstill gap is 2 m; never bumper to bumper
}

}  // namespace
}  // namespace jointsim::sim
