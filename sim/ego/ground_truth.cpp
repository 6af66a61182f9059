#include "sim/ego/ground_truth.h"

namespace jointsim::sim {

core::OrientedBox BoxInEgoFrame(const core::Pose2& T_world_ego, const VehicleState& vehicle,
                                const VehicleModel& model) {
  const core::Pose2 T_ego_vehicle = T_world_ego.inverse() * vehicle.T_world_vehicle;
  return {T_ego_vehicle.translation(), T_ego_vehicle.yaw_rad, model.length_m, model.width_m};
}

void GroundTruthObstacles(const std::vector<VehicleState>& vehicles,
                          const std::vector<Actor>& actors, int ego, double range_m,
                          core::Obstacles& out) {
  out.clear();
  const core::Pose2& T_world_ego = vehicles[static_cast<size_t>(ego)].T_world_vehicle;
  const double c = std::cos(T_world_ego.yaw_rad);
  const double s = std::sin(T_world_ego.yaw_rad);
  for (size_t i = 0; i < vehicles.size(); ++i) {
    if (static_cast<int>(i) == ego) continue;
    const VehicleState& v = vehicles[i];
    if ((v.T_world_vehicle.translation() - T_world_ego.translation()).norm() > range_m) continue;
    core::Obstacle o;
    o.id = actors[i].id;
    o.box = BoxInEgoFrame(T_world_ego, v, *actors[i].model);
    // Ground velocity, rotated into the ego's axes (not relative to the ego).
    o.velocity_mps = {c * v.velocity_world_mps.x() + s * v.velocity_world_mps.y(),
                      -s * v.velocity_world_mps.x() + c * v.velocity_world_mps.y()};
    o.confirmed = true;
    out.push_back(o);
  }
}

}  // namespace jointsim::sim
