#pragma once
// Lidar sensing in the closed loop (DESIGN.md "Data flow of one tick"): the world state at t is
// placed into the lidar scene, scanned, and the labelled cloud's ego-frame positions and
// intensities (never the labels) go through the perception pipeline, whose confirmed tracks
// are the planner's obstacles when `perception.source` is lidar.

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/obstacle.h"
#include "core/point_cloud.h"
#include "core/pose2.h"
#include "perception/pipeline.h"
#include "sim/lidar/lidar.h"
#include "sim/lidar/lidar_scene.h"
#include "sim/scenario/scenario.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_state.h"

namespace jointsim::sim {

/// The perception input of a labelled cloud: ego-frame x, y, z, intensity and age (revolution_s
/// minus the firing time: the revolution ends at the frame's stamp) of every point, in the
/// cloud's order. `out` is overwritten and its capacity reused. The labels (actor id, semantic
/// class) are ground truth for evaluation and are deliberately not copied.
void ToPerceptionCloud(const std::vector<LidarPoint>& cloud, double revolution_s,
                       core::PointCloud& out);

/// A vehicle's state one tick of dt_s before `now`, for the first scan (there is no earlier
/// state yet): driven back along its current velocity, heading unchanged.
VehicleState StateBefore(const VehicleState& now, double dt_s);

/// The ground-truth vehicle (other than `ego`) whose centre, in the ego frame, is nearest to
/// `centre_ego` and closer than max_distance_m; -1 when there is none: the actor a track most
/// likely is. (The safety metrics do not use it: World::TrueBlockingActor asks the collision
/// check on ground truth instead, so a perceived box beside the ego names no lead.)
int NearestGroundTruthVehicle(const Eigen::Vector2d& centre_ego,
                              const std::vector<VehicleState>& vehicles, int ego,
                              double max_distance_m = 3.0);

/// The ego's yaw rate from its heading change over one tick (for an ego without a bicycle
/// state), the difference wrapped to (-pi, pi].
double YawRateFromHeadings(double yaw_before_rad, double yaw_now_rad, double dt_s);

/// Owns the lidar scene (the town's static BVH built once), the lidar, the perception pipeline
/// and the per-tick buffers, which are reused: nothing is allocated per tick after the first.
class LidarSensing {
 public:
  /// Builds the Embree scene of the town and every vehicle model. Throws std::runtime_error for
  /// a missing or broken vehicle mesh, std::invalid_argument for a bad lidar config or threads.
  LidarSensing(const Scenario& scenario, const Town& town, int threads = 1);
  ~LidarSensing();
  LidarSensing(const LidarSensing&) = delete;
  LidarSensing& operator=(const LidarSensing&) = delete;

  /// Places every actor but the ego (id 0) at its current pose, standing, and commits the scene.
  void UpdateScene(const std::vector<VehicleState>& vehicles, const std::vector<Actor>& actors) {
    UpdateScene(vehicles, vehicles, actors);
  }
  /// Places every actor but the ego moving from its state at the revolution's start (`before`,
  /// one tick earlier) to `now` (motion blur; without motion distortion at `now`), and commits.
  /// Vehicles beyond the lidar's reach from the ego (id 0, when among the actors) are left out
  /// of the scene: the same cloud, a cheaper commit.
  void UpdateScene(const std::vector<VehicleState>& before, const std::vector<VehicleState>& now,
                   const std::vector<Actor>& actors);
  /// One revolution at `tick` with the ego standing at T_world_ego; the cloud is cloud().
  const LidarScanStats& Scan(const core::Pose2& T_world_ego, int64_t tick) {
    return Scan(T_world_ego, T_world_ego, tick);
  }
  /// One revolution at `tick` over the last tick: the ego from T_world_ego_before (a tick ago) to
  /// T_world_ego (now, the revolution's end).
  const LidarScanStats& Scan(const core::Pose2& T_world_ego_before, const core::Pose2& T_world_ego,
                             int64_t tick);
  /// What Perceive hands on: the pipeline's result for this scan, and the confirmed tracks (ego
  /// frame) of the frame `latency_ticks` scans ago (none yet for the first ones) for the planner.
  /// Both valid until the next Perceive.
  struct Perceived {
    const perception::PerceptionFrame& frame;
    const core::Obstacles& delayed_obstacles;
  };
  /// Perception on the last scan; T_world_ego (the ego at the revolution's end, the stamp) is
  /// the localisation the map filter needs.
  Perceived Perceive(double ego_speed_mps, double ego_yaw_rate_radps, double dt_s,
                     const core::Pose2& T_world_ego);

