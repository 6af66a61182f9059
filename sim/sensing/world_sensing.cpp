// The World's sensing hooks (DESIGN.md "Data flow of one tick"): on the state at t, before
// control, the lidar scans and perception runs, or ground truth stands in for both. Kept apart
// from world.cpp so the closed loop reads as its stages.

#include <string>

#include "planning/collision_check.h"
#include "sim/ego/ground_truth.h"
#include "sim/sensing/sensing.h"
#include "sim/world.h"

namespace jointsim::sim {

World::~World() = default;

bool World::PerceivesWithLidar() const {
  return scenario_.perception.source == PerceptionSource::kLidar;
}

void World::SetUpSensing(int threads) {
  // Without a lidar (no `lidar:` block, ground-truth perception) no Embree scene is built.
  if (scenario_.UsesLidar()) {
    sensing_ = std::make_unique<LidarSensing>(scenario_, town_, threads);
    stage_lidar_scene_ = profiler_.AddStage("lidar_scene");
    stage_lidar_ = profiler_.AddStage("lidar");
  }
  if (planner_ego_ || sensing_) stage_perception_ = profiler_.AddStage("perception");
  if (sensing_) {
    for (int k = 0; k < perception::kStageCount; ++k) {
      stage_perception_parts_[static_cast<size_t>(k)] = profiler_.AddStage(
          "perception." + std::string(perception::kPerceptionStageNames[static_cast<size_t>(k)]));
    }
  }
}

void World::Sense(double dt_s) {
  const core::Pose2& T_world_ego = vehicles_.front().T_world_vehicle;
  if (sensing_) {
    {
      core::ScopedStageTimer timer(profiler_, stage_lidar_scene_);
      sensing_->UpdateScene(vehicles_, actors_);
    }
    core::ScopedStageTimer timer(profiler_, stage_lidar_);
    sensing_->Scan(T_world_ego, tick_);
  }
  {
    core::ScopedStageTimer timer(profiler_, stage_perception_);
    if (sensing_) {
      // The paper's tachometer and IMU: the bicycle model's state for the planner-driven ego,
      // the body's speed and heading change for the IDM-driven one.
      const double yaw_rate_radps =
          planner_ego_ ? planner_ego_->state().yaw_rate_radps
          : tick_ == 0 ? 0.0
                       : YawRateFromHeadings(sensed_ego_yaw_rad_, T_world_ego.yaw_rad, dt_s);
      const double speed_mps =
          planner_ego_ ? planner_ego_->state().speed_mps : vehicles_.front().speed_mps;
      const core::Obstacles& perceived = sensing_->Perceive(speed_mps, yaw_rate_radps, dt_s);
      perceived_ = &perceived;
      if (PerceivesWithLidar()) obstacles_ = perceived;  // copy: keeps obstacles_'s capacity
    }
    if (!PerceivesWithLidar()) {
      GroundTruthObstacles(vehicles_, actors_, 0, scenario_.perception.sensing_range_m, obstacles_);
    }
  }
  sensed_ego_yaw_rad_ = T_world_ego.yaw_rad;
  if (sensing_) {
    const perception::PerceptionTimes& times = sensing_->perception_times();
    for (int k = 0; k < perception::kStageCount; ++k) {
      profiler_.Record(stage_perception_parts_[static_cast<size_t>(k)],
                       times.ms[static_cast<size_t>(k)]);
    }
  }
}

int World::TrueBlockingActor() {
  const planning::PathResult& path = planner_ego_->path();
  const planning::Blocking& perceived = path.collision.blocking;
  if (!PerceivesWithLidar()) return perceived.id;  // ground-truth ids are actor ids
  // A track id is not an actor id, and a perceived blocker need not be a vehicle at all: ask
  // the same collision check what the true vehicles within sensing range do to this path.
  GroundTruthObstacles(vehicles_, actors_, 0, scenario_.perception.sensing_range_m,
                       true_obstacles_);
  const planning::CollisionResult truth = planning::CheckCollisions(
      path.path_ego, path.path_s_m, true_obstacles_, planner_ego_->planner_config());
  ego_status_.phantom_blocking = perceived.index >= 0 && !truth.blocked();
  ego_status_.missed_blocking = perceived.index < 0 && truth.blocked();
  return truth.blocking.id;
}

}  // namespace jointsim::sim
