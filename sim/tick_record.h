#pragma once
// What one World::Step did, as plain data (Box2D's "results read as events after the step"):
// the vehicles as the tick's sensing and planning saw them and as physics left them, the
// obstacles the planner received, its plan, the traffic's view of each driver, the contacts and
// the stage times. Evaluation (sim/metrics), outputs and the renderer read records; none of them
// reaches into the World's members, and metrics are tested on records built by hand.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/obstacle.h"
#include "perception/pipeline.h"
#include "sim/ego/planner_ego.h"
#include "sim/lidar/lidar.h"
#include "sim/vehicle/physics.h"
#include "sim/vehicle/vehicle_state.h"

namespace jointsim::sim {

/// The ego's decision in a tick, whatever drives it (METRICS.md "Planning and safety").
enum class EgoCase : uint8_t { kFree, kObstacle, kFollowing, kStop };
const char* EgoCaseName(EgoCase c);
constexpr int kEgoCaseCount = 4;

/// Wall-clock time of each stage of one Step (ms), like Box2D's b2Profile. kNotRun marks a stage
/// that this run does not have (no lidar, no planner). Never reaches deterministic outputs.
struct StepProfile {
  static constexpr double kNotRun = NAN;
  double lidar_scene_ms = kNotRun;  ///< vehicle instances placed, scene committed
  double lidar_ms = kNotRun;        ///< one revolution ray-cast
  double perception_ms = kNotRun;   ///< the pipeline, or the ground-truth obstacle list
  std::array<double, perception::kStageCount> perception_stage_ms = MakeNotRun();
  double path_generation_ms = kNotRun;
  double speed_planning_ms = kNotRun;
  double local_planner_ms = kNotRun;  ///< path generation + speed planning
  double control_ms = kNotRun;        ///< PID and bicycle model
  double traffic_ms = kNotRun;
  double physics_ms = kNotRun;
  double tick_ms = kNotRun;  ///< the whole Step

 private:
  static constexpr std::array<double, perception::kStageCount> MakeNotRun() {
    std::array<double, perception::kStageCount> a{};
    for (double& x : a) x = kNotRun;
    return a;
  }
};

/// The ego's own decision this tick (what drove it, not how well: that is sim/metrics).
struct EgoDecision {
  double target_speed_mps = 0.0;
  EgoCase speed_case = EgoCase::kFree;
  /// The idm ego's own leader (traffic's car following) and its gap, bumper to bumper along the
  /// lane; -1 when it follows nobody or the ego is planner-driven.
  int idm_lead_actor = -1;
  double idm_lead_gap_m = 0.0;
};

struct TickRecord {
  int64_t tick = -1;    ///< the tick stepped: its sensing happened at time_s
  double time_s = 0.0;  ///< tick × dt
  double dt_s = 0.05;
  /// Every vehicle's true state at time_s: what the lidar scanned and the planner planned on.
  std::vector<VehicleState> vehicles_sensed;
  /// Every vehicle's true state at time_s + dt_s, after physics (index == actor id).
  std::vector<VehicleState> vehicles;
  /// Traffic's view after its step, per actor: waiting at (or for) a red light.
  std::vector<uint8_t> held_by_red;
  std::vector<ContactEvent> contacts;  ///< contacts that began during the step
  int ego_lane_before = -1;            ///< the lane the ego was on at time_s
  int ego_lane_after = -1;             ///< ... and at time_s + dt_s
  EgoDecision ego;
  /// The planner-driven ego's plan on the state at time_s (empty for the idm ego).
  bool planned = false;
  EgoPlan plan;
  core::Obstacles obstacles;  ///< what the planner received (ego frame at time_s)
  /// With a lidar: the confirmed tracks perception produced this tick (handed to the planner
  /// when perception.source is lidar); has_perception is false without a lidar.
  bool has_perception = false;
  core::Obstacles perceived;
  /// With a lidar: this tick's labelled cloud (a view into the lidar's buffer, valid until the
  /// next Step) and the tick it was scanned at (-1 without a lidar).
  std::span<const LidarPoint> cloud;
  int64_t cloud_tick = -1;
  StepProfile profile;
};

}  // namespace jointsim::sim
