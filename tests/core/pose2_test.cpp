#include "core/pose2.h"

#include <gtest/gtest.h>

namespace jointsim::core {
namespace {

TEST(WrapAngle, IntoHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-3.0 * kPi / 2.0), kPi / 2.0, 1e-12);
  EXPECT_NEAR(WrapAngle(0.25), 0.25, 1e-15);
}

TEST(Pose2, TransformsKnownPoints) {
  // The ego at (10, 5) facing north: a point 2 m ahead and 1 m left is at (9, 7) in the world.
  const Pose2 T_world_ego{10.0, 5.0, kPi / 2.0};
  const Eigen::Vector2d p_world = T_world_ego * Eigen::Vector2d(2.0, 1.0);
  EXPECT_NEAR(p_world.x(), 9.0, 1e-12);
  EXPECT_NEAR(p_world.y(), 7.0, 1e-12);
  const Eigen::Vector2d p_ego = T_world_ego.inverse() * p_world;
  EXPECT_NEAR(p_ego.x(), 2.0, 1e-12);
  EXPECT_NEAR(p_ego.y(), 1.0, 1e-12);
}

TEST(Pose2, ComposeWithInverseIsIdentity) {
  const Pose2 T_a_b{-3.0, 7.5, 2.8};
  const Pose2 I = T_a_b * T_a_b.inverse();
  EXPECT_NEAR(I.x_m, 0.0, 1e-12);
  EXPECT_NEAR(I.y_m, 0.0, 1e-12);
  EXPECT_NEAR(I.yaw_rad, 0.0, 1e-12);
  const Pose2 T_b_c{1.0, 0.0, 0.5};
  const Pose2 T_a_c = T_a_b * T_b_c;
  const Eigen::Vector2d direct = T_a_c * Eigen::Vector2d(0.3, -0.2);
  const Eigen::Vector2d chained = T_a_b * (T_b_c * Eigen::Vector2d(0.3, -0.2));
  EXPECT_NEAR((direct - chained).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace jointsim::core
