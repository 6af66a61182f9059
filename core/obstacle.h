#pragma once
// The perception -> planning message. Ground truth and lidar perception both produce exactly
// this, so the planner cannot tell its sources apart.

#include <Eigen/Core>
#include <vector>

#include "core/oriented_box.h"

namespace jointsim::core {

struct Obstacle {
  int id = -1;      ///< stable per tracked object (the actor id for ground truth)
  OrientedBox box;  ///< ego frame: x forward, y left, origin at the ego's ground centre
  /// Velocity over the ground, expressed in the ego frame's axes (m/s). Not relative to the
  /// ego: a parked car has zero velocity whatever the ego does.
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  bool confirmed = true;  ///< tracks: confirmed after k hits; ground truth: always
  double speed_mps() const { return velocity_mps.norm(); }
};

using Obstacles = std::vector<Obstacle>;

}  // namespace jointsim::core
