#pragma once
// The ego's vehicle model: a kinematic bicycle referenced at the body centre, with steering
// angle and steering-rate limits, first-order actuator lag on the acceleration, rolling
// resistance and aerodynamic drag. Driven by the controller's normalised command.

#include <cmath>

#include "control/vehicle_controller.h"
#include "core/pose2.h"
#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim {

struct BicycleConfig {
  double actuator_lag_s = 0.2;        ///< time constant of the acceleration response
  double rolling_resistance = 0.012;  ///< x g, opposing motion
  double drag_per_m = 1.8e-4;         ///< a_drag = drag_per_m x v^2 (0.5 rho Cd A / m)
};

struct BicycleState {
  core::Pose2 T_world_vehicle;  ///< the body centre on the ground
  double speed_mps = 0.0;       ///< along the heading; never negative (no reverse gear)
  double steer_rad = 0.0;       ///< road-wheel angle, left positive
  double accel_mps2 = 0.0;      ///< longitudinal, after the actuator lag
  double yaw_rate_radps = 0.0;
};

/// The body centre's slip angle beta at road-wheel angle delta: its velocity is beta off the
/// heading (rear axle to centre = wheelbase / 2).
inline double SlipAngle(double steer_rad) { return std::atan(0.5 * std::tan(steer_rad)); }

/// The rear axle's speed, v cos(beta): what a tachometer on the rear wheels reads.
inline double RearAxleSpeed(const BicycleState& state) {
  return state.speed_mps * std::cos(SlipAngle(state.steer_rad));
}

/// Advances the state by dt under a command.
BicycleState StepBicycle(const BicycleState& state, const VehicleModel& model,
                         const control::ActuatorCommand& command, const BicycleConfig& config,
                         double dt_s);

}  // namespace jointsim::sim
