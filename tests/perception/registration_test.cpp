// A tracked car's speed from its outline (perception/registration.h): the outline's band and
// normals, point-to-line registration, and what a direction without a normal leaves to the
// prediction.

#include "perception/registration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/random.h"

namespace jointsim::perception {
namespace {

// Points every `step_m` along the segment a -> b, with `noise_m` across it.
void Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step_m, double noise_m,
             const core::CounterRng& rng, uint64_t& k, std::vector<Eigen::Vector2d>& out) {
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
  const int n = static_cast<int>(d.norm() / step_m);
  for (int i = 0; i <= n; ++i)
    out.push_back(a + d * (static_cast<double>(i) / n) + noise_m * rng.Normal(k++) * normal);
}

// The outline of points already in the band: ExtractOutline on a flat cloud at 0.5 m.
Outline OutlineOf(const std::vector<Eigen::Vector2d>& xy, const RegistrationConfig& config) {
  std::vector<Eigen::Vector3f> points;
  std::vector<int32_t> indices;
  for (const Eigen::Vector2d& p : xy) {
    indices.push_back(static_cast<int32_t>(points.size()));
    points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.5f);
  }
  RegistrationWorkspace ws;
  Outline outline;
  ExtractOutline(points, indices.data(), static_cast<int>(indices.size()), GroundPlane{}, config,
                 ws, outline);
  return outline;
}

// A car's rear (1.8 m) and left side (4.5 m) as a lidar behind and to the right of it sees them.
std::vector<Eigen::Vector2d> CarL(const Eigen::Vector2d& shift, uint64_t seed) {
  const core::CounterRng rng(seed, core::RandomPurpose::kPerception, 3);
  uint64_t k = 0;
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d corner = Eigen::Vector2d(10.0, 3.0) + shift;
  Segment(corner, corner + Eigen::Vector2d(0.0, 1.8), 0.08, 0.01, rng, k, out);
  Segment(corner, corner + Eigen::Vector2d(4.5, 0.0), 0.08, 0.01, rng, k, out);
  return out;
}

TEST(Registration, RecoversTheShiftOfACarsLShape) {
  // Two frames of the same L, 1 cm noise, the car 0.35 m further along x and 0.08 m along y;
  // the prediction says 0.30 m along x.
  const RegistrationConfig config;
  const Eigen::Vector2d shift(0.35, 0.08);
  const Outline before = OutlineOf(CarL({0.0, 0.0}, 1), config);
  const Outline after = OutlineOf(CarL(shift, 2), config);
  ASSERT_GT(before.points.size(), 60u);
  RegistrationWorkspace ws;
  const Registration r = RegisterOutlines(before.points, after, {0.30, 0.0}, config, ws);
  ASSERT_TRUE(r.ok);
  std::printf("L-shape: translation (%.4f, %.4f), pairs %d, information x %.2f y %.2f\n",
              r.translation.x(), r.translation.y(), r.pairs, r.Information({1.0, 0.0}),
              r.Information({0.0, 1.0}));
  EXPECT_NEAR(r.translation.x(), shift.x(), 0.005);
  EXPECT_NEAR(r.translation.y(), shift.y(), 0.005);
  // The rear measures x, the side y; the side is the longer.
  EXPECT_GT(r.Information({1.0, 0.0}), 0.2);
  EXPECT_GT(r.Information({0.0, 1.0}), r.Information({1.0, 0.0}));
}

TEST(Registration, AStraightSideLeavesItsLengthToThePrediction) {
  // Only the side shows: a straight line says nothing of the motion along it, so x stays at
  // the predicted 0.10 m (the car moved 0.30 m), and the information along x is nil.
  const RegistrationConfig config;
  const core::CounterRng rng(5, core::RandomPurpose::kPerception, 3);
  uint64_t k = 0;
  std::vector<Eigen::Vector2d> a, b;
  Segment({10.0, 3.0}, {14.5, 3.0}, 0.08, 0.005, rng, k, a);
  Segment({10.3, 3.05}, {14.8, 3.05}, 0.08, 0.005, rng, k, b);
  RegistrationWorkspace ws;
  const Registration r =
      RegisterOutlines(OutlineOf(a, config).points, OutlineOf(b, config), {0.10, 0.0}, config, ws);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.translation.x(), 0.10, 0.01);
  EXPECT_NEAR(r.translation.y(), 0.05, 0.005);
  EXPECT_LT(r.Information({1.0, 0.0}), 0.01);
  EXPECT_GT(r.Information({0.0, 1.0}), 0.99);
}

