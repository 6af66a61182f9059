#include "sim/world.h"

#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/random.h"
#include "sim/ego/ground_truth.h"
#include "sim/sensing/sensing.h"

namespace jointsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

const char* EgoCaseName(EgoCase c) {
  static constexpr std::array<EnumName<EgoCase>, kEgoCaseCount> kNames = {
      {{EgoCase::kFree, "free"},
       {EgoCase::kObstacle, "obstacle"},
       {EgoCase::kFollowing, "following"},
       {EgoCase::kStop, "stop"}}};
  return EnumNameOf(kNames, c).data();  // the names are literals: NUL-terminated
}

namespace {

/// The scenario's town; a map that cannot be used is an error of the scenario's
/// town.opendrive key, its message the map's own `FILE:LINE: what`.
Town BuildScenarioTown(const Scenario& scenario) {
  if (scenario.town.opendrive.empty()) return BuildTown(scenario.town);
  try {
    return BuildTown(scenario.town);
  } catch (const std::runtime_error& e) {
    throw MakeScenarioError(scenario, "town.opendrive", e.what());
  }
}

}  // namespace

size_t World::SpawnCapacity(const Town& town, double spawn_gap_m) {
  return SpawnSlots(town, spawn_gap_m).size();
}

World::World(const Scenario& scenario, int threads)
    : scenario_(scenario),
      town_(BuildScenarioTown(scenario)),
      traffic_(town_, scenario.traffic.idm, scenario.seed),
      physics_(town_) {
  total_ticks_ = static_cast<int64_t>(std::llround(scenario_.duration_s / scenario_.dt_s));
  SpawnActors();
  SetUpSensing(threads);
  vehicles_.resize(actors_.size());
  ReadPhysics();
  record_.dt_s = scenario_.dt_s;
}

World::~World() = default;

void World::SpawnActors() {
  const std::vector<SpawnSlot> slots = ShuffledSpawnSlots(scenario_, town_);
  const SpawnSlot ego_slot = EgoSpawnSlot(scenario_, town_, slots);
  // The ego first (id 0), then the scripted actors, then the NPCs on the shuffled slots that
  // keep spawn_gap_m from all of them.
  const EgoConfig& ego = scenario_.ego;
  const bool planner = ego.driver == EgoDriver::kPlanner;
  const VehicleModel* ego_model = FindVehicleModel(ego.model);
  AddVehicle(ActorRole::kEgo, ego_model, ego_slot.lane_id, ego_slot.s_m, ego.initial_speed_mps,
             ego.speed_factor, planner, false);
  if (planner) {
    planner_ego_ = std::make_unique<PlannerEgo>(scenario_, town_, *ego_model, ego_slot.lane_id,
                                                ego_slot.s_m, traffic_.lane_speed_caps());
  }
  std::vector<SpawnSlot> taken = SpawnScriptedActors();
  taken.push_back(ego_slot);
  AddNpcs(NpcSpawnSlots(scenario_, slots, taken));
  std::vector<PlacedVehicle> placed;
  for (size_t i = 0; i < actors_.size(); ++i)
    placed.push_back({actors_[i].model, traffic_.drivers()[i].T_world_vehicle});
  CheckSpawnOverlaps(scenario_, town_, placed);
}

void World::AddNpcs(const std::vector<SpawnSlot>& slots) {
  const TrafficConfig& traffic = scenario_.traffic;
  const core::CounterRng style_rng(scenario_.seed, core::RandomPurpose::kDriverStyle);
  for (size_t k = 0; k < slots.size(); ++k) {
    const auto n_models = static_cast<uint32_t>(traffic.models.size());
    const VehicleModel* model = FindVehicleModel(traffic.models[style_rng.Below(2 * k, n_models)]);
    const double factor =
        style_rng.Uniform(2 * k + 1, traffic.speed_factor_min, traffic.speed_factor_max);
    AddVehicle(ActorRole::kNpc, model, slots[k].lane_id, slots[k].s_m, 0.0, factor, false, false);
  }
}

int World::AddVehicle(ActorRole role, const VehicleModel* model, int lane, double s_m,
                      double speed_mps, double speed_factor, bool external, bool ignore_junctions) {
  const int id = static_cast<int>(actors_.size());
  actors_.push_back({id, role, model});
  traffic_.AddDriver({id, model, lane, s_m, speed_mps, speed_factor, external, ignore_junctions});
  physics_.AddVehicle(id, *model, traffic_.drivers().back().T_world_vehicle);
  return id;
}

std::vector<SpawnSlot> World::SpawnScriptedActors() {
  std::vector<SpawnSlot> places;
  for (size_t i = 0; i < scenario_.actors.size(); ++i) {
    const ActorConfig& a = scenario_.actors[i];
    const SpawnSlot slot = ScriptedActorSlot(scenario_, town_, traffic_, planner_ego_.get(), i);
    const int id = AddVehicle(ActorRole::kNpc, FindVehicleModel(a.model), slot.lane_id, slot.s_m,
                              a.speed_mps, 1.0, false, a.ignore_junctions);
    traffic_.SetSpeedScript(id, {a.speed_mps, 1.5, 3.0});
    actor_ids_[a.name] = id;
    places.push_back(slot);
  }
  return places;
}

