// De-skew (perception/deskew.h): points moved by the ego's odometry over their age, against the
// closed form of the arc; the points of a moving track moved by its motion; age 0 untouched.

#include "perception/deskew.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace jointsim::perception {
namespace {

constexpr double kTolM = 1e-5;  // float coordinates near 20 m

TEST(Deskew, StraightDrivingMovesEveryPointBackByTheTravelSinceItWasFired) {
  const core::PointCloud in = {{10.0f, 2.0f, 0.5f, 0.7f, 0.05f},
                               {-8.0f, -3.0f, 1.0f, 0.2f, 0.02f},
                               {5.0f, 0.0f, 0.0f, 0.1f, 0.0f}};
  core::PointCloud out;
  DeskewCloud(in, 15.0, 0.0, out);
  ASSERT_EQ(out.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR(out[i].x_m, in[i].x_m - 15.0 * in[i].age_s, kTolM);  // x - v a
    EXPECT_EQ(out[i].y_m, in[i].y_m);
    EXPECT_EQ(out[i].z_m, in[i].z_m);
    EXPECT_EQ(out[i].intensity, in[i].intensity);
    EXPECT_EQ(out[i].age_s, in[i].age_s);
  }
  EXPECT_EQ(std::memcmp(&out[2], &in[2], sizeof(core::CloudPoint)), 0);  // age 0: the same bytes
}

TEST(Deskew, TurningUsesTheConstantTurnRateArc) {
  // The ego drove an arc of radius R = v / w through theta = w a since the point was fired:
  // p_end = R(-theta) (p - (R sin theta, R (1 - cos theta))).
  const double v = 12.0, w = 0.6, a = 0.04;
  const core::PointCloud in = {{20.0f, -4.0f, 0.3f, 0.5f, static_cast<float>(a)}};
  core::PointCloud out;
  DeskewCloud(in, v, w, out);
  const double theta = w * a, radius = v / w;
  const double dx = in[0].x_m - radius * std::sin(theta);
  const double dy = in[0].y_m - radius * (1.0 - std::cos(theta));
  EXPECT_NEAR(out[0].x_m, std::cos(theta) * dx + std::sin(theta) * dy, kTolM);
  EXPECT_NEAR(out[0].y_m, -std::sin(theta) * dx + std::cos(theta) * dy, kTolM);
}

TEST(Deskew, PointsOfAMovingTrackFollowItsMotionOverTheirAge) {
  // A car at (20, 0) now, heading +x at 10 m/s: 50 ms ago it was 0.5 m further back.
  TrackMotion car;
  car.box.centre = {20.0, 0.0};
  car.box.length_m = 4.5;
  car.box.width_m = 1.8;
  car.velocity_mps = {10.0, 0.0};
  core::PointCloud cloud = {
      {17.4f, 0.5f, 0.8f, 0.5f, 0.05f},   // its rear then (rear at 17.25): moves 0.5 m
      {21.0f, -0.8f, 0.8f, 0.5f, 0.02f},  // its side 20 ms ago: moves 0.2 m
      {17.4f, 0.5f, 0.8f, 0.5f, 0.0f},    // fired at the stamp: stays
      {30.0f, 5.0f, 0.8f, 0.5f, 0.05f},   // a wall far from it: stays
      {20.0f, 1.6f, 0.8f, 0.5f, 0.05f}};  // 0.7 m beside its side (beyond the 0.3 m margin)
  const core::PointCloud before = cloud;
  DeskewTrackedObjects({car}, ObjectDeskewConfig{}, cloud);
  EXPECT_NEAR(cloud[0].x_m, 17.9, kTolM);
  EXPECT_NEAR(cloud[1].x_m, 21.2, kTolM);
  EXPECT_EQ(cloud[0].y_m, before[0].y_m);
  for (size_t i = 2; i < cloud.size(); ++i) {
    EXPECT_EQ(std::memcmp(&cloud[i], &before[i], sizeof(core::CloudPoint)), 0) << i;
  }
}

TEST(Deskew, ATurningTrackTurnsItsPointsAboutItsCentre) {
  // Yaw rate 1 rad/s over 40 ms: 0.04 rad about the centre it had then, which moved by v a.
  TrackMotion car;
  car.box.centre = {15.0, 5.0};
  car.velocity_mps = {0.0, 8.0};  // heading +y
  car.box.yaw_rad = core::kPi / 2.0;
  car.yaw_rate_radps = 1.0;
  const double a = 0.04, turn = 1.0 * a;
  const Eigen::Vector2d then_centre(15.0, 5.0 - 8.0 * a);
  const Eigen::Vector2d p(15.5, then_centre.y() + 2.0);  // its front-left then
  core::PointCloud cloud = {
      {static_cast<float>(p.x()), static_cast<float>(p.y()), 1.0f, 0.5f, static_cast<float>(a)}};
  DeskewTrackedObjects({car}, ObjectDeskewConfig{}, cloud);
  const Eigen::Vector2d r = p - then_centre;
  const Eigen::Vector2d expected =
      car.box.centre + Eigen::Vector2d(std::cos(turn) * r.x() - std::sin(turn) * r.y(),
                                       std::sin(turn) * r.x() + std::cos(turn) * r.y());
  EXPECT_NEAR(cloud[0].x_m, expected.x(), kTolM);
  EXPECT_NEAR(cloud[0].y_m, expected.y(), kTolM);
}

TEST(Deskew, APointTwoTracksClaimIsTheOneItLiesDeepestIn) {
  // A car pulling away at 0.5 m/s (born first) beside a car passing at 12 m/s, 0.2 m between
  // their sides: each car's side lies within the other's 0.3 m margin. A point on the passing
  // car's side is the passing car's (moved 0.6 m), not the slow car's (2.5 cm); a point just
  // inside the slow car's side is the slow car's.
  TrackMotion slow, fast;
  slow.box = {{10.0, 0.0}, 0.0, 4.5, 1.8};
  slow.velocity_mps = {0.5, 0.0};
  fast.box = {{10.0, 2.0}, 0.0, 4.5, 1.8};
  fast.velocity_mps = {12.0, 0.0};
  // 50 ms ago: the passing car's right side (y = 1.1: on its box, 0.2 m beyond the slow car's)
  // and the slow car's left side (y = 0.8: 0.1 m inside its box, 0.3 m beyond the passing car's).
  core::PointCloud cloud = {{9.4f, 1.1f, 0.8f, 0.5f, 0.05f}, {10.0f, 0.8f, 0.8f, 0.5f, 0.05f}};
  DeskewTrackedObjects({slow, fast}, ObjectDeskewConfig{}, cloud);
  EXPECT_NEAR(cloud[0].x_m, 9.4 + 12.0 * 0.05, kTolM);
  EXPECT_NEAR(cloud[1].x_m, 10.0 + 0.5 * 0.05, kTolM);
}

// Twenty moving tracks (more than the 16 bits of the pre-test's grid: the last five share one),
// some overlapping, with points around them and elsewhere at ages over a revolution: each
// point is moved by the track whose box, grown by the margin and within its bounding circle,
// holds it deepest at its age (the first in birth order of equals), exactly as the definition
// computed point by point and track by track says; every other point keeps its bytes.
TEST(Deskew, ManyTracksMoveExactlyThePointsTheDefinitionGivesThem) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<TrackMotion> tracks(20);
  for (size_t k = 0; k < tracks.size(); ++k) {
    TrackMotion& t = tracks[k];
    // Every fourth track beside the one before it (their grown boxes overlap).
    t.box.centre = k % 4 == 3
                       ? tracks[k - 1].box.centre + Eigen::Vector2d(1.0, 1.5)
                       : Eigen::Vector2d(-60.0 + 120.0 * unit(rng), -60.0 + 120.0 * unit(rng));
    t.box.yaw_rad = 2.0 * core::kPi * unit(rng);
    t.box.length_m = 4.0 + 3.0 * unit(rng);
    t.box.width_m = 1.7 + 0.8 * unit(rng);
    t.velocity_mps = (2.0 + 14.0 * unit(rng)) * t.box.axis();
    t.yaw_rate_radps = -0.8 + 1.6 * unit(rng);
  }
  core::PointCloud cloud;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d at =
        i % 2 == 0 ? tracks[static_cast<size_t>(i / 2) % tracks.size()].box.centre +
                         Eigen::Vector2d(-4.0 + 8.0 * unit(rng), -3.0 + 6.0 * unit(rng))
                   : Eigen::Vector2d(-70.0 + 140.0 * unit(rng), -70.0 + 140.0 * unit(rng));
    cloud.push_back({static_cast<float>(at.x()), static_cast<float>(at.y()), 0.5f, 0.3f,
                     static_cast<float>(0.05 * unit(rng))});
  }
  const ObjectDeskewConfig config;
  core::PointCloud expected = cloud;
  size_t moved = 0, contested = 0;
  for (core::CloudPoint& p : expected) {
    if (p.age_s <= 0.0f) continue;
    double best_excess = config.margin_m;
    int claims = 0;
    Eigen::Vector2d best;
    for (const TrackMotion& t : tracks) {
      const double age = p.age_s;
      const Eigen::Vector2d then =
          Eigen::Vector2d(p.x_m, p.y_m) - (t.box.centre - t.velocity_mps * age);
      const double reach = 0.5 * std::hypot(t.box.length_m, t.box.width_m) + config.margin_m;
      if (then.squaredNorm() > reach * reach) continue;
      const double turn = t.yaw_rate_radps * age;
      const Eigen::Vector2d d(std::cos(turn) * then.x() - std::sin(turn) * then.y(),
                              std::sin(turn) * then.x() + std::cos(turn) * then.y());
      const double excess = std::max(std::abs(d.dot(t.box.axis())) - 0.5 * t.box.length_m,
                                     std::abs(d.dot(t.box.normal())) - 0.5 * t.box.width_m);
      if (excess > config.margin_m) continue;
      ++claims;
      if (claims > 1 && excess >= best_excess) continue;
      best_excess = excess;
      best = t.box.centre + d;
    }
    if (claims == 0) continue;
    p.x_m = static_cast<float>(best.x());
    p.y_m = static_cast<float>(best.y());
    ++moved;
    if (claims > 1) ++contested;
  }
  ASSERT_GT(moved, 2000u);
  ASSERT_GT(contested, 50u);  // the overlapping pairs
  DeskewTrackedObjects(tracks, config, cloud);
  for (size_t i = 0; i < cloud.size(); ++i)
    ASSERT_EQ(std::memcmp(&cloud[i], &expected[i], sizeof(core::CloudPoint)), 0) << i;
}

}  // namespace
}  // namespace jointsim::perception
