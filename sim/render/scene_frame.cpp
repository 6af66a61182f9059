#include "sim/render/scene_frame.h"

#include "sim/sensing/sensing.h"
#include "sim/world.h"

namespace jointsim::sim {
namespace {

void FillSignals(const Town& town, double t_s, std::vector<FrameSignal>* signals) {
  signals->clear();
  for (const Junction& junction : town.junctions) {
    if (junction.traffic_light < 0) continue;
    const TrafficLight& light = town.traffic_lights[static_cast<size_t>(junction.traffic_light)];
    for (const int lane_id : junction.incoming_lanes) {
      const Lane& lane = town.lanes[static_cast<size_t>(lane_id)];
      const double end = lane.centre.length();
      signals->push_back({lane.centre.PointAt(end), lane.centre.HeadingAt(end), lane.width_m,
                          light.StateFor(lane_id, t_s)});
    }
  }
}

}  // namespace

void FillSceneFrame(const World& world, SceneFrame* frame) {
  // The state the tick's sensing and planning saw (before its physics step).
  const std::vector<VehicleState>& vehicles = world.sensed_vehicles();
  frame->tick = world.tick() - 1;
  frame->time_s = static_cast<double>(frame->tick) * world.scenario().dt_s;
  frame->T_world_ego = vehicles.front().T_world_vehicle;
  frame->vehicles.clear();
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const Actor& actor = world.actors()[i];
    frame->vehicles.push_back(
        {actor.id, actor.role == ActorRole::kEgo, actor.model, vehicles[i].T_world_vehicle});
  }
  const LidarSensing* sensing = world.sensing();
  frame->cloud =
      sensing ? std::span<const LidarPoint>(sensing->cloud()) : std::span<const LidarPoint>();
  frame->perceived = world.perceived() ? std::span<const core::Obstacle>(*world.perceived())
                                       : std::span<const core::Obstacle>();
  frame->planner_obstacles = world.obstacles();
  frame->t_est_s = world.scenario().planner.t_est_s;
  frame->blocking_obstacle = -1;
  frame->path_ego = {};
  frame->collision_free_path_ego = {};
  if (const PlannerEgo* ego = world.planner_ego()) {
    const planning::PathResult& path = ego->path();
    frame->path_ego = path.path_ego;
    frame->collision_free_path_ego = path.collision.collision_free_path_ego;
    frame->blocking_obstacle = path.collision.blocking.index;
    frame->blocking_point_ego = path.collision.blocking.point_ego;
  }
  FillSignals(world.town(), frame->time_s, &frame->signals);

  const EgoStatus& status = world.ego_status();
  FrameStatus& s = frame->status;
  s.ego_speed_mps = vehicles.front().speed_mps;
  s.target_speed_mps = status.target_speed_mps;
  s.speed_case = EgoCaseName(status.speed_case);
  s.gap_m = status.lead_actor >= 0 ? status.gap_m : NAN;
  s.blocking_gap_m = status.blocking_actor >= 0 ? status.blocking_gap_m : NAN;
  s.held_by_red = status.held_by_red;
  s.tracks = world.perceived() ? static_cast<int>(world.perceived()->size()) : -1;
}

}  // namespace jointsim::sim
