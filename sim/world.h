#pragma once
// The closed loop: one World owns the town, the traffic, the physics and the actors, and
// advances them by fixed ticks in a fixed order of named stages (Box2D's staged step), timing
// each stage into a profile. Set-up validates everything that depends on the town (capacity,
// spawn positions) and throws ScenarioError, so a bad scenario fails before any output exists.

#include <memory>
#include <string>
#include <vector>

#include "core/profiler.h"
#include "sim/scenario/scenario.h"
#include "sim/town/town.h"
#include "sim/traffic/traffic.h"
#include "sim/vehicle/physics.h"

namespace jointsim::sim {

enum class ActorRole : uint8_t { kEgo, kNpc };

struct Actor {
  int id = -1;  ///< 0 is the ego
  ActorRole role = ActorRole::kNpc;
  const VehicleModel* model = nullptr;
};

/// A vehicle's true state after a tick, from the physics bodies.
struct VehicleState {
  core::Pose2 T_world_vehicle;
  Eigen::Vector2d velocity_world_mps = Eigen::Vector2d::Zero();
  double speed_mps = 0.0;
};

class World {
 public:
  /// Builds the town, places the ego and the traffic. Throws ScenarioError on a scenario the
  /// town cannot hold (too many vehicles, a bad spawn lane).
  explicit World(const Scenario& scenario);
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
  /// Traffic's view of each driver, index == actor id (every actor is lane-driven for now).
  const std::vector<DriverStatus>& drivers() const { return traffic_.drivers(); }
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
  void ReadPhysics();

  Scenario scenario_;
  Town town_;
  Traffic traffic_;
  PhysicsWorld physics_;
  std::vector<Actor> actors_;
  std::vector<VehicleState> vehicles_;
  core::StageProfiler profiler_;
  int stage_traffic_ = -1;
  int stage_physics_ = -1;
  int stage_tick_ = -1;
  int64_t tick_ = 0;
  int64_t total_ticks_ = 0;
};

}  // namespace jointsim::sim
