#include "sim/render/scene_frame.h"

#include "sim/metrics/ego_evaluation.h"
#include "sim/tick_record.h"
#include "sim/world.h"

namespace jointsim::sim {
namespace {

void FillSignals(const Town& town, double t_s, std::vector<FrameSignal>* signals) {
  signals->clear();
  for (const Junction& junction : town.junctions) {
    if (junction.traffic_light < 0) continue;
    const TrafficLight& light = town.traffic_light(junction.traffic_light);
    for (const int lane_id : junction.incoming_lanes) {
      const Lane& lane = town.lane(lane_id);
      const double end = lane.centre.length();
      signals->push_back({lane.centre.PointAt(end), lane.centre.HeadingAt(end), lane.width_m,
                          light.StateFor(lane_id, t_s)});
    }
  }
}

}  // namespace

void FillSceneFrame(const World& world, const TickRecord& record, const EgoEvaluation& ego,
                    SceneFrame* frame) {
  // The state the tick's sensing and planning saw (before its physics step).
  const std::vector<VehicleState>& vehicles = record.vehicles_sensed;
  frame->tick = record.tick;
  frame->time_s = record.time_s;
  frame->T_world_ego = vehicles.front().T_world_vehicle;
  frame->vehicles.clear();
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const Actor& actor = world.actors()[i];
    frame->vehicles.push_back(
        {actor.id, actor.role == ActorRole::kEgo, actor.model, vehicles[i].T_world_vehicle});
  }
  frame->cloud = record.cloud;
  frame->perceived = record.has_perception ? std::span<const core::Obstacle>(record.perceived)
                                           : std::span<const core::Obstacle>();
  frame->planner_obstacles = record.obstacles;
  frame->t_est_s = world.scenario().planner.t_est_s;
  frame->blocking_obstacle = -1;
  frame->path_ego = {};
  frame->collision_free_path_ego = {};
  if (record.planned) {
    const planning::PathResult& path = record.plan.result.path;
    frame->path_ego = path.path_ego;
    frame->collision_free_path_ego = path.collision.collision_free_path_ego;
    frame->blocking_obstacle = path.collision.blocking.index;
    frame->blocking_point_ego = path.collision.blocking.point_ego;
  }
  FillSignals(world.town(), frame->time_s, &frame->signals);

  FrameStatus& s = frame->status;
  s.ego_speed_mps = vehicles.front().speed_mps;
  s.target_speed_mps = record.ego.target_speed_mps;
  s.speed_case = EgoCaseName(record.ego.speed_case);
  s.gap_m = ego.lead_actor >= 0 ? ego.gap_m : NAN;
  s.blocking_gap_m = ego.blocking_actor >= 0 ? ego.blocking_gap_m : NAN;
  s.held_by_red = ego.held_by_red;
  s.tracks = record.has_perception ? static_cast<int>(record.perceived.size()) : -1;
}

}  // namespace jointsim::sim
