// Rule-based classifier (perception/classifier.h): each rule on hand-made boxes, then scanned
// vehicles kept and scanned walls, fences, poles and trees rejected.

#include "perception/classifier.h"

#include <gtest/gtest.h>

#include "perception/pipeline.h"
#include "synthetic_scene.h"

namespace jointsim::perception {
namespace {

BoxFit Fit(double length, double width, int points = 200, double z_min = 0.3, double z_max = 1.5) {
  BoxFit fit;
  fit.observed.length_m = length;
  fit.observed.width_m = width;
  fit.box = fit.observed;
  fit.num_points = points;
  fit.z_min_m = z_min;
  fit.z_max_m = z_max;
  return fit;
}

TEST(Classifier, EachRule) {
  const ClassifierConfig c;
  EXPECT_EQ(Classify(Fit(4.5, 1.8), c), ClassReason::kVehicle);
  EXPECT_EQ(Classify(Fit(2.0, 1.8), c), ClassReason::kVehicle);  // an L of a far car
  EXPECT_EQ(Classify(Fit(4.5, 0.1), c), ClassReason::kVehicle);  // its side only
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 5), c), ClassReason::kTooFewPoints);
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 9000), c), ClassReason::kTooManyPoints);
  EXPECT_EQ(Classify(Fit(0.3, 0.3), c), ClassReason::kTooShort);  // pole, trunk
  EXPECT_EQ(Classify(Fit(12.0, 0.3), c), ClassReason::kTooLong);  // wall, fence
  EXPECT_EQ(Classify(Fit(5.0, 3.2), c), ClassReason::kTooWide);
  EXPECT_EQ(Classify(Fit(5.8, 2.9), c), ClassReason::kTooLarge);
  EXPECT_EQ(Classify(Fit(7.4, 2.9, 600, 0.25, 2.1), c), ClassReason::kVehicle);  // a truck
  EXPECT_EQ(Classify(Fit(7.9, 2.95, 600, 0.25, 2.1), c), ClassReason::kTooLarge);
  EXPECT_EQ(Classify(Fit(6.5, 2.5), c), ClassReason::kNotTruck);                 // too low
  EXPECT_EQ(Classify(Fit(7.0, 0.1, 600, 0.3, 2.1), c), ClassReason::kNotTruck);  // a wall
  EXPECT_EQ(Classify(Fit(7.0, 2.0, 600, 0.9, 2.1), c), ClassReason::kNotTruck);  // above a fence
  EXPECT_EQ(Classify(Fit(3.5, 3.0), c), ClassReason::kTooSquare);  // canopy, bush
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 200, 0.3, 3.2), c), ClassReason::kTooTall);
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 200, 0.3, 1.2), c), ClassReason::kTooLow);    // fence
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 200, 1.4, 1.6), c), ClassReason::kFloating);  // roof line
}

// Detections of the front end (stages 1-5) for one scan of the scene.
std::vector<BoxFit> DetectionsOf(const test::Scene& scene) {
  Pipeline pipeline;
  pipeline.Process(test::ScanScene(scene, core::Pose2{}, 0.0, test::LidarSpec{}, 3), 0.0, 0.0,
                   0.05);
  return pipeline.detections();
}

TEST(Classifier, RejectsScannedWallsFencesPolesAndTrees) {
  using test::ObjectKind;
  const struct {
    const char* name;
    std::vector<test::SceneObject> objects;
  } cases[] = {
      {"wall", {test::MakeStatic(ObjectKind::kWall, {5.0, 12.0}, 0.0, 20.0, 0.4, 0.0, 8.0)}},
      // (A wall no longer than a van, seen edge-on, is a van's side to these rules.)
      {"garden wall", {test::MakeStatic(ObjectKind::kWall, {12.0, -6.0}, 0.5, 8.0, 0.3, 0.0, 1.0)}},
      {"fence", {test::MakeStatic(ObjectKind::kFence, {8.0, 7.0}, 0.0, 9.0, 0.05, 0.0, 1.2)}},
      {"pole", {test::MakeStatic(ObjectKind::kPole, {9.0, -4.0}, 0.0, 0.25, 0.25, 0.0, 6.0)}},
      {"tree",
       {test::MakeStatic(ObjectKind::kTrunk, {10.0, 5.0}, 0.0, 0.4, 0.4, 0.0, 2.5),
        test::MakeStatic(ObjectKind::kCanopy, {10.0, 5.0}, 0.3, 3.5, 3.5, 2.2, 6.0)}},
      {"low tree",
       {test::MakeStatic(ObjectKind::kTrunk, {-8.0, 6.0}, 0.0, 0.3, 0.3, 0.0, 1.6),
        test::MakeStatic(ObjectKind::kCanopy, {-8.0, 6.0}, 0.0, 3.2, 3.2, 1.5, 4.0)}},
  };
  for (const auto& c : cases) {
    test::Scene scene;
    scene.objects = c.objects;
    const std::vector<BoxFit> detections = DetectionsOf(scene);
    EXPECT_TRUE(detections.empty())
        << c.name << ": " << detections.size() << " detections, first "
        << (detections.empty() ? 0.0 : detections[0].observed.length_m) << " x "
        << (detections.empty() ? 0.0 : detections[0].observed.width_m) << " z "
        << (detections.empty() ? 0.0 : detections[0].z_min_m) << ".."
        << (detections.empty() ? 0.0 : detections[0].z_max_m);
  }
}

TEST(Classifier, KeepsScannedVehiclesAtAnyHeadingWithinTwentyMetres) {
  int kept = 0, cases = 0;
  for (const double range : {6.0, 12.0, 20.0}) {
    for (const double bearing : {0.0, 0.9, 2.0, -2.6}) {
      for (const double yaw : {0.0, 0.7, 1.5, 2.4}) {
        test::Scene scene;
        scene.objects = {test::MakeVehicle(
            0, {range * std::cos(bearing), range * std::sin(bearing)}, yaw, 4.5, 1.85, 1.5)};
        const std::vector<BoxFit> detections = DetectionsOf(scene);
        ++cases;
        kept += detections.size() == 1 ? 1 : 0;
        EXPECT_GE(detections.size(), 1u)
            << "range " << range << " bearing " << bearing << " yaw " << yaw;
      }
    }
  }
  std::printf("single vehicles detected (exactly one box) in %d of %d views\n", kept, cases);
}

}  // namespace
}  // namespace jointsim::perception
