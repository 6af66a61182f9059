#include "sim/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/random.h"
#include "sim/ego/ground_truth.h"

namespace jointsim::sim {
namespace {

constexpr double kSpawnEndMarginM = 10.0;  // keep spawns away from junctions and lane ends

struct SpawnSlot {
  int lane_id;
  double s_m;
};

// Places along every road lane, spawn_gap apart, away from the lane's ends.
std::vector<SpawnSlot> SpawnSlots(const Town& town, double spawn_gap_m) {
  std::vector<SpawnSlot> slots;
  for (const Lane& lane : town.lanes) {
    if (lane.kind != LaneKind::kRoad) continue;
    const double usable = lane.centre.length() - 2.0 * kSpawnEndMarginM;
    if (usable < 0.0) continue;
    const int n = static_cast<int>(std::floor(usable / spawn_gap_m)) + 1;
    for (int k = 0; k < n; ++k) slots.push_back({lane.id, kSpawnEndMarginM + k * spawn_gap_m});
  }
  return slots;
}

}  // namespace

size_t World::SpawnCapacity(const Town& town, double spawn_gap_m) {
  return SpawnSlots(town, spawn_gap_m).size();
}

World::World(const Scenario& scenario)
    : scenario_(scenario),
      town_(BuildTown(scenario.town)),
      traffic_(town_, scenario.traffic.idm, scenario.seed),
      physics_(town_) {
  total_ticks_ = static_cast<int64_t>(std::llround(scenario_.duration_s / scenario_.dt_s));
  SpawnActors();
  if (planner_ego_) {
    stage_perception_ = profiler_.AddStage("perception");
    stage_path_ = profiler_.AddStage("path_generation");
    stage_speed_ = profiler_.AddStage("speed_planning");
    stage_local_planner_ = profiler_.AddStage("local_planner");
    stage_control_ = profiler_.AddStage("control");
  }
  stage_traffic_ = profiler_.AddStage("traffic");
  stage_physics_ = profiler_.AddStage("physics");
  stage_tick_ = profiler_.AddStage("tick");
  profiler_.Reserve(static_cast<size_t>(total_ticks_));
  vehicles_.resize(actors_.size());
  ReadPhysics();
}

void World::SpawnActors() {
  const TrafficConfig& traffic = scenario_.traffic;
  std::vector<SpawnSlot> slots = SpawnSlots(town_, traffic.spawn_gap_m);
  const size_t needed = static_cast<size_t>(traffic.vehicles) + 1;  // + the ego
  if (needed > slots.size()) {
    std::ostringstream msg;
    msg << "town '" << town_.name << "' has room for " << slots.size()
        << " vehicles (ego included) at spawn_gap_m " << traffic.spawn_gap_m << ", got "
        << traffic.vehicles << " plus the ego";
    throw MakeScenarioError(scenario_, "traffic.vehicles", msg.str());
  }
  // The ego's place: given, or the first slot of the seeded shuffle.
  const core::CounterRng spawn_rng(scenario_.seed, core::RandomPurpose::kSpawn);
  for (size_t i = slots.size(); i > 1; --i) {  // Fisher-Yates, counter = position
    std::swap(slots[i - 1], slots[spawn_rng.Below(i, static_cast<uint32_t>(i))]);
  }
  SpawnSlot ego_slot = slots.front();
  const EgoConfig& ego = scenario_.ego;
  if (ego.spawn_lane >= 0) {
    if (ego.spawn_lane >= static_cast<int>(town_.lanes.size()) ||
        town_.lanes[static_cast<size_t>(ego.spawn_lane)].kind != LaneKind::kRoad) {
      throw MakeScenarioError(
          scenario_, "ego.spawn_lane",
          "no road lane " + std::to_string(ego.spawn_lane) + " in town '" + town_.name + "'");
    }
    const double length = town_.lanes[static_cast<size_t>(ego.spawn_lane)].centre.length();
    const double s = ego.spawn_s_m >= 0.0 ? ego.spawn_s_m : 0.5 * length;
    if (s > length) {
      throw MakeScenarioError(scenario_, "ego.spawn_s_m",
                              "lane " + std::to_string(ego.spawn_lane) + " is " +
                                  std::to_string(length) + " m long, got " + std::to_string(s));
    }
    ego_slot = {ego.spawn_lane, s};
  }
  // NPC slots: the shuffled slots not too close to the ego.
  std::vector<SpawnSlot> npc_slots;
  for (const SpawnSlot& slot : slots) {
    if (npc_slots.size() == static_cast<size_t>(traffic.vehicles)) break;
    if (slot.lane_id == ego_slot.lane_id && std::abs(slot.s_m - ego_slot.s_m) < traffic.spawn_gap_m)
      continue;
    npc_slots.push_back(slot);
  }
  if (npc_slots.size() < static_cast<size_t>(traffic.vehicles)) {
    throw MakeScenarioError(scenario_, "traffic.vehicles",
                            "no room for " + std::to_string(traffic.vehicles) +
                                " vehicles beside the ego's spawn place");
  }

  const core::CounterRng style_rng(scenario_.seed, core::RandomPurpose::kDriverStyle);
  auto add = [&](ActorRole role, const VehicleModel* model, SpawnSlot slot, double speed,
                 double factor, bool external) {
    const int id = static_cast<int>(actors_.size());
    actors_.push_back({id, role, model});
    traffic_.AddDriver({id, model, slot.lane_id, slot.s_m, speed, factor, external});
    physics_.AddVehicle(id, *model, traffic_.drivers().back().T_world_vehicle);
  };
  const bool planner = ego.driver == "planner";
  const VehicleModel* ego_model = FindVehicleModel(ego.model);
  add(ActorRole::kEgo, ego_model, ego_slot, ego.initial_speed_mps, ego.speed_factor, planner);
  if (planner) {
    planner_ego_ = std::make_unique<PlannerEgo>(scenario_, town_, *ego_model, ego_slot.lane_id,
                                                ego_slot.s_m, traffic_.lane_speed_caps());
  }
  for (size_t k = 0; k < npc_slots.size(); ++k) {
    const auto n_models = static_cast<uint32_t>(traffic.models.size());
    const VehicleModel* model = FindVehicleModel(traffic.models[style_rng.Below(2 * k, n_models)]);
    const double factor =
        style_rng.Uniform(2 * k + 1, traffic.speed_factor_min, traffic.speed_factor_max);
    add(ActorRole::kNpc, model, npc_slots[k], 0.0, factor, false);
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

const char* EgoCaseName(EgoCase c) {
  switch (c) {
    case EgoCase::kFree: return "free";
    case EgoCase::kObstacle: return "obstacle";
    case EgoCase::kFollowing: return "following";
    case EgoCase::kStop: return "stop";
  }
  return "?";
}

int World::ego_lane() const {
  return planner_ego_ ? planner_ego_->lane() : traffic_.drivers().front().lane_id;
}

double World::GroundTruthGap(int lead_actor) const {
  // The lead's rear bumper projected onto the planned path (ego frame), less the ego's
  // half-length: the gap along the path between the bumpers.
  const auto& lead = vehicles_[static_cast<size_t>(lead_actor)];
  const VehicleModel& lead_model = *actors_[static_cast<size_t>(lead_actor)].model;
  const core::Pose2 T_ego_world = vehicles_.front().T_world_vehicle.inverse();
  const core::Pose2 T_ego_lead = T_ego_world * lead.T_world_vehicle;
  const Eigen::Vector2d rear = T_ego_lead * Eigen::Vector2d(-0.5 * lead_model.length_m, 0.0);
  const double half_ego = 0.5 * actors_.front().model->length_m;
  const auto& path = planner_ego_->path().path_ego;
  const auto& path_s = planner_ego_->path().path_s_m;
  double best_s = rear.norm();
  double best_distance = INFINITY;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const double t = std::clamp((rear - path[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double distance = (path[i] + t * d - rear).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best_s = path_s[i] + t * (path_s[i + 1] - path_s[i]);
    }
  }
  return best_s - half_ego;
}

void World::PlanEgo(double dt_s) {
  PlannerEgo& ego = *planner_ego_;
  traffic_.SetExternalState(0, ego.lanes_ahead(), ego.lane_s_m(), ego.state().speed_mps,
                            ego.state().T_world_vehicle);
  {
    core::ScopedStageTimer timer(profiler_, stage_perception_);
    GroundTruthObstacles(vehicles_, actors_, 0, scenario_.perception.sensing_range_m, obstacles_);
  }
  {
    core::ScopedStageTimer total(profiler_, stage_local_planner_);
    {
      core::ScopedStageTimer timer(profiler_, stage_path_);
      ego.GeneratePath(obstacles_, traffic_.StopLineDistance(0));
    }
    core::ScopedStageTimer timer(profiler_, stage_speed_);
    ego.PlanSpeed();
  }
  const planning::SpeedResult& speed = ego.speed();
  ego_status_ = {};
  ego_status_.target_speed_mps = speed.target_speed_mps;
  ego_status_.speed_case = static_cast<EgoCase>(speed.speed_case);
  const auto& blocking = ego.path().collision.blocking;
  if (speed.speed_case == planning::SpeedCase::kFollowing && blocking.id >= 0) {
    // Ground-truth ids are actor ids.
    ego_status_.lead_actor = blocking.id;
    ego_status_.lead_speed_mps = vehicles_[static_cast<size_t>(blocking.id)].speed_mps;
    ego_status_.gap_m = GroundTruthGap(blocking.id);
  }
  {
    core::ScopedStageTimer timer(profiler_, stage_control_);
    ego_target_ = ego.Drive(dt_s);
  }
}

void World::IdmEgoStatus() {
  const DriverStatus& d = traffic_.drivers().front();
  ego_status_ = {};
  ego_status_.target_speed_mps = d.desired_speed_mps;
  ego_status_.speed_case = d.drive_case == DriveCase::kFollowing ? EgoCase::kFollowing
                           : d.drive_case == DriveCase::kStopLine ? EgoCase::kStop
                                                                   : EgoCase::kFree;
  if (d.drive_case == DriveCase::kFollowing && d.leader_actor >= 0) {
    ego_status_.lead_actor = d.leader_actor;
    ego_status_.lead_speed_mps = vehicles_[static_cast<size_t>(d.leader_actor)].speed_mps;
    ego_status_.gap_m = d.leader_gap_m;
  }
}

void World::CheckRedLight(int lane_before, double t_s) {
  const int lane_now = ego_lane();
  ego_status_.held_by_red = traffic_.drivers().front().held_by_red;
  if (lane_now == lane_before) return;
  const Lane& before = town_.lanes[static_cast<size_t>(lane_before)];
  if (before.kind != LaneKind::kRoad || before.junction_id < 0) return;
  const int light = town_.junctions[static_cast<size_t>(before.junction_id)].traffic_light;
  if (light < 0) return;
  ego_status_.entered_on_red =
      town_.traffic_lights[static_cast<size_t>(light)].StateFor(before.id, t_s) == SignalState::kRed;
}

void World::Step() {
  const auto tick_start = std::chrono::steady_clock::now();
  const double t = time_s();
  const double dt = scenario_.dt_s;
  const int ego_lane_before = ego_lane();
  if (planner_ego_) PlanEgo(dt);
  {
    core::ScopedStageTimer timer(profiler_, stage_traffic_);
    traffic_.Step(t, dt);
  }
  if (!planner_ego_) IdmEgoStatus();
  {
    core::ScopedStageTimer timer(profiler_, stage_physics_);
    const auto& drivers = traffic_.drivers();
    for (size_t i = 0; i < drivers.size(); ++i) {
      const bool planned = i == 0 && planner_ego_;
      physics_.CommandPose(static_cast<int>(i), planned ? ego_target_ : drivers[i].T_world_vehicle, dt);
    }
    physics_.Step(t + dt, dt);
    ReadPhysics();
  }
  if (planner_ego_) planner_ego_->SyncPose(vehicles_.front().T_world_vehicle);
  CheckRedLight(ego_lane_before, t);
  ++tick_;
  const auto tick_end = std::chrono::steady_clock::now();
  profiler_.Record(stage_tick_,
                   std::chrono::duration<double, std::milli>(tick_end - tick_start).count());
}

}  // namespace jointsim::sim
