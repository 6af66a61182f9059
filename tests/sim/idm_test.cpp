// The car-following functions, worked by hand with the default IdmConfig:
// a = 1.5 m/s^2, b = 2.5 m/s^2, T = 1.5 s, s0 = 2 m, delta = 4, so 2 sqrt(a b) = 3.872983 m/s^2.

#include "sim/traffic/idm.h"

#include <gtest/gtest.h>

#include <cmath>

namespace jointsim::sim {
namespace {

constexpr double kTol = 1e-9;  // closed forms evaluated in double: far below any physical scale

TEST(Idm, FreeRoadAcceleration) {
  const IdmConfig idm;
  EXPECT_DOUBLE_EQ(IdmAcceleration(idm, 0.0, 15.0, kNoLeader, 0.0), 1.5);
  EXPECT_NEAR(IdmAcceleration(idm, 15.0, 15.0, kNoLeader, 0.0), 0.0, 1e-12);
  // v = v0 / 2: a (1 - 1/16).
  EXPECT_NEAR(IdmAcceleration(idm, 7.5, 15.0, kNoLeader, 0.0), 1.5 * 15.0 / 16.0, 1e-12);
}

TEST(Idm, FollowingAtEqualSpeed) {
  const IdmConfig idm;
  // s* = s0 + v T = 2 + 15 = 17 m; a = 1.5 (1 - (10/15)^4 - (17/20)^2) = 0.119954 m/s^2.
  EXPECT_NEAR(IdmAcceleration(idm, 10.0, 15.0, 20.0, 10.0), 0.1199537, 1e-6);
}

TEST(Idm, ClosingOnAStandingObstacleBrakes) {
  const IdmConfig idm;
  // s* = 2 + 10*1.5 + 10*10 / (2 sqrt(1.5*2.5)) = 17 + 25.8199 = 42.8199 m at a 30 m gap.
  const double expected = 1.5 * (1.0 - std::pow(10.0 / 15.0, 4) - std::pow(42.81989 / 30.0, 2));
  EXPECT_NEAR(IdmAcceleration(idm, 10.0, 15.0, 30.0, 0.0), expected, 1e-4);
  EXPECT_LT(expected, -1.5);
}

TEST(Idm, DesiredGap) {
  const IdmConfig idm;
  // Standing obstacle at 10 m/s: 2 + 15 + 100 / 3.872983 = 42.819889 m.
  EXPECT_NEAR(IdmDesiredGap(idm, 10.0, 10.0), 42.81988897471611, kTol);
  // Same speed as the leader: s0 + v T = 17 m.
  EXPECT_NEAR(IdmDesiredGap(idm, 10.0, 0.0), 17.0, kTol);
  // A leader pulling away fast: v T + v dv / (2 sqrt(ab)) = 15 - 51.6 < 0, so s* = s0.
  EXPECT_DOUBLE_EQ(IdmDesiredGap(idm, 10.0, -20.0), 2.0);
  // At rest: s0.
  EXPECT_DOUBLE_EQ(IdmDesiredGap(idm, 0.0, 0.0), 2.0);
}

TEST(Idm, AccelerationUsesTheDesiredGap) {
  const IdmConfig idm;
  // At gap s = s* (equal speeds) and v = 0 free term: a (1 - 0 - 1) = 0.
  EXPECT_NEAR(IdmAcceleration(idm, 0.0, 15.0, IdmDesiredGap(idm, 0.0, 0.0), 0.0), 0.0, kTol);
  // A desired speed of 0 is floored at kIdmMinDesiredSpeedMps: at v = 0.1 the free term is 1.
  EXPECT_NEAR(IdmAcceleration(idm, kIdmMinDesiredSpeedMps, 0.0, kNoLeader, 0.0), 0.0, kTol);
  // A gap below kIdmMinGapM counts as 5 cm: at rest s* = 2 m, a = 1.5 (1 - 40^2) = -2398.5.
  EXPECT_NEAR(IdmAcceleration(idm, 0.0, 15.0, -1.0, 0.0), 1.5 * (1.0 - 1600.0), 1e-6);
}

TEST(Idm, ScriptedAccelerationStopsAtTheTarget) {
  const SpeedScript script{10.0, 1.5, 3.0};  // target 10 m/s, +1.5 / -3 m/s^2
  constexpr double kDt = 0.05;
  EXPECT_DOUBLE_EQ(ScriptedAcceleration(script, 5.0, kDt), 1.5);    // far below: full accel
  EXPECT_NEAR(ScriptedAcceleration(script, 9.99, kDt), 0.2, kTol);  // 0.01 m/s left in 0.05 s
  EXPECT_DOUBLE_EQ(ScriptedAcceleration(script, 12.0, kDt), -3.0);  // far above: full decel
  EXPECT_NEAR(ScriptedAcceleration(script, 10.05, kDt), -1.0, kTol);
  EXPECT_DOUBLE_EQ(ScriptedAcceleration(script, 10.0, kDt), 0.0);  // holds the target
}

TEST(Idm, SlowDownAccelerationReachesTheCapAtTheDistance) {
  // 10 -> 6 m/s over 32 m: (36 - 100) / 64 = -1 m/s^2.
  EXPECT_DOUBLE_EQ(SlowDownAcceleration(10.0, 6.0, 32.0), -1.0);
  // Closer than kMinSlowDownDistanceM counts as 1 m: (36 - 100) / 2 = -32 m/s^2.
  EXPECT_DOUBLE_EQ(SlowDownAcceleration(10.0, 6.0, 0.5), -32.0);
  EXPECT_DOUBLE_EQ(SlowDownAcceleration(10.0, 6.0, -3.0), -32.0);
}

}  // namespace
}  // namespace jointsim::sim
