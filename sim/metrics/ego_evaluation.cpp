#include "sim/metrics/ego_evaluation.h"

#include <algorithm>
#include <cmath>

#include "planning/collision_check.h"
#include "sim/ego/ground_truth.h"
#include "sim/world.h"

namespace jointsim::sim {
namespace {

constexpr double kHeadwayMinSpeedMps = 1.0;  // METRICS.md: headway only while moving
constexpr double kTtcMinClosingMps = 0.1;    // ... TTC only while closing in

}  // namespace

EgoEvaluationContext EgoEvaluationContextOf(const World& world) {
  EgoEvaluationContext context;
  context.town = &world.town();
  context.actors = &world.actors();
  context.planner =
      world.planner_ego() ? world.planner_ego()->planner_config() : world.scenario().planner;
  context.obstacles_are_actors = world.scenario().perception.source != PerceptionSource::kLidar;
  context.sensing_range_m = world.scenario().perception.sensing_range_m;
  return context;
}

double GapAlongPath(const std::vector<Eigen::Vector2d>& path_ego,
                    const std::vector<double>& path_s_m, const core::Pose2& T_world_ego,
                    double ego_length_m, const VehicleState& lead, double lead_length_m) {
  const core::Pose2 T_ego_lead = T_world_ego.inverse() * lead.T_world_vehicle;
  const Eigen::Vector2d rear = T_ego_lead * Eigen::Vector2d(-0.5 * lead_length_m, 0.0);
  double best_s = rear.norm();
  double best_distance = INFINITY;
  for (size_t i = 0; i + 1 < path_ego.size(); ++i) {
    const Eigen::Vector2d d = path_ego[i + 1] - path_ego[i];
    const double t = std::clamp((rear - path_ego[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double distance = (path_ego[i] + t * d - rear).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best_s = path_s_m[i] + t * (path_s_m[i + 1] - path_s_m[i]);
    }
  }
  return best_s - 0.5 * ego_length_m;
}

bool EnteredOnRed(const Town& town, int lane_before, int lane_after, double t_s) {
  if (lane_after == lane_before) return false;
  const Lane& before = town.lane(lane_before);
  if (before.kind != LaneKind::kRoad || before.junction_id < 0) return false;
  const int light = town.junction(before.junction_id).traffic_light;
  if (light < 0) return false;
  return town.traffic_light(light).StateFor(before.id, t_s) == SignalState::kRed;
}

EgoEvaluator::EgoEvaluator(EgoEvaluationContext context) : context_(std::move(context)) {}

int EgoEvaluator::TrueBlockingActor(const TickRecord& record, EgoEvaluation& evaluation) {
  const planning::PathResult& path = record.plan.result.path;
  const planning::Blocking& perceived = path.collision.blocking;
  if (context_.obstacles_are_actors) return perceived.id;
  // A track id is not an actor id, and a perceived blocker need not be a vehicle at all: ask
  // the same collision check what the true vehicles within sensing range do to this path.
  GroundTruthObstacles(record.vehicles_sensed, *context_.actors, 0, context_.sensing_range_m,
                       true_obstacles_);
  const planning::CollisionResult truth =
      planning::CheckCollisions(path.path_ego, path.path_s_m, true_obstacles_, context_.planner);
  evaluation.phantom_blocking = perceived.index >= 0 && !truth.blocked();
  evaluation.missed_blocking = perceived.index < 0 && truth.blocked();
  return truth.blocking.id;
}

EgoEvaluation EgoEvaluator::Evaluate(const TickRecord& record) {
  EgoEvaluation e;
  const std::vector<VehicleState>& sensed = record.vehicles_sensed;
  const std::vector<Actor>& actors = *context_.actors;
  if (record.planned) {
    const int blocker = TrueBlockingActor(record, e);
    if (blocker >= 0) {
      const planning::PathResult& path = record.plan.result.path;
      const double gap =
          GapAlongPath(path.path_ego, path.path_s_m, sensed.front().T_world_vehicle,
                       actors.front().model->length_m, sensed[static_cast<size_t>(blocker)],
                       actors[static_cast<size_t>(blocker)].model->length_m);
      if (record.ego.speed_case == EgoCase::kFollowing) {
        e.lead_actor = blocker;
        e.lead_speed_mps = sensed[static_cast<size_t>(blocker)].speed_mps;
        e.gap_m = gap;
      }
      e.blocking_actor = blocker;
      e.blocking_gap_m = gap;
    }
  } else if (record.ego.idm_lead_actor >= 0) {
    e.lead_actor = record.ego.idm_lead_actor;
    e.lead_speed_mps = sensed[static_cast<size_t>(e.lead_actor)].speed_mps;
    e.gap_m = record.ego.idm_lead_gap_m;
  }
  if (e.lead_actor >= 0) {
    const double ego_speed_mps = record.vehicles.front().speed_mps;
    const double closing_mps = ego_speed_mps - e.lead_speed_mps;
    if (ego_speed_mps > kHeadwayMinSpeedMps) e.time_headway_s = e.gap_m / ego_speed_mps;
    if (closing_mps > kTtcMinClosingMps) e.ttc_s = e.gap_m / closing_mps;
  }
  e.held_by_red = !record.held_by_red.empty() && record.held_by_red.front() != 0;
  e.entered_on_red =
      EnteredOnRed(*context_.town, record.ego_lane_before, record.ego_lane_after, record.time_s);
  return e;
}

}  // namespace jointsim::sim