void World::ApplyEvents(double t_s) {
  const auto& events = scenario_.events;
  for (; next_event_ < events.size() && events[next_event_].at_s <= t_s + 1e-9; ++next_event_) {
    const EventConfig& e = events[next_event_];
    const int id = actor_ids_.at(e.actor);
    switch (e.action) {
      case EventAction::kSetSpeed:
        traffic_.SetSpeedScript(id, {e.speed_mps, e.accel_mps2, e.decel_mps2});
        break;
      case EventAction::kBrake:
        traffic_.SetSpeedScript(id, {0.0, e.accel_mps2, e.decel_mps2});
        break;
      case EventAction::kChangeLane:
        if (!traffic_.StartLaneChange(id, e.side == LaneSide::kLeft ? 1 : -1, e.duration_s)) {
          ++events_failed_;  // no lane beside the actor at that moment
        }
        break;
    }
  }
}

void World::ReadPhysics() {
  for (size_t i = 0; i < actors_.size(); ++i) {
    VehicleState& v = vehicles_[i];
    v.T_world_vehicle = physics_.PoseOf(static_cast<int>(i));
    v.velocity_world_mps = physics_.VelocityOf(static_cast<int>(i));
    v.speed_mps = v.velocity_world_mps.norm();
  }
}

int World::ego_lane() const {
  return planner_ego_ ? planner_ego_->lane() : traffic_.drivers().front().lane_id;
}

bool World::PerceivesWithLidar() const {
  return scenario_.perception.source == PerceptionSource::kLidar;
}

void World::SetUpSensing(int threads) {
  // Without a lidar (no `lidar:` block, ground-truth perception) no Embree scene is built.
  if (scenario_.UsesLidar()) sensing_ = std::make_unique<LidarSensing>(scenario_, town_, threads);
}

void World::Sense() {
  StepProfile& profile = record_.profile;
  const core::Pose2& T_world_ego = vehicles_.front().T_world_vehicle;
  auto start = Clock::now();
  double overlapped_scan_ms = 0.0;  // within perception's time when the two overlap
  if (sensing_) {
    // The revolution delivered at t was swept over [t - dt, t], from the true states of the last
    // tick to the current ones: both are known when sensing runs, nothing is extrapolated
    // (except before the first tick, where StateBefore backs each vehicle up along its
    // velocity), and nothing from after t - the step that control is about to shape - leaks in.
    // It ends at t, so the de-skewed cloud is in the ego frame the planner works in at t. (A
    // revolution over [t, t + dt] would need every pose at t + dt before physics has run.)
    if (vehicles_before_.size() != vehicles_.size()) {
      vehicles_before_.clear();
      for (const VehicleState& v : vehicles_)
        vehicles_before_.push_back(StateBefore(v, scenario_.dt_s));
    }
    sensing_->UpdateScene(vehicles_before_, vehicles_, actors_);
    profile.lidar_scene_ms = MillisecondsSince(start);
    // The paper's tachometer and IMU: the bicycle model's state for the planner-driven ego,
    // the body's speed and heading change for the IDM-driven one. The planner ego's body centre
    // slips sideways in a turn (its velocity is beta off the heading); the tachometer reads the
    // rear axle's speed, v cos(beta), and perception adds the slip from the yaw rate and the
    // centre's lever ahead of the axle (PipelineConfigOf, EgoIncrement).
    const double yaw_rate_radps =
        planner_ego_ ? planner_ego_->state().yaw_rate_radps
        : tick_ == 0
            ? 0.0
            : YawRateFromHeadings(sensed_ego_yaw_rad_, T_world_ego.yaw_rad, scenario_.dt_s);
    const double speed_mps =
        planner_ego_ ? RearAxleSpeed(planner_ego_->state()) : vehicles_.front().speed_mps;
    const core::Pose2& T_world_ego_before = vehicles_before_.front().T_world_vehicle;
    start = Clock::now();
    if (sensing_->overlaps_perception()) {
      // With a latency, the last scan's perception has run beside the rest of the last tick and
      // this ray cast: lidar_ms is the ray cast, perception_ms the rest of the call (the wait
      // for that perception and this scan's weather filter), the stage times the last scan's.
      const LidarSensing::Overlapped overlapped = sensing_->ScanAndPerceive(
          T_world_ego_before, T_world_ego, tick_, speed_mps, yaw_rate_radps, scenario_.dt_s);
      profile.lidar_ms = overlapped_scan_ms = overlapped.scan_ms;
      record_.perceived = overlapped.delayed_obstacles;
      if (overlapped.times) record_.profile.perception_stage_ms = overlapped.times->ms;
    } else {
      sensing_->Scan(T_world_ego_before, T_world_ego, tick_);
      profile.lidar_ms = MillisecondsSince(start);
      start = Clock::now();
      const LidarSensing::Perceived perceived =
          sensing_->Perceive(speed_mps, yaw_rate_radps, scenario_.dt_s, T_world_ego);
      record_.perceived = perceived.delayed_obstacles;
      record_.profile.perception_stage_ms = perceived.frame.times.ms;
    }
    record_.cloud = sensing_->cloud();
    record_.cloud_tick = sensing_->cloud_tick();
    record_.has_perception = true;
    if (PerceivesWithLidar()) record_.obstacles = record_.perceived;  // capacity reused
  }
  if (!PerceivesWithLidar()) {
    GroundTruthObstacles(vehicles_, actors_, 0, scenario_.perception.sensing_range_m,
                         record_.obstacles);
  }
  profile.perception_ms = MillisecondsSince(start) - overlapped_scan_ms;
  sensed_ego_yaw_rad_ = T_world_ego.yaw_rad;
}

