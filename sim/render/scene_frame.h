#pragma once
// What one frame shows, as plain data: the renderer draws a SceneFrame, FillSceneFrame reads a
// World into one (read-only), and tests build them by hand. Everything is the state at one
// sensing time: the vehicles as the lidar and the planner saw them at the tick's start, the
// cloud of that scan, the obstacles and the path planned on them.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/obstacle.h"
#include "core/pose2.h"
#include "sim/lidar/lidar.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_model.h"

namespace jointsim::sim {

class World;
struct TickRecord;     // sim/tick_record.h
struct EgoEvaluation;  // sim/metrics/ego_evaluation.h

struct FrameVehicle {
  int actor_id = -1;
  bool ego = false;
  const VehicleModel* model = nullptr;  ///< its mesh (by name) and its box
  core::Pose2 T_world_vehicle;
};

/// A signalised lane's stop line and the light it shows.
struct FrameSignal {
  Eigen::Vector2d stop_centre_world = Eigen::Vector2d::Zero();  ///< the lane's end
  double heading_rad = 0.0;                                     ///< the lane's direction there
  double lane_width_m = 3.5;
  SignalState state = SignalState::kRed;
};

/// The overlay's figures.
struct FrameStatus {
  double ego_speed_mps = 0.0;
  double target_speed_mps = 0.0;
  std::string speed_case;       ///< EgoCaseName
  double gap_m = NAN;           ///< to the lead, bumper to bumper; NaN: not following
  double blocking_gap_m = NAN;  ///< to the vehicle blocking the path; NaN: none
  bool held_by_red = false;
  int tracks = -1;  ///< perceived tracks; -1: no lidar
};

struct SceneFrame {
  int64_t tick = 0;  ///< the tick whose state is shown
  double time_s = 0.0;
  core::Pose2 T_world_ego;
  std::vector<FrameVehicle> vehicles;  ///< every vehicle, the ego included
  std::span<const LidarPoint> cloud;   ///< drawn from the ego-frame positions
  /// Red boxes: the perception output (ego frame). Empty without a lidar.
  std::span<const core::Obstacle> perceived;
  /// The obstacles the planner checked (ego frame): their velocity extension (orange) and the
  /// blocking one (highlighted).
  std::span<const core::Obstacle> planner_obstacles;
  double t_est_s = 2.0;        ///< of the velocity extension (eq. 14)
  int blocking_obstacle = -1;  ///< index into planner_obstacles, -1 when the path is free
  Eigen::Vector2d blocking_point_ego = Eigen::Vector2d::Zero();  ///< the first intersection
  std::span<const Eigen::Vector2d> path_ego;                     ///< blue
  std::span<const Eigen::Vector2d> collision_free_path_ego;      ///< cyan
  std::vector<FrameSignal> signals;
  FrameStatus status;
};

/// The frame of the tick a record describes (the vehicles as sensed, with that tick's cloud and
/// plan; the world gives the town, the actors' models and the scenario). Spans point into the
/// record: the frame is valid until the next Step. Vectors keep their capacity.
void FillSceneFrame(const World& world, const TickRecord& record, const EgoEvaluation& ego,
                    SceneFrame* frame);

}  // namespace jointsim::sim
