#pragma once
// Where the vehicles of a scenario start (DESIGN.md "Scenario"): places along the town's road
// lanes, the ego's place, the scripted actors' places and the NPCs' places on the seeded
// shuffle. Free functions of the scenario and the town; World adds the vehicles they name.
// Each throws ScenarioError naming the key when the town cannot hold what the scenario asks.

#include <utility>
#include <vector>

#include "core/pose2.h"
#include "sim/ego/planner_ego.h"
#include "sim/scenario/scenario.h"
#include "sim/town/town.h"
#include "sim/traffic/traffic.h"

namespace jointsim::sim {

/// A place on a lane: where a vehicle spawns.
struct SpawnSlot {
  int lane_id = -1;
  double s_m = 0.0;
};

/// Places along every road lane, spawn_gap_m apart, away from the lanes' ends (in lane order).
std::vector<SpawnSlot> SpawnSlots(const Town& town, double spawn_gap_m);

/// The slots in the scenario seed's Fisher-Yates order. Throws when fewer than the NPCs plus the
/// ego fit.
std::vector<SpawnSlot> ShuffledSpawnSlots(const Scenario& scenario, const Town& town);

/// The ego's place: ego.spawn_lane / spawn_s_m when given, else the first shuffled slot.
SpawnSlot EgoSpawnSlot(const Scenario& scenario, const Town& town,
                       const std::vector<SpawnSlot>& shuffled);

/// The first traffic.vehicles shuffled slots that keep spawn_gap_m from every taken place.
std::vector<SpawnSlot> NpcSpawnSlots(const Scenario& scenario,
                                     const std::vector<SpawnSlot>& shuffled,
                                     const std::vector<SpawnSlot>& taken);

/// Scripted actor `index`: `ahead_of_ego_m` along the planner ego's route (on the lane beside
/// it for side left/right), or at its lane and s_m, checked against the town.
SpawnSlot ScriptedActorSlot(const Scenario& scenario, const Town& town, const Traffic& traffic,
                            const PlannerEgo* planner_ego, size_t index);

/// A vehicle where set-up put it: vehicle index (0 the ego, then the scripted actors in their
/// order, then the NPCs), model and pose.
struct PlacedVehicle {
  const VehicleModel* model = nullptr;
  core::Pose2 T_world_vehicle;
};

/// The ego and every scripted actor must start clear of every other vehicle and of the town's
/// static footprints (buildings, poles, trees): a vehicle inside another collides at t = 0.
/// Throws ScenarioError at the key that placed the later of two overlapping vehicles (an
/// actor's ahead_of_ego_m or lane / s_m, the ego's spawn_lane / spawn_s_m).
void CheckSpawnOverlaps(const Scenario& scenario, const Town& town,
                        const std::vector<PlacedVehicle>& vehicles);

}  // namespace jointsim::sim
