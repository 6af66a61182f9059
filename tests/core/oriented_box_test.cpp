#include "core/oriented_box.h"

#include <gtest/gtest.h>

#include "core/pose2.h"

namespace jointsim::core {
namespace {

TEST(OrientedBox, CornersCounterClockwiseFromRearRight) {
  const OrientedBox box{{1.0, 2.0}, kPi / 2, 4.0, 2.0};  // facing +y
  const auto c = box.Corners();
  EXPECT_NEAR((c[OrientedBox::kRearRight] - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c[OrientedBox::kFrontRight] - Eigen::Vector2d(2.0, 4.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c[OrientedBox::kFrontLeft] - Eigen::Vector2d(0.0, 4.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c[OrientedBox::kRearLeft] - Eigen::Vector2d(0.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(OrientedBox, ContainsAlongItsOwnAxes) {
  const OrientedBox box{{1.0, 2.0}, kPi / 2, 4.0, 2.0};  // x 0..2, y 0..4
  EXPECT_TRUE(box.Contains({1.0, 2.0}));
  EXPECT_TRUE(box.Contains({1.9, 3.9}));
  EXPECT_TRUE(box.Contains({2.0 - 1e-9, 0.0 + 1e-9}));  // at the outline
  EXPECT_FALSE(box.Contains({2.1, 2.0}));               // beyond the width, within the length
  EXPECT_FALSE(box.Contains({1.0, 4.1}));               // beyond the length
  EXPECT_FALSE(box.Contains({3.0, 2.0}));  // where it would reach if its axes were x and y
}

TEST(BoxesOverlap, SeparatedTouchingAndRotated) {
  const OrientedBox a{{0.0, 0.0}, 0.0, 4.0, 2.0};
  EXPECT_TRUE(BoxesOverlap(a, {{3.9, 0.0}, 0.0, 4.0, 2.0}));
  EXPECT_TRUE(BoxesOverlap(a, {{4.0, 0.0}, 0.0, 4.0, 2.0}));  // touching
  EXPECT_FALSE(BoxesOverlap(a, {{4.01, 0.0}, 0.0, 4.0, 2.0}));
  // A box rotated 45 degrees whose corner points at a's side: its corner reaches 1.414 m.
  EXPECT_TRUE(BoxesOverlap(a, {{0.0, 2.4}, kPi / 4, 2.0, 2.0}));
  EXPECT_FALSE(BoxesOverlap(a, {{0.0, 2.45}, kPi / 4, 2.0, 2.0}));
  // Only the rotated box's axes separate these two (a's axes alone would not).
  EXPECT_FALSE(BoxesOverlap(a, {{2.6, 1.6}, -kPi / 4, 2.0, 0.4}));
  EXPECT_TRUE(BoxesOverlap(a, {{2.0, 1.0}, -kPi / 4, 2.0, 0.4}));  // on the corner
}

}  // namespace
}  // namespace jointsim::core

namespace jointsim::core {
namespace {

TEST(BoxDistance, GapsAndOverlap) {
  const OrientedBox a{{0.0, 0.0}, 0.0, 4.0, 2.0};
  EXPECT_DOUBLE_EQ(BoxDistance(a, {{7.0, 0.0}, 0.0, 4.0, 2.0}), 3.0);  // bumper to bumper
  EXPECT_DOUBLE_EQ(BoxDistance(a, {{0.0, 3.5}, 0.0, 4.0, 2.0}), 1.5);  // side by side
  EXPECT_NEAR(BoxDistance(a, {{5.0, 4.0}, 0.0, 2.0, 2.0}), std::hypot(2.0, 2.0), 1e-12);  // corners
  EXPECT_DOUBLE_EQ(BoxDistance(a, {{1.0, 0.5}, 0.3, 4.0, 2.0}), 0.0);  // overlapping
}

}  // namespace
}  // namespace jointsim::core
