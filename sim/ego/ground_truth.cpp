#include "sim/ego/ground_truth.h"

#include <cmath>

namespace jointsim::sim {

core::OrientedBox BoxInEgoFrame(const core::Pose2& T_world_ego, const VehicleState& vehicle,
                                const VehicleModel& model) {
  const core::Pose2 T_ego_vehicle = T_world_ego.inverse() * vehicle.T_world_vehicle;
  return {T_ego_vehicle.translation(), T_ego_vehicle.yaw_rad, model.length_m, model.width_m};
}

core::Obstacle GroundTruthObstacle(const core::Pose2& T_world_ego, const VehicleState& vehicle,
                                   const Actor& actor) {
  const double c = std::cos(T_world_ego.yaw_rad);
  const double s = std::sin(T_world_ego.yaw_rad);
  const Eigen::Vector2d& v = vehicle.velocity_world_mps;
  core::Obstacle o;
  o.id = actor.id;
  o.box = BoxInEgoFrame(T_world_ego, vehicle, *actor.model);
  o.velocity_mps = {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
  o.confirmed = true;
  return o;
}

void GroundTruthObstacles(const std::vector<VehicleState>& vehicles,
                          const std::vector<Actor>& actors, int ego, double range_m,
                          core::Obstacles& out) {
  out.clear();
  const core::Pose2& T_world_ego = vehicles[static_cast<size_t>(ego)].T_world_vehicle;
  for (size_t i = 0; i < vehicles.size(); ++i) {
    if (static_cast<int>(i) == ego) continue;
    const VehicleState& v = vehicles[i];
    if ((v.T_world_vehicle.translation() - T_world_ego.translation()).norm() > range_m) continue;
    out.push_back(GroundTruthObstacle(T_world_ego, v, actors[i]));
  }
}

}  // namespace jointsim::sim
