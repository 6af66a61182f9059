#include "sim/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/random.h"
#include "sim/ego/ground_truth.h"
#include "sim/sensing/sensing.h"

namespace jointsim::sim {
namespace {

constexpr double kSpawnEndMarginM = 10.0;  // keep spawns away from junctions and lane ends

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

World::World(const Scenario& scenario, int threads)
    : scenario_(scenario),
      town_(BuildTown(scenario.town)),
      traffic_(town_, scenario.traffic.idm, scenario.seed),
      physics_(town_) {
  total_ticks_ = static_cast<int64_t>(std::llround(scenario_.duration_s / scenario_.dt_s));
  SpawnActors();
  SetUpSensing(threads);
  if (planner_ego_) {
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
  // The ego first (id 0), then the scripted actors, then the NPCs on the shuffled slots that
  // keep spawn_gap_m from all of them.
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
  const auto too_close = [&](const SpawnSlot& slot) {
    return std::any_of(taken.begin(), taken.end(), [&](const SpawnSlot& t) {
      return slot.lane_id == t.lane_id && std::abs(slot.s_m - t.s_m) < traffic.spawn_gap_m;
    });
  };
  std::vector<SpawnSlot> npc_slots;
  for (const SpawnSlot& slot : slots) {
    if (npc_slots.size() == static_cast<size_t>(traffic.vehicles)) break;
    if (!too_close(slot)) npc_slots.push_back(slot);
  }
  if (npc_slots.size() < static_cast<size_t>(traffic.vehicles)) {
    throw MakeScenarioError(scenario_, "traffic.vehicles",
                            "no room for " + std::to_string(traffic.vehicles) +
                                " vehicles beside the ego's and the actors' places");
  }
  const core::CounterRng style_rng(scenario_.seed, core::RandomPurpose::kDriverStyle);
  for (size_t k = 0; k < npc_slots.size(); ++k) {
    const auto n_models = static_cast<uint32_t>(traffic.models.size());
    const VehicleModel* model = FindVehicleModel(traffic.models[style_rng.Below(2 * k, n_models)]);
    const double factor =
        style_rng.Uniform(2 * k + 1, traffic.speed_factor_min, traffic.speed_factor_max);
    AddVehicle(ActorRole::kNpc, model, npc_slots[k].lane_id, npc_slots[k].s_m, 0.0, factor, false,
               false);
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
    const std::string key = "actors." + std::to_string(i);
    int lane = a.lane;
    double s = a.s_m;
    if (a.ahead_of_ego_m >= 0.0) {
      if (!planner_ego_) {
        throw MakeScenarioError(scenario_, key + ".ahead_of_ego_m",
                                "placing an actor along the ego's route needs ego.driver planner");
      }
      std::tie(lane, s) = planner_ego_->RoutePointAhead(a.ahead_of_ego_m);
      if (lane < 0 || town_.lanes[static_cast<size_t>(lane)].kind != LaneKind::kRoad) {
        throw MakeScenarioError(scenario_, key + ".ahead_of_ego_m",
                                "the ego's route is not on a road lane " +
                                    std::to_string(a.ahead_of_ego_m) + " m ahead");
      }
      if (a.side != LaneSide::kNone) {
        const int beside = traffic_.NeighbourLane(lane, a.side == LaneSide::kLeft ? 1 : -1);
        if (beside < 0) {
          throw MakeScenarioError(scenario_, key + ".side",
                                  "lane " + std::to_string(lane) + " has no lane to its " +
                                      std::string(NameOf(a.side)));
        }
        const auto& line = town_.lanes[static_cast<size_t>(lane)].centre;
        s = town_.lanes[static_cast<size_t>(beside)].centre.Project(line.PointAt(s)).s_m;
        lane = beside;
      }
    } else if (lane >= static_cast<int>(town_.lanes.size()) ||
               s > town_.lanes[static_cast<size_t>(lane)].centre.length()) {
      throw MakeScenarioError(scenario_, key + ".lane",
                              "no place at s = " + std::to_string(s) + " on lane " +
                                  std::to_string(lane) + " in town '" + town_.name + "'");
    }
    const int id = AddVehicle(ActorRole::kNpc, FindVehicleModel(a.model), lane, s, a.speed_mps, 1.0,
                              false, a.ignore_junctions);
    traffic_.SetSpeedScript(id, {a.speed_mps, 1.5, 3.0});
    actor_ids_[a.name] = id;
    places.push_back({lane, s});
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

const char* EgoCaseName(EgoCase c) {
  static constexpr std::array<EnumName<EgoCase>, kEgoCaseCount> kNames = {
      {{EgoCase::kFree, "free"},
       {EgoCase::kObstacle, "obstacle"},
       {EgoCase::kFollowing, "following"},
       {EgoCase::kStop, "stop"}}};
  return EnumNameOf(kNames, c).data();  // the names are literals: NUL-terminated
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
  Sense(dt_s);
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
  const int lead = TrueBlockingActor();
  if (speed.speed_case == planning::SpeedCase::kFollowing && lead >= 0) {
    ego_status_.lead_actor = lead;
    ego_status_.lead_speed_mps = vehicles_[static_cast<size_t>(lead)].speed_mps;
    ego_status_.gap_m = GroundTruthGap(lead);
  }
  if (lead >= 0) {
    ego_status_.blocking_actor = lead;
    ego_status_.blocking_gap_m = GroundTruthGap(lead);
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
  ego_status_.speed_case = d.drive_case == DriveCase::kFollowing  ? EgoCase::kFollowing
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
  ego_status_.entered_on_red = town_.traffic_lights[static_cast<size_t>(light)].StateFor(
                                   before.id, t_s) == SignalState::kRed;
}

void World::Step() {
  const auto tick_start = std::chrono::steady_clock::now();
  const double t = time_s();
  const double dt = scenario_.dt_s;
  const int ego_lane_before = ego_lane();
  sensed_vehicles_.assign(vehicles_.begin(), vehicles_.end());  // capacity reused
  ApplyEvents(t);
  if (planner_ego_)
    PlanEgo(dt);
  else if (sensing_)
    Sense(dt);  // the lidar runs for evaluation and clouds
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
      physics_.CommandPose(static_cast<int>(i), planned ? ego_target_ : drivers[i].T_world_vehicle,
                           dt);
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
