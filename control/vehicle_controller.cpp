#include "control/vehicle_controller.h"

#include <algorithm>
#include <cmath>

namespace jointsim::control {

namespace {
constexpr double kMpsToKmh = 3.6;
}

VehicleController::VehicleController(const ControllerConfig& config)
    : config_(config),
      longitudinal_(config.longitudinal, config.dt_s, -1.0, 1.0),
      lateral_(config.lateral, config.dt_s, -1.0, 1.0) {}

ActuatorCommand VehicleController::Step(const core::Pose2& target_ego, double target_speed_mps,
                                        double speed_mps, bool emergency_stop) {
  ActuatorCommand command;
  const double accel = longitudinal_.Step((target_speed_mps - speed_mps) * kMpsToKmh);
  if (emergency_stop) {
    command.brake = config_.emergency_brake;
  } else if (accel >= 0.0) {
    command.throttle = std::min(accel, config_.max_throttle);
  } else {
    command.brake = std::min(-accel, config_.max_brake);
  }

  // Heading error: the signed angle from the ego's forward axis to the target point (CARLA's
  // acos of the normalised dot product, signed by the cross product).
  const double error = std::atan2(target_ego.y_m, target_ego.x_m);
  const double steer =
      lateral_.Step(std::hypot(target_ego.x_m, target_ego.y_m) > 1e-6 ? error : 0.0);
  const double limited = std::clamp(steer, last_steer_ - config_.max_steer_change,
                                    last_steer_ + config_.max_steer_change);
  command.steer = std::clamp(limited, -config_.max_steer, config_.max_steer);
  last_steer_ = command.steer;
  return command;
}

}  // namespace jointsim::control
