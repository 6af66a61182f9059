// The ends of a vehicle's silhouette hidden by something nearer (perception/silhouette.h): the
// azimuth index against atan2, the cut rules on small scenes, and a box completed from the end
// seen whole.

#include "perception/silhouette.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::perception {
namespace {

constexpr double kDeg = core::kPi / 180.0;

TEST(AzimuthIndex, VisitsThePointsOfAnAzimuthWindowAndNoOthers) {
  // Random points around a sensor off the origin; windows across +x (the bins' start), across
  // pi, and in each quadrant. Every point more than a bin (0.1 deg at most) inside the window
  // is visited, and none more than a bin outside it.
  const core::CounterRng rng(5, core::RandomPurpose::kPerception, 1);
  const Eigen::Vector2d sensor(0.9, -0.2);
  std::vector<Eigen::Vector3f> points;
  for (uint64_t k = 0; k < 20000; ++k) {
    const double a = 2.0 * core::kPi * rng.Uniform(3 * k), r = 1.0 + 59.0 * rng.Uniform(3 * k + 1);
    points.emplace_back(static_cast<float>(sensor.x() + r * std::cos(a)),
                        static_cast<float>(sensor.y() + r * std::sin(a)),
                        static_cast<float>(rng.Uniform(3 * k + 2)));
  }
  AzimuthIndex index;
  index.Build(points, sensor);
  const double bin = 0.1 * kDeg;
  for (const auto& [from, to] : std::vector<std::pair<double, double>>{{-2 * kDeg, 3 * kDeg},
                                                                       {178 * kDeg, -177 * kDeg},
                                                                       {30 * kDeg, 31 * kDeg},
                                                                       {100 * kDeg, 112 * kDeg},
                                                                       {-150 * kDeg, -149.5 * kDeg},
                                                                       {-60 * kDeg, -44 * kDeg}}) {
    const double width = core::WrapAngle(to - from - core::kPi) + core::kPi;
    std::vector<char> visited(points.size(), 0);
    index.AnyIn(from, to, [&](int32_t i) {
      visited[static_cast<size_t>(i)] = 1;
      return false;
    });
    int inside = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      const double a = core::WrapAngle(
          std::atan2(points[i].y() - sensor.y(), points[i].x() - sensor.x()) - from);
      const double into = a < -0.5 * core::kPi ? a + 2 * core::kPi : a;  // from `from`, ccw
      if (into > bin && into < width - bin) {
        EXPECT_TRUE(visited[i]) << "window " << from / kDeg << " point at " << into / kDeg;
        ++inside;
      }
      if (into < -bin || into > width + bin) {
        EXPECT_FALSE(visited[i]) << "window " << from / kDeg << " point at " << into / kDeg;
      }
    }
    EXPECT_GT(inside, 10);
  }
  // A visit that returns true stops the walk.
  int calls = 0;
  EXPECT_TRUE(index.AnyIn(-core::kPi, core::kPi - 0.001, [&](int32_t) { return ++calls == 3; }));
  EXPECT_EQ(calls, 3);
}

// A scene: a car's near side at 20 m (points every 5 cm, 0.3-1.4 m high, cluster 0), and
// occluder points (cluster 1) in a vertical patch at `range` m, `height` m tall, whose azimuths
// start `gap_deg` beyond the car's left (anticlockwise) end.
struct Scene {
  std::vector<Eigen::Vector3f> points;
  std::vector<int32_t> labels;
  BoxFit fit;
};

Scene CarAndOccluder(double range, double height, double gap_deg, int occluder_label = 1) {
  Scene s;
  // The car: its side from (20, -4) to (20, -0.2), seen from the origin (sensor at 1.9 m).
  for (double y = -4.0; y <= -0.2 + 1e-9; y += 0.05) {
    for (double z = 0.3; z <= 1.4 + 1e-9; z += 0.275) {
      s.points.emplace_back(20.0f, static_cast<float>(y), static_cast<float>(z));
      s.labels.push_back(0);
    }
  }
  s.fit.observed.centre = {20.05, -2.1};
  s.fit.observed.yaw_rad = 0.5 * core::kPi;
  s.fit.observed.length_m = 3.8;
  s.fit.observed.width_m = 0.1;
  s.fit.box = s.fit.observed;
  s.fit.cluster = 0;
  const double left_end = std::atan2(-0.2, 20.0);
  for (double a = left_end + gap_deg * kDeg; a < left_end + (gap_deg + 3.0) * kDeg;
       a += 0.2 * kDeg) {
    for (double z = 0.2; z <= height + 1e-9; z += 0.1) {
      s.points.emplace_back(static_cast<float>(range * std::cos(a)),
                            static_cast<float>(range * std::sin(a)), static_cast<float>(z));
      s.labels.push_back(occluder_label);
    }
  }
  return s;
}

SilhouetteCuts Cuts(const Scene& s, const SilhouetteConfig& config = {}) {
  AzimuthIndex index;
  index.Build(s.points, Eigen::Vector2d::Zero());
  return FindCuts(s.fit, s.points, s.labels, index, Eigen::Vector2d::Zero(), 1.9, config);
}

