// Eqs. 16-22: each speed case against its formula worked by hand, the bounds, the safe cap.

#include "planning/speed_planner.h"

#include <gtest/gtest.h>

namespace jointsim::planning {
namespace {

constexpr double kTol = 1e-9;
constexpr double kTwoMuG = 2.0 * 0.35 * 9.8;  // 6.86 m/s^2

SpeedQuery Query(double v, double limit, double d_pose) {
  SpeedQuery q;
  q.ego_speed_mps = v;
  q.speed_limit_mps = limit;
  q.d_pose_m = d_pose;
  return q;
}

SpeedQuery Blocked(SpeedQuery q, double distance, double speed, bool lead) {
  q.blocked = true;
  q.obstacle_distance_m = distance;
  q.obstacle_speed_mps = speed;
  q.obstacle_is_lead = lead;
  return q;
}

TEST(SpeedPlanner, FreeRoad) {
  const PlannerConfig config;
  // d_reach = 5 * 0.05 + 2.5 * 0.05^2 / 2 = 0.253125; v_n = 5 + (20 - 0.253125) * 0.05.
  const SpeedResult r = PlanSpeed(Query(5.0, 10.0, 20.0), config);
  EXPECT_EQ(r.speed_case, SpeedCase::kFree);
  EXPECT_NEAR(r.d_reach_m, 0.253125, kTol);
  EXPECT_NEAR(r.v_n_mps, 5.98734375, kTol);
  EXPECT_NEAR(r.v_pre_mps, 5.98734375, kTol);
  EXPECT_NEAR(r.v_reach_mps, 6.0, kTol);  // 5.125 raised to v_init
  EXPECT_EQ(r.bound, SpeedBound::kNone);
  EXPECT_NEAR(r.target_speed_mps, 5.98734375, kTol);
  EXPECT_FALSE(r.v_obs_mps || r.v_platoon_mps || r.v_stop_mps);
  EXPECT_TRUE(std::isinf(r.v_safe_mps));
}

TEST(SpeedPlanner, FreeRoadCappedByTheLimit) {
  const PlannerConfig config;
  EXPECT_NEAR(FreeSpeed(8.0, 40.0, 8.33, config), 8.33, kTol);
  // At 8 m/s: v_n = 8 + (40 - 0.403125) * 0.05 = 9.98 -> 8.33; v_reach = 8.125.
  const SpeedResult r = PlanSpeed(Query(8.0, 8.33, 40.0), config);
  EXPECT_NEAR(r.v_pre_mps, 8.33, kTol);
  EXPECT_NEAR(r.v_reach_mps, 8.125, kTol);
  EXPECT_EQ(r.bound, SpeedBound::kReach);
  EXPECT_NEAR(r.target_speed_mps, 8.125, kTol);
}

PlannerConfig Comfort35() {
  PlannerConfig config;
  config.comfort_decel_mps2 = 3.5;  // the arithmetic below was worked with 3.5 m/s^2
  return config;
}

TEST(SpeedPlanner, ObstacleCase) {
  const PlannerConfig config = Comfort35();
  // v = 8: d_brake = 64 / 6.86, d_safe = d_brake + 5; v_obs = 3 + (30 - d_safe) / d_safe * 3.
  const double d_safe = 64.0 / kTwoMuG + 5.0;
  const double v_obs = 3.0 + (30.0 - d_safe) / d_safe * 3.0;  // 6.2808
  EXPECT_NEAR(ObstacleSpeed(8.0, 30.0, config), v_obs, kTol);
  const SpeedResult r = PlanSpeed(Blocked(Query(8.0, 15.0, 30.0), 30.0, 0.0, false), config);
  EXPECT_EQ(r.speed_case, SpeedCase::kObstacle);
  EXPECT_NEAR(r.d_safe_m, d_safe, kTol);
  EXPECT_NEAR(*r.v_obs_mps, v_obs, kTol);
  EXPECT_NEAR(r.target_speed_mps, v_obs, kTol);
  EXPECT_NEAR(r.v_safe_mps, std::sqrt(2.0 * 3.5 * 25.0), kTol);
  EXPECT_FALSE(r.safe_cap_active);
  // At d_obs = d_safe the speed is v_appr.
  EXPECT_NEAR(ObstacleSpeed(8.0, d_safe, config), 3.0, kTol);
}

TEST(SpeedPlanner, FollowingCase) {
  const PlannerConfig config = Comfort35();  // w 6, dt 0.05
  // v = 8, lead at 7 m/s, 15 m ahead: v_platoon = 7 + 6 (15 - d_safe) 0.05 = 7.2012.
  const double d_safe = 64.0 / kTwoMuG + 5.0;
  const double v_platoon = 7.0 + 6.0 * (15.0 - d_safe) * 0.05;
  EXPECT_NEAR(PlatoonSpeed(8.0, 7.0, 15.0, config), v_platoon, kTol);
  const SpeedResult r = PlanSpeed(Blocked(Query(8.0, 15.0, 15.0), 15.0, 7.0, true), config);
  EXPECT_EQ(r.speed_case, SpeedCase::kFollowing);
  EXPECT_NEAR(*r.v_platoon_mps, v_platoon, kTol);
  EXPECT_FALSE(r.v_obs_mps);
  EXPECT_NEAR(r.target_speed_mps, v_platoon, kTol);
  EXPECT_FALSE(r.safe_cap_active);  // sqrt(2 * 3.5 * 10) = 8.37
}

TEST(SpeedPlanner, FarLeadLeavesTheFreeSpeedBinding) {
  const PlannerConfig config;
  // Lead 40 m ahead at 8 m/s: v_platoon = 8 + 0.3 (40 - 14.33) = 15.7 > v_n = 8.33.
  const SpeedResult r = PlanSpeed(Blocked(Query(8.0, 8.33, 40.0), 40.0, 8.0, true), config);
  EXPECT_EQ(r.speed_case, SpeedCase::kFree);
  EXPECT_GT(*r.v_platoon_mps, 15.0);
  EXPECT_NEAR(r.v_pre_mps, 8.33, kTol);
}

TEST(SpeedPlanner, StopCase) {
  const PlannerConfig config;  // stop decel 2, stop offset 3.35
  // Stop line 12 m ahead: v_stop = sqrt(2 * 2 * (12 - 3.35)) = 5.882.
  SpeedQuery q = Query(8.0, 15.0, 40.0);
  q.stop_distance_m = 12.0;
  const SpeedResult r = PlanSpeed(q, config);
  EXPECT_EQ(r.speed_case, SpeedCase::kStop);
  EXPECT_NEAR(*r.v_stop_mps, std::sqrt(4.0 * 8.65), kTol);
  EXPECT_NEAR(r.target_speed_mps, std::sqrt(4.0 * 8.65), kTol);
  EXPECT_NEAR(r.v_safe_mps, std::sqrt(4.0 * 8.65), kTol);  // comfort 2.0 to the same point
  // At and past the stop point the target is zero.
  EXPECT_NEAR(StopSpeed(3.35, config), 0.0, kTol);
  EXPECT_NEAR(StopSpeed(1.0, config), 0.0, kTol);
}

TEST(SpeedPlanner, StopBeatsAFartherLead) {
  const PlannerConfig config;
  SpeedQuery q = Blocked(Query(8.0, 15.0, 20.0), 20.0, 8.0, true);
  q.stop_distance_m = 10.0;
  const SpeedResult r = PlanSpeed(q, config);
  EXPECT_EQ(r.speed_case, SpeedCase::kStop);
  EXPECT_TRUE(r.v_platoon_mps.has_value());
  EXPECT_NEAR(r.v_pre_mps, std::sqrt(4.0 * 6.65), kTol);
}

TEST(SpeedPlanner, BoundZeroReachAndNone) {
  SpeedBound bound = SpeedBound::kNone;
  EXPECT_EQ(BoundSpeed(-1.0, 6.0, &bound), 0.0);
  EXPECT_EQ(bound, SpeedBound::kZero);
  EXPECT_EQ(BoundSpeed(6.0, 6.0, &bound), 6.0);  // v_pre >= v_reach
  EXPECT_EQ(bound, SpeedBound::kReach);
  EXPECT_EQ(BoundSpeed(9.0, 6.0, &bound), 6.0);
  EXPECT_EQ(bound, SpeedBound::kReach);
  EXPECT_EQ(BoundSpeed(0.0, 6.0, &bound), 0.0);
  EXPECT_EQ(bound, SpeedBound::kNone);
  EXPECT_EQ(BoundSpeed(4.5, 6.0, &bound), 4.5);
  EXPECT_EQ(bound, SpeedBound::kNone);
}

TEST(SpeedPlanner, NegativePlatoonSpeedBoundsToZero) {
  const PlannerConfig config;
  // v = 5, a lead crawling at 0.6 m/s 3 m ahead: 0.6 + 0.3 (3 - 8.644) < 0 -> 0.
  const SpeedResult r = PlanSpeed(Blocked(Query(5.0, 10.0, 3.0), 3.0, 0.6, true), config);
  EXPECT_NEAR(r.v_pre_mps, 0.6 + 0.3 * (3.0 - (25.0 / kTwoMuG + 5.0)), kTol);
  EXPECT_LT(r.v_pre_mps, 0.0);
  EXPECT_EQ(r.bound, SpeedBound::kZero);
  EXPECT_EQ(r.target_speed_mps, 0.0);
}

TEST(SpeedPlanner, ReachableSpeedClampedIntoInitAndMax) {
  const PlannerConfig config;                                   // a_max 2.5, dt 0.05, v_init 6
  EXPECT_NEAR(ReachableSpeed(0.0, 8.33, config), 6.0, kTol);    // raised to v_init
  EXPECT_NEAR(ReachableSpeed(7.0, 15.0, config), 7.125, kTol);  // v + a_max dt
  EXPECT_NEAR(ReachableSpeed(8.3, 8.33, config), 8.33, kTol);   // capped at v_max
  EXPECT_NEAR(ReachableSpeed(0.0, 5.0, config), 5.0, kTol);     // v_max below v_init wins
  // Launching on a free road with 46 m of path: from rest v_n = 46 * 0.05 = 2.3 m/s; at 4 m/s
  // v_n = 6.29 exceeds v + a_max dt = 4.125, and v_init lets the command jump to 6 m/s.
  const SpeedResult rest = PlanSpeed(Query(0.0, 8.33, 46.0), config);
  EXPECT_NEAR(rest.target_speed_mps, 46.0 * 0.05 - 0.003125 * 0.05, kTol);
  EXPECT_EQ(rest.bound, SpeedBound::kNone);
  const SpeedResult launch = PlanSpeed(Query(4.0, 8.33, 46.0), config);
  EXPECT_NEAR(launch.target_speed_mps, 6.0, kTol);
  EXPECT_EQ(launch.bound, SpeedBound::kReach);
}

TEST(SpeedPlanner, SafeStoppingCap) {
  // The default comfort deceleration, 2.0 m/s^2: sqrt(2 x 2 x (10 - 5)).
  EXPECT_NEAR(SafeStoppingSpeed(10.0 - 5.0, PlannerConfig{}), std::sqrt(20.0), kTol);
  const PlannerConfig config = Comfort35();  // comfort 3.5, buffer 5
  // v = 9, lead at 9 m/s only 10 m ahead: v_platoon = 9 + 0.3 (10 - 16.81) = 6.957, but the
  // ego could not stop within 10 - 5 m from that: the cap sqrt(2 * 3.5 * 5) = 5.916 binds.
  const double d_safe = 81.0 / kTwoMuG + 5.0;
  const SpeedResult r = PlanSpeed(Blocked(Query(9.0, 15.0, 10.0), 10.0, 9.0, true), config);
  EXPECT_NEAR(*r.v_platoon_mps, 9.0 + 0.3 * (10.0 - d_safe), kTol);
  EXPECT_NEAR(r.v_exc_mps, 9.0 + 0.3 * (10.0 - d_safe), kTol);
  EXPECT_NEAR(r.v_safe_mps, std::sqrt(35.0), kTol);
  EXPECT_TRUE(r.safe_cap_active);
  EXPECT_NEAR(r.target_speed_mps, std::sqrt(35.0), kTol);
  // Closer than the buffer: stop.
  EXPECT_EQ(PlanSpeed(Blocked(Query(2.0, 15.0, 4.0), 4.0, 0.0, false), config).target_speed_mps,
            0.0);
}

TEST(SpeedPlanner, PrintedBrakingFormChangesSafeDistance) {
  PlannerConfig printed;
  printed.braking_distance_squared = false;
  EXPECT_NEAR(SafeDistance(8.0, printed), 8.0 / kTwoMuG + 5.0, kTol);
  EXPECT_NEAR(SafeDistance(8.0, PlannerConfig{}), 64.0 / kTwoMuG + 5.0, kTol);
}

TEST(SpeedPlanner, CaseNames) {
  EXPECT_STREQ(ToString(SpeedCase::kFree), "free");
  EXPECT_STREQ(ToString(SpeedCase::kObstacle), "obstacle");
  EXPECT_STREQ(ToString(SpeedCase::kFollowing), "following");
  EXPECT_STREQ(ToString(SpeedCase::kStop), "stop");
}

}  // namespace
}  // namespace jointsim::planning
