#include "sim/spawn.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/oriented_box.h"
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

namespace jointsim::sim {
namespace {

core::OrientedBox BoxOf(const PlacedVehicle& v) {
  return {v.T_world_vehicle.translation(), v.T_world_vehicle.yaw_rad, v.model->length_m,
          v.model->width_m};
}

bool Overlaps(const core::OrientedBox& box, const Footprint& f) {
  if (f.shape == Footprint::Shape::kBox) {
    return core::BoxesOverlap(box,
                              {f.centre, f.yaw_rad, 2.0 * f.half_length_m, 2.0 * f.half_width_m});
  }
  // A circle: the box's nearest point to the centre, in the box's frame.
  const Eigen::Vector2d d = f.centre - box.centre;
  const double along = std::clamp(d.dot(box.axis()), -0.5 * box.length_m, 0.5 * box.length_m);
  const double across = std::clamp(d.dot(box.normal()), -0.5 * box.width_m, 0.5 * box.width_m);
  return (d - along * box.axis() - across * box.normal()).norm() <= f.radius_m;
}

/// Vehicle i's name and the key that placed it.
std::pair<std::string, std::string> WhoAndKey(const Scenario& scenario, size_t i) {
  if (i == 0) {
    const bool s_written = scenario.marks.count("ego.spawn_s_m") > 0 ||
                           scenario.override_origins.count("ego.spawn_s_m") > 0;
    return {"the ego (" + scenario.ego.model + ")", s_written ? "ego.spawn_s_m" : "ego.spawn_lane"};
  }
  if (i <= scenario.actors.size()) {
    const ActorConfig& a = scenario.actors[i - 1];
    const std::string key = "actors." + std::to_string(i - 1);
    return {"actor '" + a.name + "' (" + a.model + ")",
            key + (a.ahead_of_ego_m >= 0.0 ? ".ahead_of_ego_m" : ".s_m")};
  }
  return {"NPC " + std::to_string(i - scenario.actors.size()), ""};
}

std::string Place(const Eigen::Vector2d& p_world) {
  std::ostringstream text;
  text.precision(6);
  text << "(" << p_world.x() << ", " << p_world.y() << ")";
  return text.str();
}

std::string Place(const PlacedVehicle& v) { return Place(v.T_world_vehicle.translation()); }

}  // namespace

void CheckSpawnOverlaps(const Scenario& scenario, const Town& town,
                        const std::vector<PlacedVehicle>& vehicles) {
  const size_t scripted = std::min(vehicles.size(), scenario.actors.size() + 1);  // + the ego
  for (size_t i = 0; i < scripted; ++i) {
    const auto [who, key] = WhoAndKey(scenario, i);
    const core::OrientedBox box = BoxOf(vehicles[i]);
    for (size_t j = 0; j < vehicles.size(); ++j) {
      if (j == i || !core::BoxesOverlap(box, BoxOf(vehicles[j]))) continue;
      // A pair of scripted vehicles is reported at the one placed later.
      const size_t later = j < scripted ? std::max(i, j) : i;
      const size_t other = later == i ? j : i;
      const auto [later_who, later_key] = WhoAndKey(scenario, later);
      throw MakeScenarioError(scenario, later_key,
                              later_who + " placed at " + Place(vehicles[later]) + " overlaps " +
                                  WhoAndKey(scenario, other).first + " at " +
                                  Place(vehicles[other]) + ": it would collide at t = 0");
    }
    for (const Footprint& f : town.footprints) {
      if (!Overlaps(box, f)) continue;
      throw MakeScenarioError(scenario, key,
                              who + " placed at " + Place(vehicles[i]) + " overlaps a static " +
                                  SemanticClassName(f.semantic) + " footprint at " +
                                  Place(f.centre) + ": it would collide at t = 0");
    }
  }
}

}  // namespace jointsim::sim
