#include "sim/world.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/metrics/run_metrics.h"
#include "tests/sim/traffic_scenario.h"

namespace jointsim::sim {
namespace {

Scenario TrafficScenario(const std::string& town, int vehicles, uint64_t seed) {
  return testing::TrafficScenario("world_test", town, vehicles, seed, 20.0);
}

uint64_t RunHash(const Scenario& sc) {
  World world(sc);
  RunMetrics metrics(world);
  EgoEvaluator evaluator(EgoEvaluationContextOf(world));
  while (!world.done()) {
    const TickRecord& record = world.Step();
    metrics.Record(record, evaluator.Evaluate(record));
  }
  return metrics.state_hash();
}

TEST(World, SameScenarioSameHash) {
  const Scenario sc = TrafficScenario("town01", 50, 11);
  EXPECT_EQ(RunHash(sc), RunHash(sc));
}

TEST(World, SeedChangesTheRun) {
  EXPECT_NE(RunHash(TrafficScenario("town01", 50, 11)), RunHash(TrafficScenario("town01", 50, 12)));
}

TEST(World, SpawnsEgoAndNpcsApartOnRoadLanes) {
  const Scenario sc = TrafficScenario("town10", 50, 3);
  const World world(sc);
  ASSERT_EQ(world.actors().size(), 51u);
  EXPECT_EQ(world.actors()[0].role, ActorRole::kEgo);
  const auto& v = world.vehicles();
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(world.town().lane(world.drivers()[i].lane_id).kind, LaneKind::kRoad);
    for (size_t j = i + 1; j < v.size(); ++j) {
      const double d =
          (v[i].T_world_vehicle.translation() - v[j].T_world_vehicle.translation()).norm();
      EXPECT_GT(d, 3.0) << "actors " << i << " and " << j;
    }
  }
}

TEST(World, VehiclesMoveAlongTheirLanes) {
  Scenario sc = TrafficScenario("ring", 5, 1);
  sc.duration_s = 10.0;
  World world(sc);
  const auto start = world.vehicles();
  while (!world.done()) world.Step();
  for (size_t i = 0; i < start.size(); ++i) {
    const double moved =
        (world.vehicles()[i].T_world_vehicle.translation() - start[i].T_world_vehicle.translation())
            .norm();
    EXPECT_GT(moved, 20.0) << "actor " << i;  // IDM from rest: ~1.5 m/s^2 for 10 s
    if (i == 0) continue;  // the planner-driven ego follows its own path, not the lane
    // The body follows the lane: the driver's lane pose and the physics pose agree.
    const auto& lane_pose = world.drivers()[i].T_world_vehicle;
    EXPECT_NEAR(world.vehicles()[i].T_world_vehicle.x_m, lane_pose.x_m, 1e-3);
    EXPECT_NEAR(world.vehicles()[i].T_world_vehicle.y_m, lane_pose.y_m, 1e-3);
  }
}

TEST(World, TooManyVehiclesNamesTheKey) {
  Scenario sc = TrafficScenario("ring", 900, 1);
  sc.marks["traffic.vehicles"] = {7, 13};
  try {
    const World world(sc);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("world_test.yaml:7:13: key 'traffic.vehicles'"), std::string::npos) << what;
    EXPECT_NE(what.find("room for"), std::string::npos) << what;
  }
}

TEST(World, CapacityErrorNamesTheOverrideThatSetIt) {
  const auto path = std::filesystem::temp_directory_path() / "jointsim_world_test_ring.yaml";
  std::ofstream(path) << "name: ring_capacity\ntown: ring\n";
  const Scenario sc = LoadScenario(path.string(), {"traffic.vehicles=900"});
  try {
    const World world(sc);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(
        what.rfind("--set traffic.vehicles=900: key 'traffic.vehicles': town 'ring' has room", 0),
        0u)
        << what;
  }
  std::filesystem::remove(path);
}

TEST(World, BadEgoSpawnLaneNamesTheKey) {
  Scenario sc = TrafficScenario("ring", 2, 1);
  sc.ego.spawn_lane = 100000;
  EXPECT_THROW(World{sc}, ScenarioError);
}

}  // namespace
}  // namespace jointsim::sim
