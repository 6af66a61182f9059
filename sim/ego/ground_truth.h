#pragma once
// The ground-truth perception source: every vehicle within the sensing range as a
// core::Obstacle in the ego frame — exactly the message lidar perception produces.

#include <vector>

#include "core/obstacle.h"
#include "sim/vehicle/vehicle_state.h"

namespace jointsim::sim {

/// Vehicles other than `ego` whose centre lies within range_m of the ego's, in actor id order,
/// written to out (cleared first; its capacity is reused). Obstacle ids are actor ids.
void GroundTruthObstacles(const std::vector<VehicleState>& vehicles,
                          const std::vector<Actor>& actors, int ego, double range_m,
                          core::Obstacles& out);

/// One vehicle as the planner's obstacle message: its actor id, its box in the ego frame and its
/// velocity over the ground in the ego frame's axes (not relative to the ego), confirmed.
core::Obstacle GroundTruthObstacle(const core::Pose2& T_world_ego, const VehicleState& vehicle,
                                   const Actor& actor);

/// An actor's box in the ego frame.
core::OrientedBox BoxInEgoFrame(const core::Pose2& T_world_ego, const VehicleState& vehicle,
                                const VehicleModel& model);

}  // namespace jointsim::sim
