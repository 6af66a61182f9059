#include "sim/vehicle/physics.h"

#include <box2d/box2d.h>

#include <algorithm>

namespace jointsim::sim {
namespace {

// Body user data: vehicles store actor id + 1; static bodies store 0 and their class in the
// fixture's user data.
int ActorOf(b2Body* body) { return static_cast<int>(body->GetUserData().pointer) - 1; }
SemanticClass ClassOf(b2Fixture* fixture) {
  return static_cast<SemanticClass>(fixture->GetUserData().pointer);
}

void AddFootprint(b2World& world, const Footprint& f) {
  b2BodyDef def;
  def.type = b2_staticBody;
  def.position.Set(static_cast<float>(f.centre.x()), static_cast<float>(f.centre.y()));
  def.angle = static_cast<float>(f.yaw_rad);
  b2Body* body = world.CreateBody(&def);
  b2FixtureDef fixture;
  fixture.userData.pointer = static_cast<uintptr_t>(f.semantic);
  b2PolygonShape box;
  b2CircleShape circle;
  if (f.shape == Footprint::Shape::kBox) {
    box.SetAsBox(static_cast<float>(f.half_length_m), static_cast<float>(f.half_width_m));
    fixture.shape = &box;
  } else {
    circle.m_radius = static_cast<float>(f.radius_m);
    fixture.shape = &circle;
  }
  body->CreateFixture(&fixture);
}

}  // namespace

PhysicsWorld::PhysicsWorld(const Town& town) : world_(std::make_unique<b2World>(b2Vec2(0, 0))) {
  world_->SetAllowSleeping(false);  // bodies are commanded every step
  for (const auto& f : town.footprints) AddFootprint(*world_, f);
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::AddVehicle(int actor_id, const VehicleModel& model,
                              const core::Pose2& T_world_vehicle) {
  if (actor_id != static_cast<int>(vehicles_.size())) {
    throw std::logic_error("PhysicsWorld::AddVehicle: actor ids must be consecutive from 0");
  }
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(T_world_vehicle.x_m),
                   static_cast<float>(T_world_vehicle.y_m));
  def.angle = static_cast<float>(T_world_vehicle.yaw_rad);
  def.userData.pointer = static_cast<uintptr_t>(actor_id + 1);
  def.bullet = true;  // continuous collision between fast vehicles
  b2Body* body = world_->CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(model.length_m / 2), static_cast<float>(model.width_m / 2));
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = static_cast<float>(model.mass_kg / (model.length_m * model.width_m));
  fixture.friction = 0.8f;
  fixture.restitution = 0.1f;
  body->CreateFixture(&fixture);
  vehicles_.push_back(body);
  commanded_velocity_.emplace_back(0.0, 0.0);
}

void PhysicsWorld::CommandPose(int actor_id, const core::Pose2& T_world_target, double dt_s) {
  b2Body* body = vehicles_[static_cast<size_t>(actor_id)];
  const b2Vec2 p = body->GetPosition();
  const Eigen::Vector2d v((T_world_target.x_m - p.x) / dt_s, (T_world_target.y_m - p.y) / dt_s);
  const double w = core::WrapAngle(T_world_target.yaw_rad - body->GetAngle()) / dt_s;
  body->SetLinearVelocity(b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())));
  body->SetAngularVelocity(static_cast<float>(w));
  commanded_velocity_[static_cast<size_t>(actor_id)] = v;
}

void PhysicsWorld::Step(double time_s, double dt_s) {
  // Velocity iterations as Box2D recommends; positions are commanded anyway.
  world_->Step(static_cast<float>(dt_s), 8, 3);

  scratch_.clear();
  for (b2Contact* c = world_->GetContactList(); c != nullptr; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    b2Fixture* fa = c->GetFixtureA();
    b2Fixture* fb = c->GetFixtureB();
    int a = ActorOf(fa->GetBody());
    int b = ActorOf(fb->GetBody());
    SemanticClass cls = SemanticClass::kVehicle;
    if (a < 0) {
      std::swap(a, b);
      cls = ClassOf(fa);
    } else if (b < 0) {
      cls = ClassOf(fb);
    }
    if (a < 0) continue;  // static-static never touches, but be safe
    if (b >= 0 && b < a) std::swap(a, b);
    scratch_.push_back({a, b, b >= 0 ? SemanticClass::kVehicle : cls});
  }
  // Box2D's contact list order depends on its broad phase; sort so events are in a fixed order.
  std::sort(scratch_.begin(), scratch_.end());
  scratch_.erase(std::unique(scratch_.begin(), scratch_.end()), scratch_.end());

  new_contacts_.clear();
  for (const Touch& t : scratch_) {
    if (std::binary_search(touching_.begin(), touching_.end(), t)) continue;
    const Eigen::Vector2d va = commanded_velocity_[static_cast<size_t>(t.actor_a)];
    const Eigen::Vector2d vb = t.actor_b >= 0 ? commanded_velocity_[static_cast<size_t>(t.actor_b)]
                                              : Eigen::Vector2d::Zero();
    new_contacts_.push_back({time_s, t.actor_a, t.actor_b,
                             t.actor_b >= 0 ? SemanticClass::kNone : t.static_class,
                             (va - vb).norm()});
  }
  touching_.swap(scratch_);
}

core::Pose2 PhysicsWorld::PoseOf(int actor_id) const {
  const b2Body* body = vehicles_[static_cast<size_t>(actor_id)];
  return {body->GetPosition().x, body->GetPosition().y, core::WrapAngle(body->GetAngle())};
}

Eigen::Vector2d PhysicsWorld::VelocityOf(int actor_id) const {
  const b2Vec2 v = vehicles_[static_cast<size_t>(actor_id)]->GetLinearVelocity();
  return {v.x, v.y};
}

}  // namespace jointsim::sim
