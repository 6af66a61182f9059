#pragma once
// The closed loop: one World owns the town, the traffic, the physics and the actors, and
// advances them by fixed ticks in a fixed order of named stages (Box2D's staged step), timing
// each stage into a profile. Set-up validates everything that depends on the town (capacity,
// spawn positions) and throws ScenarioError, so a bad scenario fails before any output exists.

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/obstacle.h"
#include "core/profiler.h"
#include "perception/pipeline.h"
#include "sim/ego/planner_ego.h"
#include "sim/scenario/scenario.h"
#include "sim/town/town.h"
#include "sim/traffic/traffic.h"
#include "sim/vehicle/physics.h"
#include "sim/vehicle/vehicle_state.h"

namespace jointsim::sim {

class LidarSensing;  // sim/sensing/sensing.h

/// A place on a lane: where a vehicle spawns.
struct SpawnSlot {
  int lane_id = -1;
  double s_m = 0.0;
};

/// The ego's decision in a tick, whatever drives it (METRICS.md "Planning and safety").
enum class EgoCase : uint8_t { kFree, kObstacle, kFollowing, kStop };
const char* EgoCaseName(EgoCase c);
constexpr int kEgoCaseCount = 4;

struct EgoStatus {
  double target_speed_mps = 0.0;
  EgoCase speed_case = EgoCase::kFree;
  int lead_actor = -1;          ///< the vehicle followed (ground truth), -1 when not following
  double lead_speed_mps = 0.0;  ///< its true speed
  /// Following distance from ground truth: along the ego's path from its front bumper to the
  /// lead's rear bumper. Only meaningful when lead_actor >= 0.
  double gap_m = 0.0;
  /// The vehicle that blocks the planned path (any speed case), and the ground-truth gap to it
  /// along the path, bumper to bumper; -1 when nothing blocks (or for the idm ego).
  int blocking_actor = -1;
  double blocking_gap_m = 0.0;
  /// Lidar perception only: the planned path was blocked by a perceived obstacle although no
  /// true vehicle blocks it (phantom), or a true vehicle blocks it and perception saw nothing
  /// in the way (missed); both judged by the same collision check on ground truth.
  bool phantom_blocking = false;
  bool missed_blocking = false;
  bool held_by_red = false;     ///< waiting at (or for) a red light
  bool entered_on_red = false;  ///< crossed a stop line into a junction on red this tick
};

class World {
 public:
  /// Builds the town, places the ego and the traffic. Throws ScenarioError on a scenario the
  /// town cannot hold (too many vehicles, a bad spawn lane).
  /// threads: worker threads of the lidar (never changes results).
  explicit World(const Scenario& scenario, int threads = 1);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances one tick: traffic decides on the state at t, physics moves to t + dt.
  void Step();

  int64_t tick() const { return tick_; }
  double time_s() const { return static_cast<double>(tick_) * scenario_.dt_s; }
  int64_t total_ticks() const { return total_ticks_; }
  bool done() const { return tick_ >= total_ticks_; }

  const Scenario& scenario() const { return scenario_; }
  const Town& town() const { return town_; }
  const std::vector<Actor>& actors() const { return actors_; }
  const std::vector<VehicleState>& vehicles() const { return vehicles_; }
  /// Traffic's view of each driver, index == actor id. The planner-driven ego is an external
  /// driver there: its pose and lane, but no IDM decision.
  const std::vector<DriverStatus>& drivers() const { return traffic_.drivers(); }
  const EgoStatus& ego_status() const { return ego_status_; }
  /// The planner-driven ego, or nullptr when the ego is IDM-driven.
  const PlannerEgo* planner_ego() const { return planner_ego_.get(); }
  /// The obstacles the planner received this tick (ego frame).
  const core::Obstacles& obstacles() const { return obstacles_; }
  /// With a lidar: the confirmed tracks perception produced this tick (what it hands the
  /// planner when perception.source is lidar).
  const core::Obstacles* perceived() const { return perceived_; }
  /// The vehicles' true state at the start of the last Step: what the lidar scanned and the
  /// planner planned on (empty before the first Step).
  const std::vector<VehicleState>& sensed_vehicles() const { return sensed_vehicles_; }
  /// The lidar and its perception, or nullptr when the scenario has no lidar.
  const LidarSensing* sensing() const { return sensing_.get(); }
  /// Events that could not be carried out (a lane change with no lane beside).
  int events_failed() const { return events_failed_; }
  /// The lane the ego is on.
  int ego_lane() const;
  const Traffic& traffic() const { return traffic_; }
  /// Contacts that began during the last Step.
  const std::vector<ContactEvent>& new_contacts() const { return physics_.new_contacts(); }
  core::StageProfiler& profiler() { return profiler_; }
  const core::StageProfiler& profiler() const { return profiler_; }
  int tick_stage() const { return stage_tick_; }

  /// Spawn capacity of a town for a spawn gap: the number of places vehicles can start at.
  static size_t SpawnCapacity(const Town& town, double spawn_gap_m);

 private:
  void SpawnActors();
  /// Scripted actors of the scenario, added right after the ego; returns their places.
  std::vector<SpawnSlot> SpawnScriptedActors();
  int AddVehicle(ActorRole role, const VehicleModel* model, int lane, double s_m, double speed_mps,
                 double speed_factor, bool external, bool ignore_junctions);
  void ApplyEvents(double t_s);
  void ReadPhysics();
  void PlanEgo(double dt_s);
  // Sensing (sim/sensing/world_sensing.cpp).
  void SetUpSensing(int threads);
  void Sense(double dt_s);
  bool PerceivesWithLidar() const;
  /// The vehicle that truly blocks the planned path: the planner's own blocker with ground
  /// truth, else the collision check of the same path on the true vehicles (-1: none). Sets
  /// the phantom/missed flags of ego_status_.
  int TrueBlockingActor();
  void IdmEgoStatus();
  double GroundTruthGap(int lead_actor) const;
  void CheckRedLight(int lane_before, double t_s);

  Scenario scenario_;
  Town town_;
  Traffic traffic_;
  PhysicsWorld physics_;
  std::vector<Actor> actors_;
  std::vector<VehicleState> vehicles_;
  core::StageProfiler profiler_;
  std::unique_ptr<PlannerEgo> planner_ego_;
  size_t next_event_ = 0;
  int events_failed_ = 0;
  std::map<std::string, int> actor_ids_;  ///< scripted actors by name
  core::Obstacles obstacles_;
  core::Obstacles true_obstacles_;  ///< lidar perception: ground truth for TrueBlockingActor
  const core::Obstacles* perceived_ = nullptr;
  std::vector<VehicleState> sensed_vehicles_;
  std::unique_ptr<LidarSensing> sensing_;
  double sensed_ego_yaw_rad_ = 0.0;  ///< the ego's heading at the last scan
  int stage_lidar_scene_ = -1;
  int stage_lidar_ = -1;
  std::array<int, perception::kStageCount> stage_perception_parts_{};
  EgoStatus ego_status_;
  core::Pose2 ego_target_;
  int stage_perception_ = -1;
  int stage_path_ = -1;
  int stage_speed_ = -1;
  int stage_local_planner_ = -1;
  int stage_control_ = -1;
  int stage_traffic_ = -1;
  int stage_physics_ = -1;
  int stage_tick_ = -1;
  int64_t tick_ = 0;
  int64_t total_ticks_ = 0;
};

}  // namespace jointsim::sim
