// Eq. 13: the quadratic B-spline path and its arc-length resampling.

#include "planning/bspline.h"

#include <gtest/gtest.h>

#include "core/polyline.h"
#include "tests/planning/planner_scene.h"

namespace jointsim::planning {
namespace {

constexpr double kStep = 0.5;
constexpr double kEval = 0.1;         // PlannerConfig::spline_eval_step_m
constexpr double kSpacingTol = 0.01;  // 0.5 m +- 1 cm

void ExpectEvenSpacing(const std::vector<Eigen::Vector2d>& path, const std::vector<double>& s) {
  ASSERT_GE(path.size(), 3u);
  ASSERT_EQ(path.size(), s.size());
  for (size_t i = 0; i + 2 < path.size(); ++i) {
    EXPECT_NEAR((path[i + 1] - path[i]).norm(), kStep, kSpacingTol) << "at point " << i;
    EXPECT_NEAR(s[i + 1] - s[i], kStep, 1e-9);
  }
  // The last point is the spline's end, at most one step after its predecessor.
  EXPECT_LE((path.back() - path[path.size() - 2]).norm(), kStep + kSpacingTol);
  EXPECT_GT((path.back() - path[path.size() - 2]).norm(), 1e-3);
}

// Arc-like waypoints every 2 m on a left circle of radius r from the origin along +x.
std::vector<Eigen::Vector2d> ArcWaypoints(double radius_m, int count) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * i / radius_m;
    points.emplace_back(radius_m * std::sin(a), radius_m * (1.0 - std::cos(a)));
  }
  return points;
}

TEST(BSpline, StraightWaypointsGiveEvenStraightPath) {
  const auto control = scene::StraightRoute({0.0, 0.0}, 40.0);
  std::vector<double> s;
  const auto path = SmoothPath(control, kStep, kEval, &s);
  ExpectEvenSpacing(path, s);
  EXPECT_EQ(path.size(), 81u);  // 0, 0.5, ..., 40
  for (const auto& p : path) EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR((path.front() - control.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.back() - control.back()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.back(), 40.0, 1e-6);
}

TEST(BSpline, GentleCurvePassesNearWaypointsAndThroughEnds) {
  const auto control = ArcWaypoints(30.0, 20);  // 38 m of a 30 m radius arc
  std::vector<double> s;
  const auto path = SmoothPath(control, kStep, kEval, &s);
  ExpectEvenSpacing(path, s);
  const core::Polyline polyline(path);
  for (const auto& c : control) EXPECT_LT(polyline.Project(c).distance_m, 0.10);
  EXPECT_NEAR((path.front() - control.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.back() - control.back()).norm(), 0.0, 1e-9);
}

TEST(BSpline, TightTurnKeepsSpacing) {
  const auto control = scene::TurnRoute(10.0, 10.0, 0.5 * core::kPi);  // 90 degrees, r = 10 m
  std::vector<double> s;
  const auto path = SmoothPath(control, kStep, kEval, &s);
  ExpectEvenSpacing(path, s);
  const core::Polyline polyline(path);
  for (const auto& c : control) EXPECT_LT(polyline.Project(c).distance_m, 0.10);
}

TEST(BSpline, UnevenFirstSpanFromTheEgoOrigin) {
  // The ego origin, then route waypoints starting 0.7 m ahead and slightly to the left.
  std::vector<Eigen::Vector2d> control = {{0.0, 0.0}};
  for (int i = 0; i < 15; ++i) control.emplace_back(0.7 + 2.0 * i, 0.4);
  std::vector<double> s;
  const auto path = SmoothPath(control, kStep, kEval, &s);
  ExpectEvenSpacing(path, s);
  EXPECT_NEAR((path.back() - control.back()).norm(), 0.0, 1e-9);
}

TEST(BSpline, ClampedEndsAndMidpointsOfUniformSpline) {
  const std::vector<Eigen::Vector2d> control = {{0, 0}, {2, 0}, {4, 2}, {6, 2}};
  const QuadraticBSpline spline(control);
  EXPECT_EQ(spline.degree(), 2);
  EXPECT_NEAR((spline.Evaluate(0.0) - control.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((spline.Evaluate(spline.parameter_end()) - control.back()).norm(), 0.0, 1e-12);
  // At an interior knot a quadratic B-spline sits on the midpoint of the middle leg.
  const auto knots = spline.DistinctKnots();
  ASSERT_EQ(knots.size(), 3u);
  const Eigen::Vector2d mid = spline.Evaluate(knots[1]);
  EXPECT_NEAR((mid - Eigen::Vector2d(3.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(BSpline, DegenerateInputs) {
  const std::vector<Eigen::Vector2d> two = {{0, 0}, {3, 4}};  // a straight 5 m segment
  std::vector<double> s;
  const auto line = SmoothPath(two, kStep, kEval, &s);
  ASSERT_EQ(line.size(), 11u);
  EXPECT_NEAR((line[5] - Eigen::Vector2d(1.5, 2.0)).norm(), 0.0, 1e-9);
  const std::vector<Eigen::Vector2d> one = {{1, 2}};
  const auto point = SmoothPath(one, kStep, kEval, &s);
  ASSERT_EQ(point.size(), 1u);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_TRUE(SmoothPath({}, kStep, kEval, &s).empty());
}

}  // namespace
}  // namespace jointsim::planning
