#include "sim/vehicle/bicycle.h"

#include <algorithm>
#include <cmath>

namespace jointsim::sim {

BicycleState StepBicycle(const BicycleState& state, const VehicleModel& model,
                         const control::ActuatorCommand& command, const BicycleConfig& config,
                         double dt_s) {
  constexpr double kG = 9.81;
  BicycleState next = state;

  // Steering: toward the commanded angle, no faster than the steering rate.
  const double steer_target = std::clamp(command.steer, -1.0, 1.0) * model.max_steer_rad;
  const double max_change = model.max_steer_rate_radps * dt_s;
  next.steer_rad =
      state.steer_rad + std::clamp(steer_target - state.steer_rad, -max_change, max_change);

  // Longitudinal: commanded acceleration through a first-order lag, then the losses.
  const double commanded = std::clamp(command.throttle, 0.0, 1.0) * model.max_accel_mps2 -
                           std::clamp(command.brake, 0.0, 1.0) * model.max_decel_mps2;
  const double alpha = 1.0 - std::exp(-dt_s / config.actuator_lag_s);
  next.accel_mps2 = state.accel_mps2 + alpha * (commanded - state.accel_mps2);
  const double losses =
      state.speed_mps > 0.0
          ? config.rolling_resistance * kG + config.drag_per_m * state.speed_mps * state.speed_mps
          : 0.0;
  double net = next.accel_mps2 - losses;
  if (state.speed_mps <= 0.0 && net < 0.0) net = 0.0;  // brakes hold a standing car
  next.speed_mps = std::max(0.0, state.speed_mps + net * dt_s);

  // Kinematics at the centre (rear axle to centre = wheelbase / 2): slip angle beta, yaw rate
  // v cos(beta) tan(delta) / L; integrated at the step's mean speed and mid-step heading.
  const double v = 0.5 * (state.speed_mps + next.speed_mps);
  const double delta = 0.5 * (state.steer_rad + next.steer_rad);
  const double beta = SlipAngle(delta);
  next.yaw_rate_radps = v * std::cos(beta) * std::tan(delta) / model.wheelbase_m;
  const double yaw_mid = state.T_world_vehicle.yaw_rad + 0.5 * next.yaw_rate_radps * dt_s;
  next.T_world_vehicle.x_m = state.T_world_vehicle.x_m + v * std::cos(yaw_mid + beta) * dt_s;
  next.T_world_vehicle.y_m = state.T_world_vehicle.y_m + v * std::sin(yaw_mid + beta) * dt_s;
  next.T_world_vehicle.yaw_rad =
      core::WrapAngle(state.T_world_vehicle.yaw_rad + next.yaw_rate_radps * dt_s);
  return next;
}

}  // namespace jointsim::sim
