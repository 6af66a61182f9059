#include "sim/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/random.h"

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
                 double factor) {
    const int id = static_cast<int>(actors_.size());
    actors_.push_back({id, role, model});
    traffic_.AddDriver({id, model, slot.lane_id, slot.s_m, speed, factor});
    physics_.AddVehicle(id, *model, traffic_.drivers().back().T_world_vehicle);
  };
  add(ActorRole::kEgo, FindVehicleModel(ego.model), ego_slot, ego.initial_speed_mps,
      ego.speed_factor);
  for (size_t k = 0; k < npc_slots.size(); ++k) {
    const auto n_models = static_cast<uint32_t>(traffic.models.size());
    const VehicleModel* model = FindVehicleModel(traffic.models[style_rng.Below(2 * k, n_models)]);
    const double factor =
        style_rng.Uniform(2 * k + 1, traffic.speed_factor_min, traffic.speed_factor_max);
    add(ActorRole::kNpc, model, npc_slots[k], 0.0, factor);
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

void World::Step() {
  const auto tick_start = std::chrono::steady_clock::now();
  const double t = time_s();
  const double dt = scenario_.dt_s;
  {
    core::ScopedStageTimer timer(profiler_, stage_traffic_);
    traffic_.Step(t, dt);
  }
  {
    core::ScopedStageTimer timer(profiler_, stage_physics_);
    const auto& drivers = traffic_.drivers();
    for (size_t i = 0; i < drivers.size(); ++i) {
      physics_.CommandPose(static_cast<int>(i), drivers[i].T_world_vehicle, dt);
    }
    physics_.Step(t + dt, dt);
    ReadPhysics();
  }
  ++tick_;
  const auto tick_end = std::chrono::steady_clock::now();
  profiler_.Record(stage_tick_,
                   std::chrono::duration<double, std::milli>(tick_end - tick_start).count());
}

}  // namespace jointsim::sim
