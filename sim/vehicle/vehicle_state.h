#pragma once
// Who the actors are and their true state after a tick (from the physics bodies).

#include <Eigen/Core>
#include <cstdint>

#include "core/pose2.h"
#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim {

enum class ActorRole : uint8_t { kEgo, kNpc };

struct Actor {
  int id = -1;  ///< 0 is the ego
  ActorRole role = ActorRole::kNpc;
  const VehicleModel* model = nullptr;
};

struct VehicleState {
  core::Pose2 T_world_vehicle;
  Eigen::Vector2d velocity_world_mps = Eigen::Vector2d::Zero();
  double speed_mps = 0.0;
};

}  // namespace jointsim::sim
