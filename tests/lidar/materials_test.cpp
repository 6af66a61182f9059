// The reflectivity table (`lidar.materials.reflectivity`, sim/lidar/materials.h): its defaults
// are the published constants, and a changed entry changes the returns of its class, and only
// those, as rho predicts: the range-compensated intensity scales with it and a black car given
// white paint's reflectivity is detected as a white one.

#include "sim/lidar/materials.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "sim/lidar/lidar.h"
#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim {
namespace {

using lidar_scenes::Box;
using lidar_scenes::OneRing;
using lidar_scenes::TownOf;

TEST(Reflectivity, DefaultsAreThePublishedConstants) {
  const ReflectivityTable t;
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kRoad), 0.10);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kSidewalk), 0.30);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kGround), 0.30);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kBuilding), 0.35);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kFence), 0.40);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kPole), 0.25);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kVegetation), 0.50);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kNone), 0.20);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kGlass, PaintColour::kWhite), 0.22);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kTyre, PaintColour::kWhite), 0.03);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kTailLight, PaintColour::kWhite), 2.0);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kPlate, PaintColour::kWhite), 4.0);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kPaint, PaintColour::kRed), 0.50);
  const std::pair<PaintColour, double> paints[] = {
      {PaintColour::kWhite, 0.75},  {PaintColour::kBlack, 0.05}, {PaintColour::kGrey, 0.30},
      {PaintColour::kSilver, 0.55}, {PaintColour::kBlue, 0.20},  {PaintColour::kRed, 0.50},
      {PaintColour::kOther, 0.35}};
  for (const auto& [colour, rho] : paints) {
    EXPECT_EQ(PaintReflectivity(t, colour), rho) << PaintColourName(colour);
  }
}

TEST(Reflectivity, EachEntryServesItsClassOnly) {
  ReflectivityTable t;
  t.fence = 0.9;
  t.plate = 7.0;
  t.paint_blue = 0.6;
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kFence), 0.9);
  EXPECT_EQ(StaticReflectivity(t, SemanticClass::kBuilding), 0.35);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kPlate, PaintColour::kBlue), 7.0);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kPaint, PaintColour::kBlue), 0.6);
  EXPECT_EQ(VehiclePartReflectivity(t, VehiclePart::kPaint, PaintColour::kGrey), 0.30);
}

/// The 8-bit intensity of each building hit, by column azimuth.
std::map<float, int> FacadeIntensities(const ReflectivityTable& table) {
  // A facade facing -x at 10 m: column 0 meets it at normal incidence, the others obliquely.
  const LidarScene scene(
      TownOf({Box({10.0f, -200.0f, 0.0f}, {11.0f, 200.0f, 30.0f}, SemanticClass::kBuilding)}), {},
      false, table);
  Lidar lidar(OneRing(), 1);
  std::vector<LidarPoint> points;
  lidar.Scan(scene, core::Pose2{}, 3, 1, &points);
  std::map<float, int> out;
  for (const LidarPoint& p : points) {
    if (p.semantic == SemanticClass::kBuilding) {
      out[p.azimuth_rad] = static_cast<int>(std::lround(p.intensity * 255.0f));
    }
  }
  return out;
}

TEST(Reflectivity, DoublingTheFacadesDoublesTheirIntensity) {
  ReflectivityTable bright;
  bright.building = 0.70;
  const std::map<float, int> base = FacadeIntensities({});
  const std::map<float, int> doubled = FacadeIntensities(bright);
  ASSERT_GT(base.size(), 100u);
  EXPECT_EQ(base.at(0.0f), 35);  // 100 x 0.35 x cos 0
  EXPECT_EQ(doubled.at(0.0f), 70);
  // Every facade hit of the default table is a hit of the brighter one (more power), with the
  // intensity round(100 x 0.70 cos) = 2 round(100 x 0.35 cos) within the 8-bit rounding.
  for (const auto& [azimuth, value] : base) {
    ASSERT_TRUE(doubled.count(azimuth)) << azimuth;
    EXPECT_LE(std::abs(doubled.at(azimuth) - 2 * value), 1) << azimuth;
  }
  // The same facade with the road's entry changed instead: bit for bit the default cloud.
  ReflectivityTable road_only;
  road_only.road = 0.9;
  EXPECT_EQ(FacadeIntensities(road_only), base);
}