TEST(Silhouette, AVanJustBeyondAnEndCutsIt) {
  const SilhouetteCuts cuts = Cuts(CarAndOccluder(12.0, 2.0, 0.4));
  EXPECT_TRUE(cuts.left);
  EXPECT_FALSE(cuts.right);
}

TEST(Silhouette, WhatDoesNotHideTheBodyCutsNothing) {
  // A kerb-high wall at 7 m: the ray to the car's body 1 m up at 20 m passes 1.6 m over it.
  EXPECT_FALSE(Cuts(CarAndOccluder(7.0, 0.4, 0.4)).left);
  // ... and a tall one hides it (the ray is 1.6 m up there).
  EXPECT_TRUE(Cuts(CarAndOccluder(7.0, 1.8, 0.4)).left);
  // Further than the car, or within nearer_m of it.
  EXPECT_FALSE(Cuts(CarAndOccluder(25.0, 2.0, 0.4)).left);
  EXPECT_FALSE(Cuts(CarAndOccluder(19.7, 2.0, 0.4)).left);
  // Beyond the window (1 deg), or the car's own points.
  EXPECT_FALSE(Cuts(CarAndOccluder(12.0, 2.0, 1.5)).left);
  EXPECT_FALSE(Cuts(CarAndOccluder(12.0, 2.0, 0.4, /*occluder_label=*/0)).left);
  // A detection seen over another vehicle is left alone (its box is the classifier's).
  Scene over = CarAndOccluder(12.0, 2.0, 0.4);
  over.fit.occluded = true;
  EXPECT_FALSE(Cuts(over).left);
}

TEST(Silhouette, ABoxIsCompletedFromTheEndSeenWhole) {
  // A car 4.8 m long, 6 m to the left, whose rear end (x = 12: its left end seen from the
  // origin) shows 2.5 m of its side before a van hides the rest (the right end is cut); the box
  // completed from the seen corner nearest the sensor (the hidden end's) extends the wrong way,
  // and is moved to start at the rear.
  const core::OrientedBox truth{{14.4, 6.0}, 0.0, 4.8, 1.9};
  const core::OrientedBox seen{{12.0 + 1.25, 6.0 - 0.95 + 0.05}, 0.0, 2.5, 0.1};  // its near side
  core::OrientedBox wrong = truth;
  wrong.centre.x() = 14.5 - 2.4;  // grown from the near end at x = 14.5 backwards
  // Seen from the origin the rear end (x = 12) is the anticlockwise one: the right end is cut.
  const core::OrientedBox box = CompleteFromWholeEnd(wrong, seen, /*left_cut=*/false, {0, 0});
  EXPECT_NEAR(box.centre.x(), 14.4, 1e-9);
  EXPECT_NEAR(box.centre.y(), wrong.centre.y(), 1e-9);
  EXPECT_DOUBLE_EQ(box.length_m, truth.length_m);
  // ExtremeCorner: the corners furthest each way.
  EXPECT_NEAR(ExtremeCorner(seen, {0, 0}, /*left=*/true).x(), 12.0, 1e-9);
  EXPECT_NEAR(ExtremeCorner(seen, {0, 0}, /*left=*/false).x(), 14.5, 1e-9);
}

TEST(Silhouette, TheHiddenPartLiesAcrossTheLineOfSight) {
  // A parked car 20 m off, its length along y (the 5-minute drive's): seen as an L of its side
  // (x = 14.9) and a 4.0 m part of it, its front hidden behind a van (the left end cut). The box
  // completed from the nearest corner slid back 0.8 m; moved along the length it starts at the
  // seen rear end again.
  const core::OrientedBox truth{{15.9, -13.2}, 0.5 * core::kPi, 4.8, 2.0};
  const core::OrientedBox seen{{15.9, -15.6 + 2.0}, 0.5 * core::kPi, 4.0, 2.0};
  core::OrientedBox slid = truth;
  slid.centre.y() -= 0.8;
  const core::OrientedBox box = CompleteFromWholeEnd(slid, seen, /*left_cut=*/true, {0, 0});
  EXPECT_NEAR(box.centre.x(), truth.centre.x(), 1e-9);
  EXPECT_NEAR(box.centre.y(), truth.centre.y(), 1e-9);
  // A far car whose length runs along the line of sight, the left half of its width hidden
  // behind a car ahead in its lane: it falls short by more along its length (sparse returns),
  // but that is along the line of sight, which no occluder hides; moved across, not along.
  const core::OrientedBox far{{46.6, 3.5}, core::kPi, 4.8, 1.9};
  const core::OrientedBox part{{44.25, 3.5 - 0.95 + 0.3}, core::kPi, 2.1, 0.6};  // its right side
  core::OrientedBox from_corner = far;
  from_corner.centre.y() -= 0.5;
  const core::OrientedBox moved =
      CompleteFromWholeEnd(from_corner, part, /*left_cut=*/true, {0, 0});
  EXPECT_NEAR(moved.centre.x(), from_corner.centre.x(), 1e-9);
  EXPECT_NEAR(moved.centre.y(), far.centre.y(), 1e-6);
  // Nothing is hidden when the seen part is as large as the box.
  EXPECT_EQ(CompleteFromWholeEnd(truth, truth, true, {0, 0}).centre, truth.centre);
}

}  // namespace
}  // namespace jointsim::perception
