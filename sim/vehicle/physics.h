#pragma once
// Box2D world behind one RAII wrapper: a dynamic body per vehicle, a static body per town
// footprint. The caller commands each vehicle body by the pose it must reach at the end of the
// step; Box2D moves it there unless a contact intervenes. Contacts are read after the step, as
// events, never through callbacks (Box2D's own advice for deterministic user code).

#include <cstdint>
#include <memory>
#include <vector>

#include "core/pose2.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_model.h"

class b2World;
class b2Body;

namespace jointsim::sim {

/// A contact that began during a step.
struct ContactEvent {
  double time_s = 0.0;
  int actor_a = -1;  ///< the lower actor id
  int actor_b = -1;  ///< the other actor, or -1 for static geometry
  SemanticClass static_class = SemanticClass::kNone;  ///< when actor_b == -1
  double relative_speed_mps = 0.0;  ///< |v_a - v_b| as commanded just before the step
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const Town& town);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Adds a vehicle body; actor ids must be added in increasing order, starting at 0.
  void AddVehicle(int actor_id, const VehicleModel& model, const core::Pose2& T_world_vehicle);

  /// Sets the body's velocity so that it reaches T_world_target after dt (no contact).
  void CommandPose(int actor_id, const core::Pose2& T_world_target, double dt_s);

  /// Advances the world by dt and collects the contacts that began during it.
  void Step(double time_s, double dt_s);

  core::Pose2 PoseOf(int actor_id) const;
  Eigen::Vector2d VelocityOf(int actor_id) const;
  /// Contacts that began in the last Step, in (actor_a, actor_b, static class) order.
  const std::vector<ContactEvent>& new_contacts() const { return new_contacts_; }
  size_t vehicle_count() const { return vehicles_.size(); }

 private:
  struct Touch {
    int actor_a;
    int actor_b;
    SemanticClass static_class;
    auto operator<=>(const Touch&) const = default;
  };
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> vehicles_;
  std::vector<Eigen::Vector2d> commanded_velocity_;
  std::vector<Touch> touching_;  ///< sorted; pairs touching after the last step
  std::vector<Touch> scratch_;
  std::vector<ContactEvent> new_contacts_;
};

}  // namespace jointsim::sim