void World::PlanEgo() {
  PlannerEgo& ego = *planner_ego_;
  traffic_.SetExternalState(0, ego.lanes_ahead(), ego.lane_s_m(), ego.state().speed_mps,
                            ego.state().T_world_vehicle);
  Sense();
  record_.plan = ego.Plan(record_.obstacles, traffic_.StopLineDistance(0));
  record_.planned = true;
  StepProfile& profile = record_.profile;
  profile.path_generation_ms = record_.plan.path_generation_ms;
  profile.speed_planning_ms = record_.plan.speed_planning_ms;
  profile.local_planner_ms = profile.path_generation_ms + profile.speed_planning_ms;
  const planning::SpeedResult& speed = record_.plan.result.speed;
  record_.ego = {};
  record_.ego.target_speed_mps = speed.target_speed_mps;
  record_.ego.speed_case = static_cast<EgoCase>(speed.speed_case);
  const auto start = Clock::now();
  ego_target_ = ego.Drive(record_.plan, scenario_.dt_s);
  profile.control_ms = MillisecondsSince(start);
}

void World::RecordIdmEgo() {
  const DriverStatus& d = traffic_.drivers().front();
  record_.ego = {};
  record_.ego.target_speed_mps = d.desired_speed_mps;
  record_.ego.speed_case = d.drive_case == DriveCase::kFollowing  ? EgoCase::kFollowing
                           : d.drive_case == DriveCase::kStopLine ? EgoCase::kStop
                                                                  : EgoCase::kFree;
  if (d.drive_case == DriveCase::kFollowing && d.leader_actor >= 0) {
    record_.ego.idm_lead_actor = d.leader_actor;
    record_.ego.idm_lead_gap_m = d.leader_gap_m;
  }
}

const TickRecord& World::Step() {
  const auto tick_start = Clock::now();
  const double t = time_s();
  const double dt = scenario_.dt_s;
  record_.tick = tick_;
  record_.time_s = t;
  record_.profile = {};
  record_.planned = false;
  record_.has_perception = false;
  record_.ego_lane_before = ego_lane();
  record_.vehicles_sensed.assign(vehicles_.begin(), vehicles_.end());  // capacity reused
  ApplyEvents(t);
  if (planner_ego_)
    PlanEgo();
  else if (sensing_)
    Sense();  // the lidar runs for evaluation and clouds
  auto start = Clock::now();
  traffic_.Step(t, dt);
  record_.profile.traffic_ms = MillisecondsSince(start);
  if (!planner_ego_) RecordIdmEgo();
  start = Clock::now();
  const auto& drivers = traffic_.drivers();
  for (size_t i = 0; i < drivers.size(); ++i) {
    const bool planned = i == 0 && planner_ego_;
    physics_.CommandPose(static_cast<int>(i), planned ? ego_target_ : drivers[i].T_world_vehicle,
                         dt);
  }
  physics_.Step(t + dt, dt);
  vehicles_before_.assign(vehicles_.begin(), vehicles_.end());  // capacity reused
  ReadPhysics();
  record_.profile.physics_ms = MillisecondsSince(start);
  if (planner_ego_) planner_ego_->SyncPose(vehicles_.front().T_world_vehicle);
  record_.vehicles.assign(vehicles_.begin(), vehicles_.end());
  record_.contacts.assign(physics_.new_contacts().begin(), physics_.new_contacts().end());
  record_.held_by_red.resize(drivers.size());
  for (size_t i = 0; i < drivers.size(); ++i) record_.held_by_red[i] = drivers[i].held_by_red;
  record_.ego_lane_after = ego_lane();
  ++tick_;
  record_.profile.tick_ms = MillisecondsSince(tick_start);
  return record_;
}

}  // namespace jointsim::sim