int SedanPoints(const ReflectivityTable& table, PaintColour paint, double distance_m) {
  LidarConfig config;  // the HDL-64E
  config.range_stddev_m = 0.0;
  LidarScene scene(TownOf({}), LoadVehicleMeshes(VehicleModels()), false, table);
  scene.SetVehiclePose(1, {distance_m, 0.0, 0.0}, *FindVehicleModel("sedan"));  // rear to us
  scene.SetVehiclePaint(1, paint);
  scene.Commit();
  Lidar lidar(config, 1);
  std::vector<LidarPoint> points;
  lidar.Scan(scene, core::Pose2{}, 3, 1, &points);
  int n = 0;
  for (const LidarPoint& p : points) n += p.actor_id == 1;
  return n;
}

TEST(Reflectivity, BlackPaintAsBrightAsWhiteIsDetectedAsWhite) {
  // At 60 m black paint (0.05) is beyond its 35 m limit, white (0.75) is not
  // (return_model_test: BlackCarVanishesBeforeAWhiteOne).
  const ReflectivityTable defaults;
  const int white = SedanPoints(defaults, PaintColour::kWhite, 60.0);
  const int black = SedanPoints(defaults, PaintColour::kBlack, 60.0);
  ASSERT_GE(white, 10);
  ASSERT_LE(black, white / 2);
  ReflectivityTable white_black;
  white_black.paint_black = 0.75;
  EXPECT_EQ(SedanPoints(white_black, PaintColour::kBlack, 60.0), white);
  // And white paint made black is lost as black is.
  ReflectivityTable black_white;
  black_white.paint_white = 0.05;
  EXPECT_EQ(SedanPoints(black_white, PaintColour::kWhite, 60.0), black);
}

TEST(Reflectivity, SceneUsesItsTableForPartsAndPaint) {
  ReflectivityTable t;
  t.paint_silver = 0.6;
  t.paint_red = 0.45;
  t.glass = 0.1;
  const std::vector<VehicleMesh> meshes = LoadVehicleMeshes(VehicleModels());
  LidarScene scene(TownOf({}), meshes, false, t);
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  scene.SetVehiclePose(4, {20.0, 0.0, 0.0}, sedan);
  const LidarScene::InstanceLabel* label = &scene.label(1 + 4);  // instance 1 + actor id
  ASSERT_EQ(label->actor_id, 4);
  EXPECT_EQ(label->paint_reflectivity, 0.6f);  // the table's silver until painted
  scene.SetVehiclePaint(4, PaintColour::kRed);
  EXPECT_EQ(label->paint_reflectivity, 0.45f);
  // A window face of the sedan's prototype takes the table's glass.
  const VehicleMesh* mesh = nullptr;
  for (const VehicleMesh& m : meshes) {
    if (m.name == sedan.name) mesh = &m;
  }
  ASSERT_NE(mesh, nullptr);
  bool saw_glass = false;
  for (size_t k = 0; k < mesh->parts.size(); ++k) {
    const float rho = scene.Reflectivity(*label, 0, static_cast<unsigned>(k));
    if (mesh->parts[k] == VehiclePart::kGlass) {
      saw_glass = true;
      EXPECT_EQ(rho, 0.1f);
    } else if (mesh->parts[k] == VehiclePart::kPaint) {
      EXPECT_EQ(rho, 0.45f);
    }
  }
  EXPECT_TRUE(saw_glass);
}

}  // namespace
}  // namespace jointsim::sim
