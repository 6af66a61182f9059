// RANSAC ground plane (perception/ground.h): a known plane under 30 % outliers.

#include "perception/ground.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::perception {
namespace {

// z = a + b x + c y, sampled over a 60 m x 60 m square with 2 cm noise, plus outliers spread
// through the volume above (cars, walls, vegetation) and below (multipath).
Points3f PlaneWithOutliers(double a, double b, double c, int inliers, int outliers) {
  const core::CounterRng rng(42, core::RandomPurpose::kPerception, 1);
  uint64_t k = 0;
  Points3f points;
  for (int i = 0; i < inliers + outliers; ++i) {
    const double x = rng.Uniform(k++, -30.0, 30.0), y = rng.Uniform(k++, -30.0, 30.0);
    const double z = i % 10 < 3 ? rng.Uniform(k++, -1.0, 3.0)  // 30 % outliers, interleaved
                                : a + b * x + c * y + 0.02 * rng.Normal(k++);
    points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  }
  return points;
}

TEST(Ground, FindsKnownPlaneUnderThirtyPercentOutliers) {
  const double a = 0.04, b = 0.02, c = -0.01;  // tilt ~1.28 deg
  const Points3f points = PlaneWithOutliers(a, b, c, 7000, 3000);
  const Eigen::Vector3d true_normal = Eigen::Vector3d(-b, -c, 1.0).normalized();
  GroundWorkspace ws;
  for (uint64_t frame = 0; frame < 20; ++frame) {
    const GroundPlane plane = FitGroundPlane(points, GroundConfig{}, frame, ws);
    ASSERT_TRUE(plane.found);
    const double angle_deg =
        std::acos(std::min(1.0, plane.normal.dot(true_normal))) * 180.0 / core::kPi;
    EXPECT_LT(angle_deg, 0.5) << "frame " << frame;
    // Height of the fitted plane at the origin and at 20 m: within 1 cm of the true one.
    for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 0),
                                      Eigen::Vector2d(0, -20), Eigen::Vector2d(-14, 14)}) {
      const double z_fit =
          -(plane.offset_m + plane.normal.x() * xy.x() + plane.normal.y() * xy.y()) /
          plane.normal.z();
      EXPECT_NEAR(z_fit, a + b * xy.x() + c * xy.y(), 0.01) << "frame " << frame;
    }
    EXPECT_LE(plane.iterations, GroundConfig{}.max_iterations);
  }
}

TEST(Ground, SameFrameSameResult) {
  const Points3f points = PlaneWithOutliers(0.0, 0.01, 0.0, 3500, 1500);
  GroundWorkspace ws;
  const GroundPlane p1 = FitGroundPlane(points, GroundConfig{}, 7, ws);
  const GroundPlane p2 = FitGroundPlane(points, GroundConfig{}, 7, ws);
  EXPECT_EQ(p1.normal, p2.normal);
  EXPECT_EQ(p1.offset_m, p2.offset_m);
  EXPECT_EQ(p1.inliers, p2.inliers);
}

TEST(Ground, SteepPlaneIsNotGround) {
  // A 30 deg ramp: beyond the 10 deg normal limit, so the fit falls back to z = 0.
  Points3f points;
  for (int i = 0; i < 2000; ++i) {
    const float x = -0.5f + 0.0005f * static_cast<float>(i), y = static_cast<float>(i % 40) * 0.1f;
    points.emplace_back(x, y, std::tan(0.5236f) * x);
  }
  GroundWorkspace ws;
  const GroundPlane plane = FitGroundPlane(points, GroundConfig{}, 0, ws);
  EXPECT_FALSE(plane.found);
  EXPECT_EQ(plane.normal, Eigen::Vector3d::UnitZ());
}

TEST(Ground, RemoveGroundKeepsPointsAboveTheBand) {
  GroundPlane plane;  // z = 0
  const Points3f points = {{0, 0, 0.05f}, {1, 0, 0.5f}, {2, 0, -0.5f}, {3, 0, 1.5f}, {4, 0, 0.19f}};
  Points3f above;
  RemoveGround(points, plane, GroundConfig{}, above);
  ASSERT_EQ(above.size(), 2u);
  EXPECT_EQ(above[0].z(), 0.5f);
  EXPECT_EQ(above[1].z(), 1.5f);
}

}  // namespace
}  // namespace jointsim::perception
