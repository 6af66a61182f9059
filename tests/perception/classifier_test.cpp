// Rule-based classifier (perception/classifier.h): each rule on hand-made boxes, then scanned
// vehicles kept and scanned walls, fences, poles and trees rejected.

#include "perception/classifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/random.h"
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
  // Truck-sized but floating: a wall above a fence, or a truck behind one (SelectVehicles).
  EXPECT_EQ(Classify(Fit(7.0, 2.0, 600, 0.9, 2.1), c), ClassReason::kFloating);
  EXPECT_EQ(Classify(Fit(4.5, 0.1, 300, 0.3, 2.1), c), ClassReason::kWall);     // up to the ceiling
  EXPECT_EQ(Classify(Fit(4.5, 0.1, 300, 0.3, 1.6), c), ClassReason::kVehicle);  // a car's side
  EXPECT_EQ(Classify(Fit(3.5, 3.0), c), ClassReason::kTooSquare);               // canopy, bush
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 200, 0.3, 3.2), c), ClassReason::kTooTall);
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 200, 0.3, 1.2), c), ClassReason::kTooLow);    // fence
  EXPECT_EQ(Classify(Fit(4.5, 1.8, 200, 1.4, 1.6), c), ClassReason::kFloating);  // roof line
}

// Detections of the front end (stages 1-5) for one scan of the scene.
std::vector<BoxFit> DetectionsOf(const test::Scene& scene) {
  Pipeline pipeline;
  const PerceptionFrame frame = pipeline.Process(
      test::ScanScene(scene, core::Pose2{}, 0.0, test::LidarSpec{}, 3), 0.0, 0.0, 0.05);
  return {frame.detections.begin(), frame.detections.end()};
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
      // A wall piece as long as a truck, taller than the region ceiling, but thin.
      {"house wall", {test::MakeStatic(ObjectKind::kWall, {9.0, 7.0}, 0.3, 7.4, 0.3, 0.0, 5.0)}},
      // A canopy low enough to enter the region, over no vehicle: floating, nothing hides it.
      {"canopy alone",
       {test::MakeStatic(ObjectKind::kCanopy, {11.0, -5.0}, 0.0, 2.2, 2.0, 1.1, 3.0)}},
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

TEST(Classifier, KeepsTrucksWithinTwentyMetres) {
  // A 7.4 m x 2.4 m x 3.2 m box truck: longer than a car, so the truck rules apply (tall, down
  // to the ground, deep enough). Seen square from the side, this box model is a thin wall to
  // the rules, as any 7 m wall piece (a real truck shows its chassis and far wheels under the
  // box: LidarSensing.EveryVehicleModelIsDetectedWithItsHeading); every other view is kept.
  int cases = 0;
  for (const double range : {8.0, 13.0, 19.0}) {
    for (const double bearing : {0.0, 0.9, 2.0, -2.6}) {
      for (const double yaw : {0.0, 0.4, 0.7, 1.1, 1.5, 2.0, 2.4, 2.8}) {
        test::Scene scene;
        const Eigen::Vector2d centre =
            range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
        // The end facing the sensor, if any, seen at least 20 deg off its plane.
        const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
        bool end_seen = false;
        for (const double sign : {1.0, -1.0}) {
          const Eigen::Vector2d end = centre + sign * 3.7 * axis;
          end_seen = end_seen || sign * axis.dot(-end) > std::sin(0.35) * end.norm();
        }
        if (!end_seen) continue;
        scene.objects = {test::MakeVehicle(0, centre, yaw, 7.4, 2.4, 3.2)};
        const std::vector<BoxFit> detections = DetectionsOf(scene);
        const std::string where = "range " + std::to_string(range) + " bearing " +
                                  std::to_string(bearing) + " yaw " + std::to_string(yaw);
        ASSERT_EQ(detections.size(), 1u) << where;
        double e = std::fmod(std::abs(detections[0].box.yaw_rad - yaw), core::kPi);
        e = std::min(e, core::kPi - e);
        EXPECT_LT(e, 1.0 * core::kPi / 180.0) << where;
        EXPECT_LT((detections[0].box.centre - centre).norm(), 2.0) << where;
        ++cases;
      }
    }
  }
  EXPECT_GE(cases, 57);
}

TEST(Classifier, FloatingClusterHiddenBehindAVehicleIsOne) {
  // Stage 5 on hand-made fits: a car 6.7 m behind the ego, and behind it the top of an SUV
  // (what shows over the car's roof: z 1.05-1.74 m, 2.5 m x 2.0 m).
  const ClassifierConfig config;
  const LShapeConfig lshape;
  BoxFit car = Fit(4.3, 1.9, 380, 0.25, 1.45);
  car.observed.centre = {-6.5, 0.0};
  car.box = car.observed;
  car.box.length_m = lshape.min_length_m;
  BoxFit top = Fit(2.5, 2.0, 110, 1.05, 1.74);
  top.observed.centre = {-13.8, 0.0};
  top.box = top.observed;
  top.box.centre = {-14.9, 0.0};  // as completed away from the sensor
  top.box.length_m = lshape.min_length_m;
  ASSERT_EQ(Classify(top, config), ClassReason::kFloating);
  std::vector<BoxFit> out;
  SelectVehicles({car, top}, config, lshape, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].occluded);
  EXPECT_TRUE(out[1].occluded);
  // Across the line of sight about the seen part; along it from occluded_setback_m before the
  // seen part's near edge (x = -12.55): the box spans -12.05 .. -16.85.
  EXPECT_NEAR(out[1].box.centre.x(), -12.55 + config.occluded_setback_m - 0.5 * lshape.min_length_m,
              1e-12);
  EXPECT_NEAR(out[1].box.centre.y(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(out[1].box.length_m, lshape.min_length_m);
  // Not behind anything: a floating cluster stays rejected.
  SelectVehicles({top}, config, lshape, out);
  EXPECT_TRUE(out.empty());
  // Behind the car but thin (a wall's top over a fence line), or too high: rejected.
  BoxFit thin = top;
  thin.observed.width_m = 0.1;
  BoxFit high = top;
  high.z_min_m = config.occluded_max_bottom_m + 0.1;
  SelectVehicles({car, thin, high}, config, lshape, out);
  EXPECT_EQ(out.size(), 1u);
  // A piece inside the car's completed box (its roof, split off) is no vehicle of its own.
  BoxFit roof = top;
  roof.observed.centre = {-8.2, 0.0};
  roof.observed.length_m = 1.0;
  SelectVehicles({car, roof}, config, lshape, out);
  EXPECT_EQ(out.size(), 1u);
}

// Points of a vertical wall across the line of sight at x, from y0 to y1, z from 0.2 m to top.
Points3f Wall(double x, double y0, double y1, double top) {
  Points3f points;
  for (double y = y0; y <= y1 + 1e-9; y += 0.1)
    for (double z = 0.2; z <= top + 1e-9; z += 0.1)
      points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  return points;
}

// The fit as a vehicle crossing x metres ahead: its length across the line of sight.
BoxFit CrossingAhead(BoxFit fit, double x) {
  fit.observed.centre = {x, 0.0};
  fit.observed.yaw_rad = 0.5 * core::kPi;
  fit.box = fit.observed;
  return fit;
}

TEST(Classifier, FloatingClusterHiddenBehindAWallIsOne) {
  // The upper body of a car crossing 30 m ahead (z 1.1-1.6 m, 4 m x 1.8 m), seen over a garden
  // wall 20 m ahead; the sensor 1.9 m up. The ray through its lowest return at its nearest
  // corner (29.2 m) passes the wall 1.9 - 0.8 * 20 / 29.2 = 1.35 m up, so a wall 1.3 m high
  // explains what is missing (within the tolerance, 0.17 m at 20 m) and a 0.5 m kerb does not.
  ClassifierConfig config;
  config.sensor_z_m = 1.9;
  const LShapeConfig lshape;
  const BoxFit top = CrossingAhead(Fit(4.0, 1.8, 90, 1.1, 1.6), 30.0);
  ASSERT_EQ(Classify(top, config), ClassReason::kFloating);
  const Eigen::Vector2d sensor = lshape.sensor_xy_ego;
  const double tol = config.occluder_tolerance_rad;
  EXPECT_DOUBLE_EQ(StaticOcclusionShare(top, Wall(20.0, -3.0, 3.0, 1.3), sensor, 1.9, tol), 1.0);
  EXPECT_DOUBLE_EQ(StaticOcclusionShare(top, Wall(20.0, -3.0, 3.0, 0.5), sensor, 1.9, tol), 0.0);
  // Beyond the cluster: hides nothing. Across a quarter of the span: a quarter (of 16 bins).
  EXPECT_DOUBLE_EQ(StaticOcclusionShare(top, Wall(35.0, -3.0, 3.0, 1.3), sensor, 1.9, tol), 0.0);
  const double quarter = StaticOcclusionShare(top, Wall(20.0, 0.68, 3.0, 1.3), sensor, 1.9, tol);
  EXPECT_NEAR(quarter, 0.25, 1.0 / 16.0 + 1e-12);
  // A long cluster seen broadside near the sensor (8 m of a truck's top at 10 m): its near
  // edge is nearer than its corners, and its own points hide nothing of it.
  BoxFit band = Fit(8.0, 0.6, 300, 1.6, 2.1);
  band.observed.centre = {10.3, 0.0};
  band.observed.yaw_rad = 0.5 * core::kPi;
  band.box = band.observed;
  Points3f own;
  for (double y = -4.0; y <= 4.0; y += 0.1)
    for (double z = 1.6; z <= 2.1; z += 0.1)
      own.emplace_back(10.0f, static_cast<float>(y), static_cast<float>(z));
  EXPECT_DOUBLE_EQ(StaticOcclusionShare(band, own, sensor, 1.9, tol), 0.0);
  // Stage 5: kept as an occluded vehicle behind the wall, not without it or with the rule off.
  std::vector<BoxFit> out;
  const Points3f wall = Wall(20.0, -3.0, 3.0, 1.3);
  SelectVehicles({top}, config, lshape, out, wall);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].occluded);
  SelectVehicles({top}, config, lshape, out, Wall(20.0, -3.0, 3.0, 0.5));
  EXPECT_TRUE(out.empty());
  config.occluded_by_static = false;
  SelectVehicles({top}, config, lshape, out, wall);
  EXPECT_TRUE(out.empty());
  config.occluded_by_static = true;
  // The seed-9 CI truck crossing 24 m ahead (7.2 m x 2.4 m, returns from z 0.87 m up: its
  // wheels and lower body hidden) behind a 1.2 m garden wall 20 m ahead; the sensor 1.9 m up.
  // The ray through its lowest return at its nearest side (22.8 m) passes the wall 1.0 m up.
  // Before, every truck-sized cluster not reaching the ground was rejected (not_truck): this
  // one for 23 frames at 19-24 m.
  const BoxFit truck = CrossingAhead(Fit(7.2, 2.4, 300, 0.87, 2.08), 24.0);
  ASSERT_EQ(Classify(truck, config), ClassReason::kFloating);
  out.clear();
  SelectVehicles({truck}, config, lshape, out, Wall(20.0, -5.0, 5.0, 1.2));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].occluded);
  EXPECT_NEAR(out[0].box.centre.y(), 0.0, 1e-9);
  EXPECT_GE(out[0].box.length_m, 7.2);
  // Nothing nearer hides its lower part (a wall above a fence, the fence at its own face):
  // rejected, as are thin truck-sized clusters (walls) behind the garden wall.
  SelectVehicles({truck}, config, lshape, out, Wall(22.9, -5.0, 5.0, 0.9));
  EXPECT_TRUE(out.empty());
  BoxFit thin = truck;
  thin.observed.width_m = 0.1;
  thin.box = thin.observed;
  EXPECT_EQ(Classify(thin, config), ClassReason::kNotTruck);
  SelectVehicles({thin}, config, lshape, out, Wall(20.0, -5.0, 5.0, 1.2));
  EXPECT_TRUE(out.empty());
}

