// metrics.json's figures from records built by hand (no World): collisions, stop clocks, the
// ego's distance and cases, following distance, headway, clearance and the state hash.

#include "sim/metrics/run_metrics.h"

#include <gtest/gtest.h>

namespace jointsim::sim {
namespace {

constexpr double kTol = 1e-9;
constexpr double kDt = 0.05;

VehicleState At(double x_m, double speed_mps) {
  VehicleState v;
  v.T_world_vehicle = {x_m, 0.0, 0.0};
  v.velocity_world_mps = {speed_mps, 0.0};
  v.speed_mps = speed_mps;
  return v;
}

class RunMetricsTest : public ::testing::Test {
 protected:
  RunMetricsTest() {
    const VehicleModel* sedan = FindVehicleModel("sedan");
    actors_ = {{0, ActorRole::kEgo, sedan}, {1, ActorRole::kNpc, sedan}};
    scenario_.name = "hand_built";
    scenario_.dt_s = kDt;
    facts_.scenario = &scenario_;
    facts_.planner = true;
  }

  // Tick k: the ego 1 m further at 20 m/s, the NPC stopped 50 m ahead (not at a red light), the
  // ego following it at a 45 m gap.
  TickRecord Tick(int k) const {
    TickRecord r;
    r.tick = k;
    r.time_s = k * kDt;
    r.dt_s = kDt;
    r.vehicles = {At(k + 1.0, 20.0), At(50.0, 0.0)};
    r.vehicles_sensed = r.vehicles;
    r.held_by_red = {0, 0};
    r.ego.speed_case = EgoCase::kFollowing;
    return r;
  }
  static EgoEvaluation Following() {
    EgoEvaluation e;
    e.lead_actor = 1;
    e.gap_m = 45.0;
    e.time_headway_s = 45.0 / 20.0;
    e.ttc_s = 45.0 / 20.0;
    e.blocking_actor = 1;
    e.blocking_gap_m = 45.0;
    return e;
  }

  std::vector<Actor> actors_;
  Scenario scenario_;
  RunFacts facts_;
};

TEST_F(RunMetricsTest, FiguresOfThreeTicks) {
  RunMetrics metrics(actors_, At(0.0, 20.0));
  for (int k = 0; k < 3; ++k) {
    TickRecord r = Tick(k);
    if (k == 2) r.contacts.push_back({0.15, 0, -1, SemanticClass::kPole, 1.5});
    metrics.Record(r, Following());
  }
  const auto j = metrics.ToJson(facts_);
  EXPECT_EQ(j["ticks"], 3);
  EXPECT_EQ(j["collisions"]["ego_static"], 1);
  EXPECT_EQ(j["collisions"]["ego_total"], 1);
  EXPECT_EQ(j["collisions"]["npc_npc"], 0);
  EXPECT_NEAR(j["ego"]["distance_m"].get<double>(), 3.0, kTol);
  EXPECT_NEAR(j["ego"]["mean_speed_mps"].get<double>(), 3.0 / 0.15, kTol);
  EXPECT_EQ(j["ego"]["ticks_by_case"]["following"], 3);
  EXPECT_NEAR(j["traffic"]["max_stopped_outside_red_s"].get<double>(), 0.15, kTol);
  EXPECT_EQ(j["traffic"]["max_stopped_outside_red_actor"], 1);
  EXPECT_EQ(j["following_distance"]["samples"], 3);
  EXPECT_NEAR(j["following_distance"]["mean_m"].get<double>(), 45.0, kTol);
  EXPECT_NEAR(j["time_headway"]["min_s"].get<double>(), 2.25, kTol);
  EXPECT_NEAR(j["safety"]["min_gap_m"].get<double>(), 45.0, kTol);
  // Clearance at the last tick: centres 47 m apart, two sedans in line.
  EXPECT_NEAR(j["safety"]["min_clearance_m"].get<double>(), 47.0 - actors_[0].model->length_m,
              1e-6);
  EXPECT_EQ(j["ego"]["route"]["kind"], "random goals");
}

TEST_F(RunMetricsTest, StateHashSeesEveryPose) {
  RunMetrics a(actors_, At(0.0, 20.0)), b(actors_, At(0.0, 20.0));
  TickRecord r = Tick(0);
  a.Record(r, Following());
  r.vehicles[1].T_world_vehicle.yaw_rad = 1e-12;  // the NPC turned by a hair
  b.Record(r, Following());
  EXPECT_NE(a.state_hash(), b.state_hash());
  RunMetrics c(actors_, At(0.0, 20.0));
  c.Record(Tick(0), EgoEvaluation{});  // evaluation never enters the hash
  EXPECT_EQ(a.state_hash(), c.state_hash());
}

TEST_F(RunMetricsTest, RedLightTimeIsNotAStop) {
  RunMetrics metrics(actors_, At(0.0, 0.0));
  for (int k = 0; k < 2; ++k) {
    TickRecord r = Tick(k);
    r.vehicles[0] = At(0.0, 0.0);
    r.held_by_red = {1, 1};
    EgoEvaluation e;
    e.held_by_red = true;
    metrics.Record(r, e);
  }
  const auto j = metrics.ToJson(facts_);
  EXPECT_NEAR(j["traffic"]["max_stopped_outside_red_s"].get<double>(), 0.0, kTol);
  EXPECT_NEAR(j["traffic"]["max_stopped_any_s"].get<double>(), 0.1, kTol);
  EXPECT_NEAR(j["ego"]["time_held_by_red_s"].get<double>(), 0.1, kTol);
  EXPECT_TRUE(j["following_distance"]["mean_m"].is_null());
}

}  // namespace
}  // namespace jointsim::sim
