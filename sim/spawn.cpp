#include "sim/spawn.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/random.h"

namespace jointsim::sim {
namespace {

constexpr double kSpawnEndMarginM = 10.0;  // keep spawns away from junctions and lane ends

}  // namespace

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

std::vector<SpawnSlot> ShuffledSpawnSlots(const Scenario& scenario, const Town& town) {
  const TrafficConfig& traffic = scenario.traffic;
  std::vector<SpawnSlot> slots = SpawnSlots(town, traffic.spawn_gap_m);
  const size_t needed = static_cast<size_t>(traffic.vehicles) + 1;  // + the ego
  if (needed > slots.size()) {
    std::ostringstream msg;
    msg << "town '" << town.name << "' has room for " << slots.size()
        << " vehicles (ego included) at spawn_gap_m " << traffic.spawn_gap_m << ", got "
        << traffic.vehicles << " plus the ego";
    throw MakeScenarioError(scenario, "traffic.vehicles", msg.str());
  }
  const core::CounterRng spawn_rng(scenario.seed, core::RandomPurpose::kSpawn);
  for (size_t i = slots.size(); i > 1; --i) {  // Fisher-Yates, counter = position
    std::swap(slots[i - 1], slots[spawn_rng.Below(i, static_cast<uint32_t>(i))]);
  }
  return slots;
}

SpawnSlot EgoSpawnSlot(const Scenario& scenario, const Town& town,
                       const std::vector<SpawnSlot>& shuffled) {
  const EgoConfig& ego = scenario.ego;
  if (ego.spawn_lane < 0) return shuffled.front();
  if (ego.spawn_lane >= static_cast<int>(town.lanes.size()) ||
      town.lane(ego.spawn_lane).kind != LaneKind::kRoad) {
    throw MakeScenarioError(
        scenario, "ego.spawn_lane",
        "no road lane " + std::to_string(ego.spawn_lane) + " in town '" + town.name + "'");
  }
  const double length = town.lane(ego.spawn_lane).centre.length();
  const double s = ego.spawn_s_m >= 0.0 ? ego.spawn_s_m : 0.5 * length;
  if (s > length) {
    throw MakeScenarioError(scenario, "ego.spawn_s_m",
                            "lane " + std::to_string(ego.spawn_lane) + " is " +
                                std::to_string(length) + " m long, got " + std::to_string(s));
  }
  return {ego.spawn_lane, s};
}

std::vector<SpawnSlot> NpcSpawnSlots(const Scenario& scenario,
                                     const std::vector<SpawnSlot>& shuffled,
                                     const std::vector<SpawnSlot>& taken) {
  const TrafficConfig& traffic = scenario.traffic;
  const auto too_close = [&](const SpawnSlot& slot) {
    return std::any_of(taken.begin(), taken.end(), [&](const SpawnSlot& t) {
      return slot.lane_id == t.lane_id && std::abs(slot.s_m - t.s_m) < traffic.spawn_gap_m;
    });
  };
  std::vector<SpawnSlot> npc_slots;
  for (const SpawnSlot& slot : shuffled) {
    if (npc_slots.size() == static_cast<size_t>(traffic.vehicles)) break;
    if (!too_close(slot)) npc_slots.push_back(slot);
  }
  if (npc_slots.size() < static_cast<size_t>(traffic.vehicles)) {
    throw MakeScenarioError(scenario, "traffic.vehicles",
                            "no room for " + std::to_string(traffic.vehicles) +
                                " vehicles beside the ego's and the actors' places");
  }
  return npc_slots;
}

SpawnSlot ScriptedActorSlot(const Scenario& scenario, const Town& town, const Traffic& traffic,
                            const PlannerEgo* planner_ego, size_t index) {
  const ActorConfig& a = scenario.actors[index];
  const std::string key = "actors." + std::to_string(index);
  int lane = a.lane;
  double s = a.s_m;
  if (a.ahead_of_ego_m >= 0.0) {
    if (!planner_ego) {
      throw MakeScenarioError(scenario, key + ".ahead_of_ego_m",
                              "placing an actor along the ego's route needs ego.driver planner");
    }
    std::tie(lane, s) = planner_ego->RoutePointAhead(a.ahead_of_ego_m);
    if (lane < 0 || town.lane(lane).kind != LaneKind::kRoad) {
      throw MakeScenarioError(
          scenario, key + ".ahead_of_ego_m",
          "the ego's route is not on a road lane " + std::to_string(a.ahead_of_ego_m) + " m ahead");
    }
    if (a.side != LaneSide::kNone) {
      const int beside = traffic.NeighbourLane(lane, a.side == LaneSide::kLeft ? 1 : -1);
      if (beside < 0) {
        throw MakeScenarioError(
            scenario, key + ".side",
            "lane " + std::to_string(lane) + " has no lane to its " + std::string(NameOf(a.side)));
      }
      const auto& line = town.lane(lane).centre;
      s = town.lane(beside).centre.Project(line.PointAt(s)).s_m;
      lane = beside;
    }
  } else if (lane >= static_cast<int>(town.lanes.size()) || s > town.lane(lane).centre.length()) {
    throw MakeScenarioError(scenario, key + ".lane",
                            "no place at s = " + std::to_string(s) + " on lane " +
                                std::to_string(lane) + " in town '" + town.name + "'");
  }
  return {lane, s};
}

}  // namespace jointsim::sim
