#include "sim/vehicle/physics.h"

#include <gtest/gtest.h>

namespace jointsim::sim {
namespace {

// An empty town: no static geometry.
Town EmptyTown() {
  Town town;
  town.name = "empty";
  return town;
}

TEST(PhysicsWorld, CommandedPoseIsReachedWithoutContact) {
  const Town town = EmptyTown();
  PhysicsWorld physics(town);
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  physics.AddVehicle(0, sedan, {0.0, 0.0, 0.0});
  physics.CommandPose(0, {0.5, 0.1, 0.02}, 0.05);
  physics.Step(0.05, 0.05);
  const core::Pose2 p = physics.PoseOf(0);
  EXPECT_NEAR(p.x_m, 0.5, 1e-5);
  EXPECT_NEAR(p.y_m, 0.1, 1e-5);
  EXPECT_NEAR(p.yaw_rad, 0.02, 1e-5);
  EXPECT_NEAR(physics.VelocityOf(0).x(), 10.0, 1e-4);
  EXPECT_TRUE(physics.new_contacts().empty());
}

TEST(PhysicsWorld, HeadOnContactIsOneEventWithRelativeSpeed) {
  const Town town = EmptyTown();
  PhysicsWorld physics(town);
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  physics.AddVehicle(0, sedan, {0.0, 0.0, 0.0});
  physics.AddVehicle(1, sedan, {6.0, 0.0, 0.0});  // 1.31 m between bumpers
  std::vector<ContactEvent> events;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.05 * k;
    // Both drive toward each other at 5 m/s.
    physics.CommandPose(0, {0.25 * k, 0.0, 0.0}, 0.05);
    physics.CommandPose(1, {6.0 - 0.25 * k, 0.0, 0.0}, 0.05);
    physics.Step(t, 0.05);
    for (const auto& e : physics.new_contacts()) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);  // a lasting contact is one event, not one per step
  EXPECT_EQ(events[0].actor_a, 0);
  EXPECT_EQ(events[0].actor_b, 1);
  EXPECT_NEAR(events[0].relative_speed_mps, 10.0, 0.5);
  EXPECT_NEAR(events[0].time_s, 0.15, 0.051);  // bumpers meet after 0.131 s
}

TEST(PhysicsWorld, ContactWithStaticFootprintNamesItsClass) {
  Town town = EmptyTown();
  Footprint pole;
  pole.shape = Footprint::Shape::kCircle;
  pole.semantic = SemanticClass::kPole;
  pole.centre = {5.0, 0.0};
  pole.radius_m = 0.15;
  town.footprints.push_back(pole);
  PhysicsWorld physics(town);
  physics.AddVehicle(0, *FindVehicleModel("hatchback"), {0.0, 0.0, 0.0});
  std::vector<ContactEvent> events;
  for (int k = 1; k <= 20; ++k) {
    physics.CommandPose(0, {0.2 * k, 0.0, 0.0}, 0.05);
    physics.Step(0.05 * k, 0.05);
    for (const auto& e : physics.new_contacts()) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].actor_b, -1);
  EXPECT_EQ(events[0].static_class, SemanticClass::kPole);
}

}  // namespace
}  // namespace jointsim::sim
