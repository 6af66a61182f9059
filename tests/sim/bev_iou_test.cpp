#include "sim/metrics/bev_iou.h"

#include <gtest/gtest.h>

#include "core/pose2.h"

namespace jointsim::sim {
namespace {

constexpr double kTol = 1e-9;

TEST(BevIoU, HandComputedCases) {
  const core::OrientedBox a{{0.0, 0.0}, 0.3, 4.0, 2.0};
  EXPECT_NEAR(BevIoU(a, a), 1.0, kTol);  // identical
  // Shifted half a length along its axis: overlap 2 x 2 = 4 of 8 + 8 - 4 -> 1/3.
  core::OrientedBox shifted = a;
  shifted.centre += 2.0 * a.axis();
  EXPECT_NEAR(BevIoU(a, shifted), 1.0 / 3.0, kTol);
  // Rotated 90 degrees about the same centre: a 2 x 2 square in common -> 4 / 12.
  core::OrientedBox rotated = a;
  rotated.yaw_rad += core::kPi / 2;
  EXPECT_NEAR(BevIoU(a, rotated), 1.0 / 3.0, kTol);
  // Disjoint.
  core::OrientedBox far = a;
  far.centre += Eigen::Vector2d(10.0, 10.0);
  EXPECT_NEAR(BevIoU(a, far), 0.0, kTol);
  // One inside the other: 2 x 1 inside 4 x 2 -> 2 / 8.
  const core::OrientedBox inner{{0.0, 0.0}, 0.3, 2.0, 1.0};
  EXPECT_NEAR(BevIoU(a, inner), 0.25, kTol);
  EXPECT_NEAR(BevIoU(inner, a), 0.25, kTol);
  // A square rotated 45 degrees on an equal square: the octagon of area 8 (sqrt 2 - 1) for side 2.
  const core::OrientedBox sq{{0.0, 0.0}, 0.0, 2.0, 2.0};
  const core::OrientedBox diamond{{0.0, 0.0}, core::kPi / 4, 2.0, 2.0};
  const double octagon = 8.0 * (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(BoxIntersectionArea(sq, diamond), octagon, kTol);
  EXPECT_NEAR(BevIoU(sq, diamond), octagon / (8.0 - octagon), kTol);
}

}  // namespace
}  // namespace jointsim::sim
