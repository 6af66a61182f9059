// Ego-motion compensation (perception/ego_motion.h): the SE(2) form of the paper's eqs. 1-4.

#include "perception/ego_motion.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

namespace jointsim::perception {
namespace {

// The ego's world pose after integrating the unicycle in many small steps.
core::Pose2 Integrate(core::Pose2 pose, double v, double w, double dt, int steps) {
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    pose.x_m += v * std::cos(pose.yaw_rad + 0.5 * w * h) * h;
    pose.y_m += v * std::sin(pose.yaw_rad + 0.5 * w * h) * h;
    pose.yaw_rad += w * h;
  }
  return pose;
}

TEST(EgoMotion, IncrementIsTheConstantTurnArc) {
  for (const double w : {0.0, 1e-10, 0.3, -0.8, 2.0}) {
    const core::Pose2 T = EgoIncrement(8.0, w, 0.05);
    const core::Pose2 ref = Integrate(core::Pose2{}, 8.0, w, 0.05, 10000);
    EXPECT_NEAR(T.x_m, ref.x_m, 1e-9) << w;
    EXPECT_NEAR(T.y_m, ref.y_m, 1e-9) << w;
    EXPECT_NEAR(T.yaw_rad, ref.yaw_rad, 1e-12) << w;
  }
}

TEST(EgoMotion, ALeverAheadOfTheRearAxleSlidesSidewaysInATurn) {
  // The ego frame 1.35 m ahead of the rear axle, whose speed is v: the frame's motion is the
  // axle's arc seen from the frame, T_lever^-1 T_axle T_lever; turning at 0.5 rad/s for 50 ms
  // the frame slides 3.4 cm sideways, which an arc from the frame itself misses.
  const double v = 4.5, w = -0.5, dt = 0.05, lever = 1.35;
  const core::Pose2 T_axle_frame{lever, 0.0, 0.0};
  const core::Pose2 expected = T_axle_frame.inverse() * EgoIncrement(v, w, dt) * T_axle_frame;
  const core::Pose2 T = EgoIncrement(v, w, dt, lever);
  EXPECT_NEAR(T.x_m, expected.x_m, 1e-12);
  EXPECT_NEAR(T.y_m, expected.y_m, 1e-12);
  EXPECT_NEAR(T.yaw_rad, expected.yaw_rad, 1e-12);
  EXPECT_NEAR(T.y_m - EgoIncrement(v, w, dt).y_m, w * dt * lever, 2e-4);
  // No turn, no slide; no lever, the same bits as before.
  EXPECT_EQ(EgoIncrement(v, 0.0, dt, lever).y_m, 0.0);
  EXPECT_EQ(EgoIncrement(v, w, dt, 0.0).y_m, EgoIncrement(v, w, dt).y_m);
}

TEST(EgoMotion, StaticPointStaysPutInTheWorld) {
  // A parked car's state seen from the previous ego pose, moved into the current ego frame,
  // equals the state computed directly from the current pose.
  const core::Pose2 T_world_prev{10.0, -3.0, 0.7};
  const double v = 9.0, w = 0.45, dt = 0.05;
  const core::Pose2 T_world_curr = T_world_prev * EgoIncrement(v, w, dt);
  const Eigen::Vector2d p_world(25.0, 4.0);
  const double yaw_world = 2.0;

  GaussianState filter;
  const Eigen::Vector2d p_prev = T_world_prev.inverse() * p_world;
  filter.x << p_prev.x(), p_prev.y(), core::WrapAngle(yaw_world - T_world_prev.yaw_rad), 3.0, 0.1,
      -0.5;
  filter.P = MotionCovariance::Identity();
  filter.P(0, 0) = 4.0;  // anisotropic: the rotation must show
  filter.P(0, 1) = filter.P(1, 0) = 0.5;
  TransformState(EgoIncrement(v, w, dt).inverse(), filter);

  const Eigen::Vector2d p_curr = T_world_curr.inverse() * p_world;
  EXPECT_NEAR(filter.x(kX), p_curr.x(), 1e-12);
  EXPECT_NEAR(filter.x(kY), p_curr.y(), 1e-12);
  EXPECT_NEAR(filter.x(kYaw), core::WrapAngle(yaw_world - T_world_curr.yaw_rad), 1e-12);
  EXPECT_DOUBLE_EQ(filter.x(kSpeed), 3.0);  // over the ground: unchanged
  EXPECT_DOUBLE_EQ(filter.x(kYawRate), 0.1);
  EXPECT_DOUBLE_EQ(filter.x(kAccel), -0.5);
  // The covariance's trace and determinant are invariant under the rotation.
  EXPECT_NEAR(filter.P.trace(), 4.0 + 5.0, 1e-12);
  const Eigen::Matrix2d P_xy = filter.P.topLeftCorner<2, 2>();
  EXPECT_NEAR(P_xy.determinant(), 4.0 - 0.25, 1e-12);
  EXPECT_GT(std::abs(filter.P(0, 1) - 0.5), 1e-3);
}

TEST(EgoMotion, PaperFormMatchesForTheStraightCase) {
  // Eqs. 2-4 in the ego frame for a straight drive: the world moves back by d = v dt.
  const core::Pose2 T_curr_prev = EgoIncrement(10.0, 0.0, 0.05).inverse();
  const Eigen::Vector2d p = T_curr_prev * Eigen::Vector2d(20.0, 3.0);
  EXPECT_NEAR(p.x(), 19.5, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

}  // namespace
}  // namespace jointsim::perception
