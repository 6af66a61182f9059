#include "sim/vehicle/bicycle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "perception/ego_motion.h"

namespace jointsim::sim {
namespace {

constexpr double kDt = 0.05;

TEST(Bicycle, FullThrottleApproachesTheModelsAcceleration) {
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  BicycleState s;
  const control::ActuatorCommand full{1.0, 0.0, 0.0};
  for (int i = 0; i < 40; ++i) s = StepBicycle(s, sedan, full, BicycleConfig{}, kDt);  // 2 s
  // The lag (0.2 s) has settled. v(2 s) = 3.5 (2 - 0.2) - 0.118 x 2 (rolling) = 6.06 m/s in
  // continuous time; the discrete lag runs a step ahead of it (+0.09 m/s).
  EXPECT_NEAR(s.accel_mps2, 3.5, 1e-3);
  EXPECT_NEAR(s.speed_mps, 6.1, 0.1);
  EXPECT_NEAR(s.T_world_vehicle.y_m, 0.0, 1e-12);
  EXPECT_GT(s.T_world_vehicle.x_m, 5.0);
}

TEST(Bicycle, BrakesStopAndHoldTheCar) {
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  BicycleState s;
  s.speed_mps = 10.0;
  const control::ActuatorCommand brake{0.0, 1.0, 0.0};
  for (int i = 0; i < 60; ++i) s = StepBicycle(s, sedan, brake, BicycleConfig{}, kDt);
  EXPECT_DOUBLE_EQ(s.speed_mps, 0.0);
  const double x = s.T_world_vehicle.x_m;
  EXPECT_GT(x, 6.25);  // cannot beat 10^2 / (2 x 8)
  EXPECT_LT(x, 10.0);  // the lag costs about 0.2 s at 10 m/s
  s = StepBicycle(s, sedan, brake, BicycleConfig{}, kDt);
  EXPECT_DOUBLE_EQ(s.T_world_vehicle.x_m, x);  // no reverse
}

TEST(Bicycle, RearAxleSpeedYawRateAndHalfTheWheelbaseGiveTheBodysMotion) {
  // What perception's odometry is told of the planner ego (world.cpp, PipelineConfigOf): the
  // rear axle's speed, the yaw rate and the centre's lever of half a wheelbase. In a steady
  // turn the ego-motion model from them moves the body centre where the bicycle does, to a
  // millimetre a step; without the lever it misses the slip by centimetres.
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  BicycleState s;
  s.speed_mps = 6.0;
  const control::ActuatorCommand steer{0.25, 0.0, 0.3};
  for (int i = 0; i < 100; ++i) s = StepBicycle(s, sedan, steer, BicycleConfig{}, kDt);
  double worst = 0.0, worst_without = 0.0;
  for (int i = 0; i < 20; ++i) {
    const BicycleState next = StepBicycle(s, sedan, steer, BicycleConfig{}, kDt);
    const core::Pose2 truth = s.T_world_vehicle.inverse() * next.T_world_vehicle;
    const double v = 0.5 * (RearAxleSpeed(s) + RearAxleSpeed(next));
    const double w = 0.5 * (s.yaw_rate_radps + next.yaw_rate_radps);
    const core::Pose2 model = perception::EgoIncrement(v, w, kDt, 0.5 * sedan.wheelbase_m);
    const core::Pose2 without = perception::EgoIncrement(v, w, kDt);
    worst = std::max(worst, (truth.translation() - model.translation()).norm());
    worst_without = std::max(worst_without, (truth.translation() - without.translation()).norm());
    // The yaw rate's trapezoid against the step's own: within 0.1 mrad.
    EXPECT_NEAR(core::WrapAngle(truth.yaw_rad - model.yaw_rad), 0.0, 1e-4);
    s = next;
  }
  std::printf("bicycle odometry: worst %.2f mm a step with the lever, %.1f mm without\n",
              1e3 * worst, 1e3 * worst_without);
  EXPECT_GT(std::abs(s.yaw_rate_radps), 0.3);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(worst_without, 0.02);
}

TEST(Bicycle, ConstantSteerDrivesACircleOfTheKinematicRadius) {
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  BicycleState s;
  s.speed_mps = 5.0;
  s.steer_rad = 0.2 * sedan.max_steer_rad;
  s.accel_mps2 = 0.12 * 9.81 * 0.1;  // irrelevant: throttle holds speed roughly
  const control::ActuatorCommand cmd{0.0, 0.0, 0.2};
  const double delta = 0.2 * sedan.max_steer_rad;
  const double radius =
      sedan.wheelbase_m / (std::cos(std::atan(0.5 * std::tan(delta))) * std::tan(delta));
  // The centre of the circle is to the left of the start: (0, R) rotated by the slip angle.
  double max_dist = 0.0, min_dist = 1e9;
  const double beta = std::atan(0.5 * std::tan(delta));
  const Eigen::Vector2d centre(-radius * std::sin(beta), radius * std::cos(beta));
  for (int i = 0; i < 200; ++i) {
    s = StepBicycle(s, sedan, cmd, BicycleConfig{}, kDt);
    const double d = (s.T_world_vehicle.translation() - centre).norm();
    max_dist = std::max(max_dist, d);
    min_dist = std::min(min_dist, d);
  }
  EXPECT_NEAR(min_dist, radius, 0.02 * radius);
  EXPECT_NEAR(max_dist, radius, 0.02 * radius);
}

}  // namespace
}  // namespace jointsim::sim
