// Tests for sim/spawn: vehicles placed inside another vehicle or a static footprint are refused
// before the run (CheckSpawnOverlaps, called by World's set-up), naming the key that placed them.

#include "sim/spawn.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/world.h"

namespace jointsim::sim {
namespace {

std::string WorldError(const std::string& text) {
  try {
    const World world(LoadScenarioText(text, "spawn.yaml"));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

constexpr char kStraight[] = R"yaml(name: spawn
town: straight
traffic: {vehicles: 0}
ego: {driver: planner, spawn_lane: 0, spawn_s_m: 20}
)yaml";

TEST(SpawnOverlap, ActorInsideTheEgoIsRefusedAtItsKey) {
  const std::string error =
      WorldError(std::string(kStraight) + "actors:\n  - {name: lead, ahead_of_ego_m: 0}\n");
  EXPECT_EQ(error.rfind("spawn.yaml:6:18: key 'actors.0.ahead_of_ego_m': actor 'lead' (sedan) "
                        "placed at (",
                        0),
            0u)
      << error;
  EXPECT_NE(error.find("overlaps the ego (sedan) at ("), std::string::npos) << error;
  EXPECT_NE(error.find("it would collide at t = 0"), std::string::npos) << error;
}

TEST(SpawnOverlap, TwoActorsOnOnePlaceNameTheLaterOne) {
  const std::string error = WorldError(std::string(kStraight) +
                                       "actors:\n  - {name: a, ahead_of_ego_m: 30}\n"
                                       "  - {name: b, model: truck, ahead_of_ego_m: 33}\n");
  EXPECT_NE(error.find("key 'actors.1.ahead_of_ego_m': actor 'b' (truck)"), std::string::npos)
      << error;
  EXPECT_NE(error.find("overlaps actor 'a' (sedan)"), std::string::npos) << error;
}

TEST(SpawnOverlap, ClearPlacesAreAccepted) {
  EXPECT_NO_THROW(World(LoadScenarioText(
      std::string(kStraight) + "actors:\n  - {name: a, ahead_of_ego_m: 6}\n", "ok.yaml")));
}

TEST(SpawnOverlap, StaticFootprintsBoxAndCircle) {
  const Scenario scenario = LoadScenarioText(kStraight, "spawn.yaml");
  const VehicleModel* sedan = FindVehicleModel("sedan");
  ASSERT_NE(sedan, nullptr);
  Town town;
  town.name = "test";
  Footprint pole;
  pole.shape = Footprint::Shape::kCircle;
  pole.semantic = SemanticClass::kPole;
  pole.centre = {10.0, 1.0};  // its edge at y = 0.8, inside the sedan's side (y = 0.925)
  pole.radius_m = 0.2;
  town.footprints.push_back(pole);
  const std::vector<PlacedVehicle> at_pole = {{sedan, {10.0, 0.0, 0.0}}};
  try {
    CheckSpawnOverlaps(scenario, town, at_pole);
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("spawn.yaml:4:39: key 'ego.spawn_s_m': the ego (sedan) "
                                         "placed at (10, 0) overlaps a static pole footprint"),
              std::string::npos)
        << e.what();
  }
  // Moved 0.4 m away, the sedan's side (y = 0.525) is clear of the pole: accepted.
  EXPECT_NO_THROW(CheckSpawnOverlaps(scenario, town, {{sedan, {10.0, -0.4, 0.0}}}));
  Footprint building;
  building.centre = {30.0, 0.0};
  building.half_length_m = 1.0;
  building.half_width_m = 1.0;
  town.footprints = {building};
  // The building spans x 29..31; the sedan (4.69 m) reaches x 29.35 from 27, 28.35 from 26.
  EXPECT_THROW(CheckSpawnOverlaps(scenario, town, {{sedan, {27.0, 0.0, 0.0}}}), ScenarioError);
  EXPECT_NO_THROW(CheckSpawnOverlaps(scenario, town, {{sedan, {26.0, 0.0, 0.0}}}));
}

}  // namespace
}  // namespace jointsim::sim
