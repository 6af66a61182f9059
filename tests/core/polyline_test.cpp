#include "core/polyline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/pose2.h"

namespace jointsim::core {
namespace {

Polyline LShape() { return Polyline({{0, 0}, {10, 0}, {10, 10}}); }

TEST(Polyline, ArcLengthAndPoints) {
  const Polyline line = LShape();
  EXPECT_DOUBLE_EQ(line.length(), 20.0);
  EXPECT_NEAR((line.PointAt(5.0) - Eigen::Vector2d(5, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((line.PointAt(15.0) - Eigen::Vector2d(10, 5)).norm(), 0.0, 1e-12);
  // Outside the ends: along the end segments.
  EXPECT_NEAR((line.PointAt(-1.0) - Eigen::Vector2d(-1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((line.PointAt(21.0) - Eigen::Vector2d(10, 11)).norm(), 0.0, 1e-12);
}

TEST(Polyline, HeadingBlendsAcrossTheCorner) {
  const Polyline line = LShape();
  EXPECT_NEAR(line.HeadingAt(5.0), 0.0, 1e-12);
  EXPECT_NEAR(line.HeadingAt(15.0), kPi / 2, 1e-12);
  EXPECT_NEAR(line.HeadingAt(10.0), kPi / 4, 1e-9);  // halfway through the blend
  EXPECT_NEAR(line.HeadingAt(9.5), kPi / 8, 1e-9);   // a quarter of the way
}

TEST(Polyline, ProjectGivesArcLengthAndSignedOffset) {
  const Polyline line = LShape();
  const auto left = line.Project({4.0, 1.5});
  EXPECT_NEAR(left.s_m, 4.0, 1e-12);
  EXPECT_NEAR(left.lateral_m, 1.5, 1e-12);
  const auto right = line.Project({11.0, 6.0});
  EXPECT_NEAR(right.s_m, 16.0, 1e-12);
  EXPECT_NEAR(right.lateral_m, -1.0, 1e-12);
}

TEST(Polyline, RejectsDegenerateInput) {
  EXPECT_THROW(Polyline({{1, 1}, {1, 1.0005}}), std::invalid_argument);
}

}  // namespace
}  // namespace jointsim::core
