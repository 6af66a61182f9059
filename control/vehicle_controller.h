#pragma once
// CARLA's VehiclePIDController at 20 Hz: a longitudinal PID on the speed error (in km/h, as
// CARLA computes it, so its gains keep their tuning) and a lateral PID on the heading error to
// the target pose, with its throttle, brake, steer and steer-rate limits (PAPER_FACTS.md).

#include "control/pid.h"
#include "core/pose2.h"

namespace jointsim::control {

struct ControllerConfig {
  PidGains longitudinal{1.0, 0.05, 0.0};  ///< on the speed error in km/h
  PidGains lateral{1.95, 0.05, 0.2};      ///< on the heading error to the target, rad
  double dt_s = 0.05;
  double max_throttle = 0.75;
  double max_brake = 0.3;         ///< normal driving
  double emergency_brake = 1.0;   ///< when the planner asks for an emergency stop
  double max_steer = 0.8;         ///< of full lock
  double max_steer_change = 0.1;  ///< per tick
};

/// Normalised actuator command: throttle and brake in [0, 1], steer in [-1, 1] (left positive).
struct ActuatorCommand {
  double throttle = 0.0;
  double brake = 0.0;
  double steer = 0.0;
};

class VehicleController {
 public:
  explicit VehicleController(const ControllerConfig& config);

  /// target_ego: the target pose in the ego frame (from the planner); speeds in m/s.
  ActuatorCommand Step(const core::Pose2& target_ego, double target_speed_mps, double speed_mps,
                       bool emergency_stop);

 private:
  ControllerConfig config_;
  Pid longitudinal_;
  Pid lateral_;
  double last_steer_ = 0.0;
};

}  // namespace jointsim::control
