#include "sim/traffic/idm.h"

#include <gtest/gtest.h>

namespace jointsim::sim {
namespace {

TEST(Idm, FreeRoadAcceleration) {
  const IdmConfig idm;  // a = 1.5, b = 2.5, T = 1.5, s0 = 2, delta = 4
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

}  // namespace
}  // namespace jointsim::sim
