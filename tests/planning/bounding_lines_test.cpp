// Eqs. 14-15: the velocity-extended bound and its four bounding lines; the segment test.

#include "planning/bounding_lines.h"

#include <gtest/gtest.h>

#include "tests/planning/planner_scene.h"

namespace jointsim::planning {
namespace {

constexpr double kTol = 1e-9;

void ExpectPoint(const Eigen::Vector2d& p, double x, double y) {
  EXPECT_NEAR(p.x(), x, kTol);
  EXPECT_NEAR(p.y(), y, kTol);
}

TEST(ExtendedBound, MovingBoxExtendsFrontCornersAlongMotion) {
  // 4 m x 2 m at (10, 0) facing +x at 5 m/s, t_est 1 s: the front edge moves from x = 12 to 17.
  const auto car = scene::Car(7, 10.0, 0.0, 0.0, {5.0, 0.0}, 4.0, 2.0);
  const ExtendedBound b = MakeExtendedBound(car, 1.0);
  ExpectPoint(b.extension, 5.0, 0.0);
  ExpectPoint(b.corners[0], 8.0, 1.0);    // c1 rear-left, unchanged
  ExpectPoint(b.corners[1], 8.0, -1.0);   // c2 rear-right, unchanged
  ExpectPoint(b.corners[2], 17.0, 1.0);   // c3 front-left + E
  ExpectPoint(b.corners[3], 17.0, -1.0);  // c4 front-right + E
  // Eq. 15: L1 = c1->c2, L2 = c1->c3, L3 = c2->c4, L4 = c3->c4.
  ExpectPoint(b.lines[0].a, 8.0, 1.0);
  ExpectPoint(b.lines[0].b, 8.0, -1.0);
  ExpectPoint(b.lines[1].b, 17.0, 1.0);
  ExpectPoint(b.lines[2].b, 17.0, -1.0);
  ExpectPoint(b.lines[3].a, 17.0, 1.0);
  ExpectPoint(b.lines[3].b, 17.0, -1.0);
  ExpectPoint(b.aabb.min, 8.0, -1.0);
  ExpectPoint(b.aabb.max, 17.0, 1.0);
}

TEST(ExtendedBound, TEstScalesTheExtension) {
  const auto car = scene::Car(1, 0.0, 0.0, 0.0, {4.0, 0.0}, 4.0, 2.0);
  const ExtendedBound b = MakeExtendedBound(car, 0.5);
  ExpectPoint(b.corners[3], 4.0, -1.0);  // front at x = 2, plus 4 m/s * 0.5 s
}

TEST(ExtendedBound, StaticBoxIsUnchanged) {
  const auto car = scene::Car(2, 3.0, -4.0, 0.3);
  const ExtendedBound b = MakeExtendedBound(car, 1.0);
  const auto box = car.box.Corners();
  ExpectPoint(b.extension, 0.0, 0.0);
  ExpectPoint(b.corners[0], box[core::OrientedBox::kRearLeft].x(),
              box[core::OrientedBox::kRearLeft].y());
  ExpectPoint(b.corners[1], box[core::OrientedBox::kRearRight].x(),
              box[core::OrientedBox::kRearRight].y());
  ExpectPoint(b.corners[2], box[core::OrientedBox::kFrontLeft].x(),
              box[core::OrientedBox::kFrontLeft].y());
  ExpectPoint(b.corners[3], box[core::OrientedBox::kFrontRight].x(),
              box[core::OrientedBox::kFrontRight].y());
}

TEST(ExtendedBound, ReversingBoxExtendsItsRear) {
  // Facing +x but moving -x at 3 m/s: the rear corners (x = 8) lead and move to x = 5.
  const auto car = scene::Car(3, 10.0, 0.0, 0.0, {-3.0, 0.0}, 4.0, 2.0);
  const ExtendedBound b = MakeExtendedBound(car, 1.0);
  ExpectPoint(b.corners[0], 12.0, -1.0);  // trailing edge: the front, unchanged
  ExpectPoint(b.corners[1], 12.0, 1.0);
  ExpectPoint(b.corners[2], 5.0, -1.0);
  ExpectPoint(b.corners[3], 5.0, 1.0);
  ExpectPoint(b.aabb.min, 5.0, -1.0);
  ExpectPoint(b.aabb.max, 12.0, 1.0);
}

TEST(ExtendedBound, CrossingBoxExtendsAcrossTheEgoAxis) {
  // Facing +y (toward the ego's left) at 4 m/s: the front edge at y = -6 + 2 moves to y = 0.
  const auto car = scene::Car(4, 20.0, -6.0, 0.5 * core::kPi, {0.0, 4.0}, 4.0, 2.0);
  const ExtendedBound b = MakeExtendedBound(car, 1.0);
  ExpectPoint(b.corners[2], 19.0, 0.0);  // front-left (left of +y is -x)
  ExpectPoint(b.corners[3], 21.0, 0.0);
  ExpectPoint(b.corners[0], 19.0, -8.0);
  ExpectPoint(b.corners[1], 21.0, -8.0);
}

TEST(BoundingLines, SegmentIntersection) {
  const Segment path{{0, 0}, {2, 0}};
  EXPECT_NEAR(*IntersectSegments(path, {{0.5, -1}, {0.5, 1}}), 0.25, 1e-12);
  EXPECT_NEAR(*IntersectSegments(path, {{2, 0}, {2, 3}}), 1.0, 1e-12);  // touching counts
  EXPECT_FALSE(IntersectSegments(path, {{2.1, -1}, {2.1, 1}}));
  EXPECT_FALSE(IntersectSegments(path, {{0, 1}, {2, 1}}));  // parallel
}

TEST(BoundingLines, OffsetOfAnArcIsAConcentricArc) {
  // Points on a circle of radius 20 about (0, 20), counter-clockwise: the left offset by 1 m
  // lies on radius 19, the right one on radius 21.
  std::vector<Eigen::Vector2d> arc;
  for (int i = 0; i <= 40; ++i) {
    const double a = 0.025 * i;
    arc.emplace_back(20.0 * std::sin(a), 20.0 - 20.0 * std::cos(a));
  }
  const Eigen::Vector2d centre(0.0, 20.0);
  const auto left = OffsetPolyline(arc, 1.0);
  const auto right = OffsetPolyline(arc, -1.0);
  for (size_t i = 1; i + 1 < arc.size(); ++i) {
    EXPECT_NEAR((left[i] - centre).norm(), 19.0, 1e-9);
    EXPECT_NEAR((right[i] - centre).norm(), 21.0, 1e-9);
  }
  // The ends use the one-sided chord: within the chord's half-angle.
  EXPECT_NEAR((left.front() - centre).norm(), 19.0, 1e-3);
}

}  // namespace
}  // namespace jointsim::planning