  /// With latency_ticks >= 1 the planner never waits for the scan just made, so on 2 or more
  /// threads a scan's perception runs from just after its ray cast until the next one has
  /// been cast, beside the planner, traffic, physics, the run's outputs and that next scan, in
  /// one task arena (the paper's asynchronous perception node, deterministically):
  /// ScanAndPerceive in place of Scan then Perceive. The planner gets the same obstacles, bit
  /// for bit, and weather_removed() is this scan's, as after Perceive. A run's outputs are the
  /// same either way (the determinism tests run 1 thread against 2 and 3 with a latency).
  bool overlaps_perception() const { return overlap_arena_ != nullptr; }
  struct Overlapped {
    /// The confirmed tracks of the scan latency_ticks ago (none yet for the first ones); valid
    /// until the next call.
    const core::Obstacles& delayed_obstacles;
    /// The stage times of the previous scan's perception, which finished in this call (none at
    /// the first scan); its wall time overlapped other work.
    std::optional<perception::PerceptionTimes> times;
    double scan_ms = 0.0;  ///< the ray cast's wall time (perception ran beside it)
  };
  Overlapped ScanAndPerceive(const core::Pose2& T_world_ego_before, const core::Pose2& T_world_ego,
                             int64_t tick, double ego_speed_mps, double ego_yaw_rate_radps,
                             double dt_s);

  const std::vector<LidarPoint>& cloud() const { return cloud_; }
  int64_t cloud_tick() const { return cloud_tick_; }  ///< -1 before the first scan
  const LidarScanStats& scan_stats() const { return stats_; }
  const perception::Pipeline& pipeline() const { return pipeline_; }
  const Lidar& lidar() const { return lidar_; }

 private:
  uint64_t seed_;
  int latency_ticks_;
  double revolution_s_;  ///< one tick with motion distortion, 0 for the idealised snapshot
  double reach_m_;       ///< a vehicle further from the ego (both ends of the tick) than this
                         ///< cannot be hit: the lidar's range, its mount, a truck's size and
                         ///< a tick's motion
  LidarScene scene_;
  Lidar lidar_;
  perception::Pipeline pipeline_;
  std::vector<LidarPoint> cloud_;
  /// The perception input of the last scan, clouds_ego_[current_], and of the one before (read
  /// by the overlapped perception while the next scan writes the other).
  core::PointCloud clouds_ego_[2];
  int current_ = 0;
  /// Overlapped perception (overlaps_perception): the arena the scans and perception run in,
  /// the group of the perception task still running, and the odometry and pose of its scan.
  std::unique_ptr<tbb::task_arena> overlap_arena_;
  tbb::task_group overlap_group_;
  struct Pending {
    double ego_speed_mps = 0.0, ego_yaw_rate_radps = 0.0, dt_s = 0.0;
    core::Pose2 T_world_ego;
  };
  std::optional<Pending> pending_;
  LidarScanStats stats_;
  int64_t cloud_tick_ = -1;
  int64_t frames_ = 0;
  /// Ring of latency_ticks + 1 outputs; frame f is written to slot f mod size.
  std::vector<core::Obstacles> outputs_;
  core::Obstacles none_;
  perception::PerceptionFrame frame_;
};

}  // namespace jointsim::sim
