// A World read into a SceneFrame: the state the tick's sensing and planning saw, the cloud and
// the plan of that tick, the signals and the overlay's figures.

#include "sim/render/scene_frame.h"

#include <gtest/gtest.h>

#include "sim/metrics/ego_evaluation.h"
#include "sim/sensing/sensing.h"
#include "sim/world.h"
#include "tests/sim/traffic_scenario.h"

namespace jointsim::sim {
namespace {

TEST(SceneFrame, ShowsTheTickAsSensedAndPlanned) {
  Scenario sc = testing::TrafficScenario("scene_frame", "town01", 10, 5, 5.0);
  sc.perception.source = PerceptionSource::kLidar;
  World world(sc);
  EgoEvaluator evaluator(EgoEvaluationContextOf(world));
  SceneFrame frame;
  world.Step();
  world.Step();
  const TickRecord& record = world.Step();
  const EgoEvaluation ego = evaluator.Evaluate(record);
  FillSceneFrame(world, record, ego, &frame);
  EXPECT_EQ(frame.tick, 2);
  EXPECT_DOUBLE_EQ(frame.time_s, 0.1);
  ASSERT_EQ(frame.vehicles.size(), world.actors().size());
  EXPECT_TRUE(frame.vehicles[0].ego);
  EXPECT_FALSE(frame.vehicles[1].ego);
  for (size_t i = 0; i < frame.vehicles.size(); ++i) {
    EXPECT_EQ(frame.vehicles[i].actor_id, static_cast<int>(i));
    EXPECT_EQ(frame.vehicles[i].model, world.actors()[i].model);
    // Before the step's physics: the poses the lidar scanned.
    EXPECT_EQ(frame.vehicles[i].T_world_vehicle.x_m, record.vehicles_sensed[i].T_world_vehicle.x_m);
  }
  EXPECT_EQ(frame.T_world_ego.x_m, record.vehicles_sensed[0].T_world_vehicle.x_m);
  EXPECT_EQ(world.sensing()->cloud_tick(), frame.tick);
  EXPECT_EQ(frame.cloud.data(), world.sensing()->cloud().data());
  EXPECT_EQ(frame.cloud.size(), world.sensing()->cloud().size());
  EXPECT_EQ(frame.perceived.size(), record.perceived.size());
  EXPECT_EQ(frame.planner_obstacles.size(), record.obstacles.size());
  EXPECT_EQ(frame.path_ego.size(), record.plan.result.path.path_ego.size());
  EXPECT_GT(frame.path_ego.size(), 1u);
  EXPECT_EQ(frame.t_est_s, sc.planner.t_est_s);
  EXPECT_FALSE(frame.signals.empty());  // town01's 4-way junctions are signalised
  EXPECT_EQ(frame.status.speed_case, EgoCaseName(record.ego.speed_case));
  EXPECT_EQ(frame.status.target_speed_mps, record.ego.target_speed_mps);
  EXPECT_EQ(frame.status.tracks, static_cast<int>(record.perceived.size()));
}

TEST(SceneFrame, GroundTruthRunHasNoCloudAndNoPerceivedBoxes) {
  World world(testing::TrafficScenario("scene_frame_gt", "straight", 3, 5, 5.0));
  EgoEvaluator evaluator(EgoEvaluationContextOf(world));
  const TickRecord& record = world.Step();
  SceneFrame frame;
  FillSceneFrame(world, record, evaluator.Evaluate(record), &frame);
  EXPECT_EQ(frame.tick, 0);
  EXPECT_TRUE(frame.cloud.empty());
  EXPECT_TRUE(frame.perceived.empty());
  EXPECT_EQ(frame.status.tracks, -1);
  EXPECT_EQ(frame.planner_obstacles.size(), record.obstacles.size());
  EXPECT_EQ(frame.vehicles.size(), 4u);
}

}  // namespace
}  // namespace jointsim::sim
