#pragma once
// Ego-motion compensation (paper, "Dynamic Velocity Estimation", eqs. 1-4). The paper moves the
// previous frame's objects into the current ego frame with the ego's speed and yaw rate. Its
// eq. 3 mixes the map heading into the ego-frame offset; here the same idea is written as a
// proper SE(2) transform: the ego drives a constant-turn-rate arc over dt (eq. 2 gives the arc
// length d = v dt), T_prev_curr is that arc's end pose in the previous ego frame, and previous
// states are moved by its inverse (eqs. 1 and 4) - position, yaw and velocity direction.

#include "core/pose2.h"
#include "perception/imm.h"

namespace jointsim::perception {

/// The current ego frame expressed in the previous one, after driving dt at speed v and yaw
/// rate w: (v/w sin(w dt), v/w (1 - cos(w dt)), w dt), or the straight line when w -> 0.
/// `lever_arm_m`: the ego frame's origin lies this far ahead of the point that moves along the
/// heading (a kinematic vehicle's rear axle; the speed is that point's), so turning it also
/// slides sideways at w x lever: the rear axle's arc, and the lever turned by w dt on it. A
/// sedan referenced at its centre (lever 1.35 m) turning at 0.5 rad/s slides 3.4 cm a 20 Hz
/// frame, which read as 0.7 m/s of a parked car's speed without it.
core::Pose2 EgoIncrement(double speed_mps, double yaw_rate_radps, double dt_s,
                         double lever_arm_m = 0.0);

/// Moves a motion state and covariance from the previous ego frame into the current one, given
/// T_curr_prev = EgoIncrement(...).inverse(). Speed, yaw rate and acceleration are over the
/// ground, so only the position and the yaw change; the covariance's position block is rotated
/// with them.
void TransformState(const core::Pose2& T_curr_prev, GaussianState& state);

/// TransformState of each IMM model and of the combination (mode probabilities unchanged).
void TransformFilter(const core::Pose2& T_curr_prev, ImmFilter& filter);

}  // namespace jointsim::perception