TEST(Classifier, OccludedBoxExtendsAlongTheLineOfSight) {
  const Eigen::Vector2d sensor = Eigen::Vector2d::Zero();
  // A van's upper rear seen end-on over a car 24 m ahead: observed 1.9 m across, 0.7 m deep
  // (x 21.5 .. 22.2); the completed box is 4.8 m along the line of sight.
  core::OrientedBox observed{{21.85, 0.0}, core::kPi / 2.0, 1.9, 0.7};
  core::OrientedBox completed{{21.85, 0.0}, 0.0, 4.8, 1.9};
  core::OrientedBox box = OccludedBox(observed, completed, sensor, 4.8, 1.9, 0.5);
  EXPECT_NEAR(box.centre.x(), 21.5 - 0.5 + 2.4, 1e-12);  // starts 0.5 m before the seen rear
  EXPECT_NEAR(box.centre.y(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(box.length_m, 4.8);
  EXPECT_DOUBLE_EQ(box.width_m, 1.9);
  // The same seen behind the ego (the sensor's other side): extended the other way.
  observed.centre = {-21.85, 0.0};
  completed.centre = observed.centre;
  box = OccludedBox(observed, completed, sensor, 4.8, 1.9, 0.5);
  EXPECT_NEAR(box.centre.x(), -(21.5 - 0.5 + 2.4), 1e-12);
  // Seen from the side (the line of sight along y): across it the box stays centred on the
  // seen part, and it never ends before the seen part does.
  observed = {{0.0, 15.0}, 0.0, 6.0, 1.2};
  completed = {{0.0, 15.0}, 0.0, 6.0, 1.9};
  box = OccludedBox(observed, completed, sensor, 4.8, 1.9, 2.0);
  EXPECT_NEAR(box.centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(box.centre.y(), 15.0 + 0.6 - 1.9 / 2.0, 1e-12);  // ends with the seen part
  EXPECT_DOUBLE_EQ(box.length_m, 6.0);
}

TEST(Classifier, HeightRulesRelaxWithRangeForDeepClustersOnly) {
  const ClassifierConfig c;
  const auto at = [](BoxFit fit, double x) {
    fit.observed.centre = {x, 0.0};
    fit.box.centre = fit.observed.centre;
    return fit;
  };
  // A car 45 m away whose highest return is 1.15 m (its roof a beam spacing higher): slack
  // 0.0087 x 25 m = 0.22 m. Nearer than range_slack_from_m the same cluster is too low.
  const BoxFit far_car = Fit(2.2, 1.8, 40, 0.5, 1.15);
  EXPECT_NEAR(RangeSlack(c, 45.0), 0.0087 * 25.0, 1e-12);
  EXPECT_DOUBLE_EQ(RangeSlack(c, 15.0), 0.0);
  EXPECT_EQ(Classify(at(far_car, 45.0), c), ClassReason::kVehicle);
  EXPECT_EQ(Classify(at(far_car, 15.0), c), ClassReason::kTooLow);
  EXPECT_EQ(Classify(at(Fit(2.2, 1.8, 40, 0.5, 1.05), 45.0), c), ClassReason::kTooLow);
  // Thin (a fence as high as the far car's top returns) or short in height (a hedge's top
  // seen over a nearer wall): no slack.
  EXPECT_EQ(Classify(at(Fit(4.0, 0.1, 40, 0.5, 1.15), 45.0), c), ClassReason::kTooLow);
  EXPECT_EQ(Classify(at(Fit(3.0, 2.0, 40, 0.85, 1.15), 45.0), c), ClassReason::kTooLow);
  // The wall rule, which rejects, relaxes for every cluster: a 1.9 m wall at 45 m is a wall,
  // at 10 m a van's side.
  EXPECT_EQ(Classify(at(Fit(4.5, 0.1, 300, 0.3, 1.9), 45.0), c), ClassReason::kWall);
  EXPECT_EQ(Classify(at(Fit(4.5, 0.1, 300, 0.3, 1.9), 10.0), c), ClassReason::kVehicle);
  // A truck seen at 40 m whose lowest return is 0.6 m (long_max_bottom_m 0.5 + 0.17).
  EXPECT_EQ(Classify(at(Fit(7.2, 2.4, 300, 0.6, 2.05), 40.0), c), ClassReason::kVehicle);
  EXPECT_EQ(Classify(at(Fit(7.2, 2.4, 300, 0.6, 2.05), 15.0), c), ClassReason::kFloating);
}

TEST(Classifier, BoxFreeRulesRejectOnlyWhatClassifyRejects) {
  // CouldBeVehicle lets the L-shape fit skip a cluster only when Classify would reject its
  // box: on random clusters at every range, a vehicle is never pre-filtered.
  const ClassifierConfig config;
  const LShapeConfig lshape;
  LShapeWorkspace ws;
  const core::CounterRng rng(17, core::RandomPurpose::kPerception, 5);
  uint64_t draw = 0;
  const auto uniform = [&](double lo, double hi) { return rng.Uniform(draw++, lo, hi); };
  int vehicles = 0, filtered = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double range = uniform(5.0, 60.0);
    const double bearing = uniform(-core::kPi, core::kPi);
    const double length = uniform(0.5, 7.0), width = uniform(0.05, 2.5);
    const double bottom = uniform(0.0, 1.6), height = uniform(0.1, 1.8);
    const double yaw = uniform(0.0, core::kPi);
    Points3f points;
    const int n = 8 + static_cast<int>(uniform(0.0, 60.0));
    for (int k = 0; k < n; ++k) {
      const double u = uniform(-0.5, 0.5) * length, v = uniform(-0.5, 0.5) * width;
      points.emplace_back(
          static_cast<float>(range * std::cos(bearing) + u * std::cos(yaw) - v * std::sin(yaw)),
          static_cast<float>(range * std::sin(bearing) + u * std::sin(yaw) + v * std::cos(yaw)),
          static_cast<float>(bottom + uniform(0.0, height)));
    }
    std::vector<int32_t> indices(points.size());
    for (size_t k = 0; k < indices.size(); ++k) indices[k] = static_cast<int32_t>(k);
    const BoxFit fit = FitLShape(points, indices.data(), n, lshape, ws);
    const bool vehicle = Classify(fit, config) == ClassReason::kVehicle;
    const bool candidate = CouldBeVehicle(points, indices.data(), n, config);
    vehicles += vehicle;
    filtered += !candidate;
    EXPECT_TRUE(candidate || !vehicle) << "trial " << trial << " at " << range << " m";
  }
  EXPECT_GT(vehicles, 100);  // both outcomes are well represented
  EXPECT_GT(filtered, 500);
}

TEST(Classifier, OcclusionShareOfBoxesSeenFromTheSensor) {
  core::OrientedBox near_box{{6.0, 0.0}, 0.0, 4.0, 2.0};
  core::OrientedBox far_box{{14.0, 0.0}, 0.0, 4.0, 2.0};
  const Eigen::Vector2d sensor = Eigen::Vector2d::Zero();
  // Straight behind: the near box's span (atan(1/4) each way) covers the far one's
  // (atan(1/12)) completely; the other way round nothing is hidden.
  EXPECT_DOUBLE_EQ(OcclusionShare(far_box, near_box, sensor), 1.0);
  EXPECT_DOUBLE_EQ(OcclusionShare(near_box, far_box, sensor), 0.0);
  // Shifted 4 m sideways, the far box spans atan(3/16)..atan(5/12) = 10.6..22.6 deg, of which
  // the near box's 14.0 deg edge hides 0.28.
  far_box.centre.y() = 4.0;
  EXPECT_NEAR(
      OcclusionShare(far_box, near_box, sensor),
      (std::atan(0.25) - std::atan(3.0 / 16.0)) / (std::atan(5.0 / 12.0) - std::atan(3.0 / 16.0)),
      1e-12);
}

}  // namespace
}  // namespace jointsim::perception
