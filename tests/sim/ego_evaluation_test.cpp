// The ego's safety evaluation on records built by hand (no World): the true blocker, the gap
// along the path, the lead, phantom and missed blockings, red lights entered.

#include "sim/metrics/ego_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointsim::sim {
namespace {

constexpr double kTol = 1e-9;

const VehicleModel& Sedan() { return *FindVehicleModel("sedan"); }

VehicleState At(double x_m, double y_m, double yaw_rad = 0.0, double speed_mps = 0.0) {
  VehicleState v;
  v.T_world_vehicle = {x_m, y_m, yaw_rad};
  v.velocity_world_mps = {speed_mps * std::cos(yaw_rad), speed_mps * std::sin(yaw_rad)};
  v.speed_mps = speed_mps;
  return v;
}

// A straight path along the ego's x axis, 0.5 m steps, 60 m long.
void StraightPath(planning::PathResult& path) {
  for (int i = 0; i <= 120; ++i) {
    path.path_ego.emplace_back(0.5 * i, 0.0);
    path.path_s_m.push_back(0.5 * i);
  }
}

class EgoEvaluationTest : public ::testing::Test {
 protected:
  EgoEvaluationTest() : town_(BuildTown(TownPreset("straight"))) {
    for (int id = 0; id < 3; ++id)
      actors_.push_back({id, id == 0 ? ActorRole::kEgo : ActorRole::kNpc, &Sedan()});
    context_.town = &town_;
    context_.actors = &actors_;
    context_.planner.ego_length_m = Sedan().length_m;
    context_.planner.ego_width_m = Sedan().width_m;
    // The ego at the origin heading +x; actor 1 20 m ahead on the path at 5 m/s; actor 2 far
    // to the side.
    record_.vehicles_sensed = {At(0, 0), At(20, 0, 0, 5.0), At(10, 30)};
    record_.vehicles = record_.vehicles_sensed;
    record_.held_by_red = {0, 0, 0};
    record_.planned = true;
    StraightPath(record_.plan.result.path);
    const int lane = town_.lanes.front().id;
    record_.ego_lane_before = lane;
    record_.ego_lane_after = lane;
  }

