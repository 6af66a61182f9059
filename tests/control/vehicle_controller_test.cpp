#include "control/vehicle_controller.h"

#include <gtest/gtest.h>

namespace jointsim::control {
namespace {

TEST(VehicleController, ThrottleAndBrakeLimits) {
  VehicleController accelerate(ControllerConfig{});
  const ActuatorCommand a = accelerate.Step({10.0, 0.0, 0.0}, 10.0, 5.0, false);
  EXPECT_DOUBLE_EQ(a.throttle, 0.75);  // 18 km/h of error saturates at CARLA's max throttle
  EXPECT_DOUBLE_EQ(a.brake, 0.0);

  VehicleController slow(ControllerConfig{});
  const ActuatorCommand b = slow.Step({10.0, 0.0, 0.0}, 5.0, 10.0, false);
  EXPECT_DOUBLE_EQ(b.throttle, 0.0);
  EXPECT_DOUBLE_EQ(b.brake, 0.3);

  VehicleController gentle(ControllerConfig{});
  // 0.1 km/h of error: throttle = K_P x 0.1 = 0.1 on the first step.
  EXPECT_NEAR(gentle.Step({10.0, 0.0, 0.0}, 5.0 + 0.1 / 3.6, 5.0, false).throttle, 0.1, 1e-12);

  VehicleController emergency(ControllerConfig{});
  EXPECT_DOUBLE_EQ(emergency.Step({10.0, 0.0, 0.0}, 0.0, 10.0, true).brake, 1.0);
}

TEST(VehicleController, SteersTowardTheTargetAtALimitedRate) {
  VehicleController controller(ControllerConfig{});
  // Target 45 degrees to the left: K_P x 0.785 = 1.53, clipped, but the first tick may only
  // move the wheel by 0.1.
  EXPECT_NEAR(controller.Step({5.0, 5.0, 0.0}, 5.0, 5.0, false).steer, 0.1, 1e-12);
  EXPECT_NEAR(controller.Step({5.0, 5.0, 0.0}, 5.0, 5.0, false).steer, 0.2, 1e-12);
  for (int i = 0; i < 20; ++i) controller.Step({5.0, 5.0, 0.0}, 5.0, 5.0, false);
  EXPECT_NEAR(controller.Step({5.0, 5.0, 0.0}, 5.0, 5.0, false).steer, 0.8, 1e-12);  // max steer
  VehicleController right(ControllerConfig{});
  EXPECT_NEAR(right.Step({5.0, -1.0, 0.0}, 5.0, 5.0, false).steer, -0.1, 1e-12);
}

TEST(VehicleController, StraightAheadDoesNotSteer) {
  VehicleController controller(ControllerConfig{});
  for (int i = 0; i < 5; ++i)
    EXPECT_DOUBLE_EQ(controller.Step({8.0, 0.0, 0.0}, 5.0, 5.0, false).steer, 0.0);
}

}  // namespace
}  // namespace jointsim::control