TEST(Registration, FewerPairsThanTheMinimumMeasureNothing) {
  RegistrationConfig config;
  const Outline before = OutlineOf(CarL({0.0, 0.0}, 1), config);
  const Outline after = OutlineOf(CarL({0.0, 0.0}, 2), config);
  config.min_pairs = static_cast<int>(before.points.size()) + 1;
  RegistrationWorkspace ws;
  const Registration r = RegisterOutlines(before.points, after, {0.2, 0.1}, config, ws);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.translation, Eigen::Vector2d(0.2, 0.1));
  // A part seen in one frame only (here: all of it, 1 m off on both axes) pairs with nothing.
  config.min_pairs = 10;
  const Outline far = OutlineOf(CarL({1.0, 1.0}, 3), config);
  EXPECT_FALSE(RegisterOutlines(before.points, far, {0.0, 0.0}, config, ws).ok);
}

TEST(Registration, TheOutlineIsTheBandOfVerticalPanelsWithTheirNormals) {
  // A box car 4.5 x 1.8 m seen from behind-right: its rear and left side as vertical walls
  // from 0.2 to 1.4 m, and its roof at 1.5 m. The outline keeps the walls' points between 0.3
  // and 0.9 m above the (tilted) ground, each with its wall's normal; not the roof.
  const RegistrationConfig config;
  GroundPlane ground;  // ground 0.1 m up: heights are from it, not from z = 0
  ground.offset_m = -0.1;
  std::vector<Eigen::Vector3f> points;
  for (double z = 0.2; z <= 1.41; z += 0.1) {
    for (double y = 3.0; y <= 4.81; y += 0.1) points.emplace_back(10.0f, y, z);   // rear, x = 10
    for (double x = 10.1; x <= 14.51; x += 0.1) points.emplace_back(x, 3.0f, z);  // side, y = 3
  }
  for (double x = 10.2; x <= 14.3; x += 0.2) {
    for (double y = 3.2; y <= 4.6; y += 0.2) points.emplace_back(x, y, 1.5f);
  }
  std::vector<int32_t> indices(points.size());
  for (size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<int32_t>(i);
  RegistrationWorkspace ws;
  Outline outline;
  ExtractOutline(points, indices.data(), static_cast<int>(indices.size()), ground, config, ws,
                 outline);
  ASSERT_GT(outline.points.size(), 100u);
  ASSERT_EQ(outline.points.size(), outline.normals.size());
  int rear = 0, side = 0;
  for (size_t i = 0; i < outline.points.size(); ++i) {
    const Eigen::Vector2d& p = outline.points[i];
    const Eigen::Vector2d& n = outline.normals[i];
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
    // Points further from the corner than the normals' radius see one wall only.
    if (std::abs(p.x() - 10.0) < 1e-4 && p.y() > 3.0 + config.normal_radius_m) {
      ++rear;
      EXPECT_GT(std::abs(n.x()), 0.99) << "rear point " << p.transpose();
    } else if (std::abs(p.y() - 3.0) < 1e-4 && p.x() > 10.0 + config.normal_radius_m) {
      ++side;
      EXPECT_GT(std::abs(n.y()), 0.99) << "side point " << p.transpose();
    }
  }
  EXPECT_GT(rear, 7 * 14);
  EXPECT_GT(side, 7 * 40);
  // Heights 0.4..1.0 m in ego z (0.3..0.9 above the ground at 0.1): 7 rows of each wall, so
  // no roof point (7 rows x 19 rear + 7 x 45 side = 448 at most).
  EXPECT_LE(outline.points.size(), 448u);
}

}  // namespace
}  // namespace jointsim::perception