  Town town_;
  std::vector<Actor> actors_;
  EgoEvaluationContext context_;
  TickRecord record_;
};

TEST_F(EgoEvaluationTest, GapAlongAStraightPathIsBumperToBumper) {
  // Rear bumper of the lead at 20 - L/2, the ego's front bumper at L/2.
  const double gap =
      GapAlongPath(record_.plan.result.path.path_ego, record_.plan.result.path.path_s_m, {0, 0, 0},
                   4.0, At(20, 0), 5.0);
  EXPECT_NEAR(gap, 20.0 - 2.5 - 2.0, kTol);
  // A lead beside the path projects onto it: 1 m left of the path changes nothing.
  EXPECT_NEAR(GapAlongPath(record_.plan.result.path.path_ego, record_.plan.result.path.path_s_m,
                           {0, 0, 0}, 4.0, At(20, 1.0), 5.0),
              15.5, kTol);
}

TEST_F(EgoEvaluationTest, GroundTruthBlockerIsThePlannersAndALeadWhenFollowing) {
  auto& blocking = record_.plan.result.path.collision.blocking;
  blocking.index = 0;
  blocking.id = 1;  // ground-truth obstacle ids are actor ids
  record_.ego.speed_case = EgoCase::kFollowing;
  EgoEvaluator evaluator(context_);
  const EgoEvaluation e = evaluator.Evaluate(record_);
  const double expected_gap = 20.0 - Sedan().length_m;  // both halves of a sedan
  EXPECT_EQ(e.blocking_actor, 1);
  EXPECT_NEAR(e.blocking_gap_m, expected_gap, kTol);
  EXPECT_EQ(e.lead_actor, 1);
  EXPECT_NEAR(e.gap_m, expected_gap, kTol);
  EXPECT_DOUBLE_EQ(e.lead_speed_mps, 5.0);
  EXPECT_FALSE(e.phantom_blocking);
  EXPECT_FALSE(e.missed_blocking);
  EXPECT_TRUE(std::isnan(e.time_headway_s));  // the ego stands still: no headway
  EXPECT_TRUE(std::isnan(e.ttc_s));           // ... and is not closing in

  record_.vehicles[0].speed_mps = 10.0;  // after the tick: closing at 5 m/s
  const EgoEvaluation moving = evaluator.Evaluate(record_);
  EXPECT_NEAR(moving.time_headway_s, expected_gap / 10.0, kTol);
  EXPECT_NEAR(moving.ttc_s, expected_gap / 5.0, kTol);
  record_.vehicles[0].speed_mps = 0.0;

  record_.ego.speed_case = EgoCase::kObstacle;  // blocked, but not following it
  const EgoEvaluation blocked = evaluator.Evaluate(record_);
  EXPECT_EQ(blocked.blocking_actor, 1);
  EXPECT_EQ(blocked.lead_actor, -1);
}

TEST_F(EgoEvaluationTest, LidarPerceptionMissedAndPhantomBlockings) {
  context_.obstacles_are_actors = false;
  EgoEvaluator evaluator(context_);
  // Perception found nothing on the path, but actor 1 truly blocks it: missed.
  const EgoEvaluation missed = evaluator.Evaluate(record_);
  EXPECT_TRUE(missed.missed_blocking);
  EXPECT_FALSE(missed.phantom_blocking);
  EXPECT_EQ(missed.blocking_actor, 1);
  EXPECT_NEAR(missed.blocking_gap_m, 20.0 - Sedan().length_m, kTol);

  // A perceived track blocks the path while the true vehicle is gone: phantom.
  record_.vehicles_sensed[1] = At(20, 40);
  auto& blocking = record_.plan.result.path.collision.blocking;
  blocking.index = 0;
  blocking.id = 17;  // a track id, not an actor id
  const EgoEvaluation phantom = evaluator.Evaluate(record_);
  EXPECT_TRUE(phantom.phantom_blocking);
  EXPECT_FALSE(phantom.missed_blocking);
  EXPECT_EQ(phantom.blocking_actor, -1);
}

TEST_F(EgoEvaluationTest, IdmEgoTakesTheDriversLead) {
  record_.planned = false;
  record_.ego.speed_case = EgoCase::kFollowing;
  record_.ego.idm_lead_actor = 1;
  record_.ego.idm_lead_gap_m = 12.5;
  record_.held_by_red = {1, 0, 0};
  EgoEvaluator evaluator(context_);
  const EgoEvaluation e = evaluator.Evaluate(record_);
  EXPECT_EQ(e.lead_actor, 1);
  EXPECT_DOUBLE_EQ(e.gap_m, 12.5);
  EXPECT_DOUBLE_EQ(e.lead_speed_mps, 5.0);
  EXPECT_EQ(e.blocking_actor, -1);
  EXPECT_TRUE(e.held_by_red);
}

TEST(EgoEvaluation, EnteredOnRedOnlyWhenLeavingASignalisedLaneOnRed) {
  const Town town = BuildTown(TownPreset("town01"));  // its 4-way junctions are signalised
  ASSERT_FALSE(town.traffic_lights.empty());
  const Junction& junction = town.junction(town.traffic_lights[0].junction_id);
  const int incoming = junction.incoming_lanes.front();
  const TrafficLight& light = town.traffic_lights[0];
  double red_t = -1.0, green_t = -1.0;
  for (double t = 0.0; t < 120.0 && (red_t < 0 || green_t < 0); t += 0.05) {
    const SignalState s = light.StateFor(incoming, t);
    if (s == SignalState::kRed && red_t < 0) red_t = t;
    if (s == SignalState::kGreen && green_t < 0) green_t = t;
  }
  ASSERT_GE(red_t, 0.0);
  ASSERT_GE(green_t, 0.0);
  const int next = town.lane(incoming).successors.front();
  EXPECT_TRUE(EnteredOnRed(town, incoming, next, red_t));
  EXPECT_FALSE(EnteredOnRed(town, incoming, next, green_t));
  EXPECT_FALSE(EnteredOnRed(town, incoming, incoming, red_t));  // still on the lane
}

}  // namespace
}  // namespace jointsim::sim
