// Tracking (perception/tracker.h): ego-motion compensation, IMM estimates through the tracker,
// association through a crossing, track management and heading rules.

#include "perception/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/pose2.h"
#include "core/random.h"
#include "perception/ego_motion.h"
#include "synthetic_scene.h"

namespace jointsim::perception {
namespace {

constexpr double kDt = 0.05;

// A detection as the L-shape stage would report a fully seen box (yaw modulo pi).
BoxFit Detect(core::OrientedBox box) {
  double yaw = core::WrapAngle(box.yaw_rad);
  if (yaw > 0.5 * core::kPi) yaw -= core::kPi;
  if (yaw <= -0.5 * core::kPi) yaw += core::kPi;
  box.yaw_rad = yaw;
  BoxFit fit;
  fit.observed = box;
  fit.box = box;
  fit.num_points = 200;
  fit.seen_corner = box.Corners()[0];
  for (const Eigen::Vector2d& c : box.Corners()) {
    if (c.squaredNorm() < fit.seen_corner.squaredNorm()) fit.seen_corner = c;
  }
  return fit;
}

// A world-frame car seen from the ego pose, with position and yaw noise.
BoxFit See(const core::Pose2& T_world_ego, const Eigen::Vector2d& p_world, double yaw_world,
           const core::CounterRng& rng, uint64_t& k, double noise_m = 0.05) {
  core::OrientedBox box;
  box.centre =
      T_world_ego.inverse() * p_world + noise_m * Eigen::Vector2d(rng.Normal(k), rng.Normal(k + 1));
  box.yaw_rad = yaw_world - T_world_ego.yaw_rad + core::kPi / 180.0 * rng.Normal(k + 2);
  k += 3;
  box.length_m = 4.6;
  box.width_m = 1.9;
  return Detect(box);
}

TEST(Tracker, ParkedCarSeenFromAMovingTurningEgoHasNoSpeed) {
  // The ego drives at 8 m/s, turning at 0.3 rad/s, then accelerating; the parked car's speed
  // over the ground must stay below 0.1 m/s after 2 s.
  for (const double accel : {0.0, 1.5}) {
    const core::CounterRng rng(21, core::RandomPurpose::kPerception, 3);
    uint64_t k = 0;
    Tracker tracker;
    core::Pose2 T_world_ego{0.0, 0.0, 0.0};
    const Eigen::Vector2d car(18.0, 9.0);
    double worst = 0.0, v = 8.0;
    int id = -1;
    for (int step = 0; step <= 120; ++step) {
      const double w = 0.3;
      if (step > 0) {
        const double v_next = v + accel * kDt;
        T_world_ego = T_world_ego * EgoIncrement(0.5 * (v + v_next), w, kDt);
        v = v_next;
      }
      const core::Obstacles out = tracker.Update({See(T_world_ego, car, 0.4, rng, k)}, v, w, kDt);
      if (step * kDt >= 2.0) {
        ASSERT_EQ(out.size(), 1u);
        if (id < 0) id = out[0].id;
        EXPECT_EQ(out[0].id, id);
        worst = std::max(worst, out[0].speed_mps());
        const Eigen::Vector2d truth = T_world_ego.inverse() * car;
        EXPECT_LT((out[0].box.centre - truth).norm(), 0.1);
      }
    }
    std::printf("parked car, ego 8 m/s + %.1f m/s^2 at 0.3 rad/s: worst speed %.3f m/s\n", accel,
                worst);
    EXPECT_LT(worst, 0.1);
  }
}

// The rear face a lidar behind the car sees (1.8 m, every 8 cm, 1 cm noise), as the outline
// of registration.h: the points and the face's normal.
Outline RearOutline(const core::OrientedBox& box, const core::CounterRng& rng, uint64_t& k) {
  Outline outline;
  const Eigen::Vector2d rear = box.centre - 0.5 * box.length_m * box.axis();
  for (double u = -0.9; u <= 0.9; u += 0.08) {
    outline.points.push_back(rear + u * box.normal() + 0.01 * rng.Normal(k++) * box.axis());
    outline.normals.push_back(box.axis());
  }
  return outline;
}

TEST(Tracker, TheOutlinesSpeedFollowsACarPullingAway) {
  // A car 12 m ahead of a standing ego waits 1 s, then pulls away at 2 m/s^2; its box centre
  // comes with 0.15 m of noise (the L-shape's jitter), its rear face's points with 1 cm. With
  // the outlines the tracker measures the speed from the face's shift (0.05 m at 1 m/s a
  // frame) and follows the pull-away; from the boxes alone it lags.
  double error[2] = {0.0, 0.0};
  double parked[2] = {0.0, 0.0};
  for (const bool outlines : {false, true}) {
    const core::CounterRng rng(4, core::RandomPurpose::kPerception, 3);
    uint64_t k = 0;
    Tracker tracker;
    double x = 12.0, v = 0.0;
    int samples = 0;
    for (int step = 0; step <= 80; ++step) {
      const double t = step * kDt;
      if (t > 1.0) {
        x += v * kDt + 0.5 * 2.0 * kDt * kDt;
        v += 2.0 * kDt;
      }
      const core::OrientedBox truth{{x, 0.0}, 0.0, 4.6, 1.9};
      BoxFit detection = See(core::Pose2{}, truth.centre, 0.0, rng, k, 0.15);
      std::vector<Outline> seen;
      if (outlines) seen.push_back(RearOutline(truth, rng, k));
      const core::Obstacles out = tracker.Update({detection}, 0.0, 0.0, kDt, seen);
      if (out.empty()) continue;
      if (t > 0.5 && t <= 1.0) parked[outlines] = std::max(parked[outlines], out[0].speed_mps());
      if (t > 1.0) {
        error[outlines] += std::abs(out[0].speed_mps() - v);
        ++samples;
      }
    }
    error[outlines] /= samples;
  }
  std::printf(
      "pulling away at 2 m/s^2 for 3 s: mean speed error %.3f m/s from boxes, %.3f with "
      "outlines; parked before, worst %.3f / %.3f m/s\n",
      error[0], error[1], parked[0], parked[1]);
  EXPECT_LT(error[1], 0.15);
  EXPECT_LT(error[1], 0.5 * error[0]);
  EXPECT_LT(parked[1], 0.1);
}

TEST(Tracker, OutlinesComeOnePerDetection) {
  Tracker tracker;
  const BoxFit detection = Detect({{10.0, 0.0}, 0.0, 4.6, 1.9});
  const std::vector<Outline> two(2);
  EXPECT_THROW(tracker.Update({detection}, 0.0, 0.0, kDt, two), std::invalid_argument);
  EXPECT_NO_THROW(tracker.Update({detection}, 0.0, 0.0, kDt, std::span(two).first(1)));
}

TEST(Tracker, WithoutEgoMotionTheParkedCarWouldMove) {
  // The control: the same drive, but the tracker is told the ego stands still.
  const core::CounterRng rng(21, core::RandomPurpose::kPerception, 3);
  uint64_t k = 0;
  Tracker tracker;
  core::Pose2 T_world_ego;
  core::Obstacles out;
  for (int step = 0; step <= 60; ++step) {
    if (step > 0) T_world_ego = T_world_ego * EgoIncrement(8.0, 0.3, kDt);
    out = tracker.Update({See(T_world_ego, {18.0, 9.0}, 0.4, rng, k)}, 0.0, 0.0, kDt);
  }
  ASSERT_EQ(out.size(), 1u);
  EXPECT_GT(out[0].speed_mps(), 5.0);
}

TEST(Tracker, CarOnACircleThroughTheTracker) {
  // Default tracker settings; 5 cm noise; static ego. Bounds after 2 s, every step to 6 s.
  const double v = 8.0, w = 0.4, r = v / w;
  double worst_speed = 0.0, worst_rate = 0.0;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const core::CounterRng rng(seed, core::RandomPurpose::kPerception, 4);
    uint64_t k = 0;
    Tracker tracker;
    for (int step = 0; step <= 120; ++step) {
      const double a = w * step * kDt;
      const Eigen::Vector2d p(5.0 + r * std::sin(a), -8.0 + r * (1.0 - std::cos(a)));
      const core::Obstacles out = tracker.Update({See(core::Pose2{}, p, a, rng, k)}, 0.0, 0.0, kDt);
      if (step * kDt < 2.0) continue;
      ASSERT_EQ(out.size(), 1u);
      worst_speed = std::max(worst_speed, std::abs(out[0].speed_mps() - v));
      worst_rate = std::max(worst_rate, std::abs(tracker.tracks()[0].x()(kYawRate) - w));
      EXPECT_LT(std::abs(core::WrapAngle(out[0].box.yaw_rad - a)), 0.05);  // heading, not mod pi
    }
  }
  std::printf(
      "circle via tracker, 5 seeds: worst speed error %.3f m/s, yaw rate error %.4f rad/s\n",
      worst_speed, worst_rate);
  EXPECT_LT(worst_speed, 0.2);
  // The IMM's combined yaw rate carries the CV and CA models' zero with their probability (a few
  // per cent on a steady turn): 0.1 rad/s, where the CTRV-only UKF held 0.05.
  EXPECT_LT(worst_rate, 0.1);
}

// Two cars through (15, 0) at t = 3 s, both at v_mps: A along +x, B at yaw_b. Within hidden_s
// of the crossing their clusters merge, so B's detection (or both, hide_both) is missing. From
// t = 1 s on, while the cars are more than min_gap_m apart (closer, "nearer" means nothing: the
// ids are checked before and after), both are output and their ids never change hands.
struct Crossing {
  double v_mps, yaw_b, hidden_s, min_gap_m;
  bool hide_both;
  uint64_t seed, stream;  ///< of the detections' noise
};
void ExpectCrossingKeepsIds(const Crossing& c) {
  const double t_cross = 3.0;
  const core::CounterRng rng(c.seed, core::RandomPurpose::kPerception, c.stream);
  uint64_t k = 0;
  Tracker tracker;
  int id_a = -1, id_b = -1;
  for (int step = 0; step <= 120; ++step) {
    const double t = step * kDt;
    const Eigen::Vector2d cross(15.0, 0.0);
    const Eigen::Vector2d a = cross + c.v_mps * (t - t_cross) * Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d b =
        cross + c.v_mps * (t - t_cross) * Eigen::Vector2d(std::cos(c.yaw_b), std::sin(c.yaw_b));
    const bool hidden = std::abs(t - t_cross) <= c.hidden_s;
    std::vector<BoxFit> detections;
    if (!(hidden && c.hide_both)) detections.push_back(See(core::Pose2{}, a, 0.0, rng, k));
    if (!hidden) detections.push_back(See(core::Pose2{}, b, c.yaw_b, rng, k));
    const core::Obstacles out = tracker.Update(detections, 0.0, 0.0, kDt);
    if (t < 1.0 || (a - b).norm() < c.min_gap_m) continue;
    EXPECT_EQ(out.size(), 2u) << "t " << t;
    for (const core::Obstacle& o : out) {
      const bool is_a = (o.box.centre - a).norm() < (o.box.centre - b).norm();
      int& id = is_a ? id_a : id_b;
      if (id < 0) id = o.id;
      EXPECT_EQ(o.id, id) << "t " << t << (is_a ? " A" : " B");
    }
  }
  EXPECT_GE(id_a, 0);
  EXPECT_GE(id_b, 0);
  EXPECT_NE(id_a, id_b);
}

TEST(Tracker, TwoCrossingTargetsKeepTheirIds) {
  // B crosses A at 40 deg, 7 m/s; B's detection is missing for 4 frames.
  ExpectCrossingKeepsIds({7.0, 40.0 * core::kPi / 180.0, 0.1, 2.0, false, 5, 6});
}

TEST(Tracker, ConfirmationAfterKHitsAndDeletionAfterMisses) {
  const TrackerConfig config;
  ASSERT_LT(config.coast_output_misses, config.max_misses_confirmed);
  Tracker tracker(config);
  core::OrientedBox box;
  box.centre = {12.0, 3.0};
  for (int hit = 1; hit <= config.confirm_hits; ++hit) {
    const core::Obstacles out = tracker.Update({Detect(box)}, 0.0, 0.0, kDt);
    EXPECT_EQ(out.size(), hit < config.confirm_hits ? 0u : 1u) << "hit " << hit;
    EXPECT_EQ(tracker.tracks()[0].state,
              hit < config.confirm_hits ? TrackState::kTentative : TrackState::kConfirmed);
  }
  const int id = tracker.tracks()[0].id;
  // Coasting: handed on for coast_output_misses misses, kept to max_misses_confirmed.
  for (int miss = 1; miss <= config.max_misses_confirmed; ++miss) {
    const core::Obstacles out = tracker.Update({}, 0.0, 0.0, kDt);
    ASSERT_EQ(tracker.tracks().size(), 1u) << "miss " << miss;
    EXPECT_EQ(tracker.tracks()[0].state, TrackState::kCoasting);
    if (miss <= config.coast_output_misses) {
      ASSERT_EQ(out.size(), 1u) << "coasting, miss " << miss;
      EXPECT_EQ(out[0].id, id);
    } else {
      EXPECT_TRUE(out.empty()) << "coasting, miss " << miss;
    }
  }
  EXPECT_TRUE(tracker.Update({}, 0.0, 0.0, kDt).empty());
  EXPECT_TRUE(tracker.tracks().empty());
  // A tentative track dies at its second miss; the next track gets a new id.
  tracker.Update({Detect(box)}, 0.0, 0.0, kDt);
  tracker.Update({}, 0.0, 0.0, kDt);
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.Update({}, 0.0, 0.0, kDt);
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.Update({Detect(box)}, 0.0, 0.0, kDt);
  EXPECT_EQ(tracker.tracks()[0].id, id + 2);
}

TEST(Tracker, TentativeTrackIsNeverOutput) {
  // Clutter seen for confirm_hits - 1 frames next to a confirmed car: never handed on, then gone.
  const TrackerConfig config;
  Tracker tracker(config);
  core::OrientedBox car, clutter;
  car.centre = {12.0, 3.0};
  clutter.centre = {20.0, -6.0};
  for (int step = 0; step < 5; ++step) tracker.Update({Detect(car)}, 0.0, 0.0, kDt);
  for (int step = 0; step < config.confirm_hits - 1; ++step) {
    const core::Obstacles out = tracker.Update({Detect(car), Detect(clutter)}, 0.0, 0.0, kDt);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_LT((out[0].box.centre - car.centre).norm(), 0.01);
    ASSERT_EQ(tracker.tracks().size(), 2u);
    EXPECT_EQ(tracker.tracks()[1].state, TrackState::kTentative);
  }
  for (int step = 0; step <= config.max_misses_tentative; ++step) {
    EXPECT_EQ(tracker.Update({Detect(car)}, 0.0, 0.0, kDt).size(), 1u);
  }
  EXPECT_EQ(tracker.tracks().size(), 1u);
}

TEST(Tracker, OccludedCarCoastsAndKeepsItsId) {
  // A car at 8 m/s along +x, hidden for 0.75 s (15 frames, 6 m of travel): the track coasts on
  // its prediction and the car is re-associated with the same id when it reappears, its centre
  // within 0.3 m of the truth then. (With a fixed 2.5 m gate this only works if the
  // prediction is good; the chi-square gate widens with the coasting track's covariance.)
  const TrackerConfig config;
  ASSERT_GE(config.max_misses_confirmed, 15);
  const core::CounterRng rng(31, core::RandomPurpose::kPerception, 9);
  uint64_t k = 0;
  Tracker tracker(config);
  int id = -1;
  for (int step = 0; step <= 100; ++step) {
    const double t = step * kDt;
    const Eigen::Vector2d p(5.0 + 8.0 * t, 4.0);
    const bool hidden = step >= 40 && step < 55;
    std::vector<BoxFit> detections;
    if (!hidden) detections.push_back(See(core::Pose2{}, p, 0.0, rng, k));
    const core::Obstacles out = tracker.Update(detections, 0.0, 0.0, kDt);
    if (step == 39) {
      ASSERT_EQ(out.size(), 1u);
      id = out[0].id;
    }
    if (hidden) {
      ASSERT_EQ(tracker.tracks().size(), 1u) << "step " << step;
      EXPECT_EQ(tracker.tracks()[0].state, TrackState::kCoasting);
    }
    if (step >= 55) {
      ASSERT_EQ(out.size(), 1u) << "step " << step;
      EXPECT_EQ(out[0].id, id) << "step " << step;
      EXPECT_LT((out[0].box.centre - p).norm(), 0.3) << "step " << step;
    }
  }
}

TEST(Tracker, PartOfATruckSplitOffByTheClusteringStartsNoTrack) {
  // A 7.4 m truck at 4 m/s, seen whole; from frame 20 its rear also comes as a cluster of its
  // own, 2.9 m behind the centre (beyond birth_exclusion_m, inside the truck's box), and a car
  // waits 1 m behind the truck's rear. The rear part starts no track (the seed-9 CI truck's
  // did: 25 frames of a false positive at 25-42 m); the car does. Without the rule the rear
  // part is a confirmed track of its own.
  for (const bool exclude : {true, false}) {
    TrackerConfig config;
    config.exclude_fragments = exclude;
    ASSERT_LT(config.birth_exclusion_m, 2.9);
    Tracker tracker(config);
    core::Obstacles out;
    for (int step = 0; step < 40; ++step) {
      core::OrientedBox truck;
      truck.centre = {-10.0 - 4.0 * kDt * step, 3.0};
      truck.length_m = 7.4;
      truck.width_m = 2.5;
      std::vector<BoxFit> detections{Detect(truck)};
      if (step >= 20) {
        core::OrientedBox rear;
        rear.centre = truck.centre - Eigen::Vector2d(2.9, 0.6);
        rear.length_m = 2.8;  // the seed-9 truck's rear: 2.83 m x 0.86 m, 43 points
        rear.width_m = 0.9;
        detections.push_back(Detect(rear));
        core::OrientedBox car;
        car.centre = truck.centre - Eigen::Vector2d(3.7 + 1.0 + 2.3, 0.0);
        detections.push_back(Detect(car));
      }
      out = tracker.Update(detections, 0.0, 0.0, kDt);
    }
    int near_rear = 0, cars = 0;
    for (const core::Obstacle& o : out) {
      const double behind = -10.0 - 4.0 * kDt * 39 - o.box.centre.x();
      near_rear += std::abs(behind - 2.9) < 0.5 ? 1 : 0;
      cars += std::abs(behind - 7.0) < 0.5 ? 1 : 0;
    }
    EXPECT_EQ(cars, 1) << "exclude_fragments " << exclude;
    EXPECT_EQ(near_rear, exclude ? 0 : 1) << "exclude_fragments " << exclude;
    EXPECT_EQ(out.size(), exclude ? 2u : 3u) << "exclude_fragments " << exclude;
  }
}

TEST(Tracker, CarSeenAsABoxAcrossItsMotionGetsItsHeadingFromTheMotion) {
  // A car driving away across the line of sight at 4 m/s, 30 m ahead, whose sparse cluster
  // is fitted across its motion (a box turned a quarter, from a 1.2 m piece: too short to
  // reseed the heading by the box). The filter's models move only along the heading, so the
  // track sat with no speed, lost and reclaimed every few frames (the 5-minute drive's car 49
  // at 26-34 m). Its measured motion restarts the heading: within 1 s of the first window
  // the heading is the motion's within 10 deg and the speed within 0.5 m/s.
  for (const bool follow : {true, false}) {
    TrackerConfig config;
    if (!follow) config.motion_reseed_speed_mps = 1e9;
    Tracker tracker(config);
    const core::CounterRng rng(5, core::RandomPurpose::kPerception, 17);
    uint64_t k = 0;
    core::Obstacles out;
    for (int step = 0; step < 60; ++step) {
      const Eigen::Vector2d p(30.0, 4.0 * kDt * step);
      BoxFit fit = See(core::Pose2{}, p, 0.0, rng, k);  // yaw 0: across the motion (+y)
      fit.observed.length_m = 1.2;
      out = tracker.Update({fit}, 0.0, 0.0, kDt);
    }
    ASSERT_EQ(out.size(), 1u);
    const double heading_err = std::abs(core::WrapAngle(out[0].box.yaw_rad - 0.5 * core::kPi));
    if (follow) {
      EXPECT_LT(heading_err, 10.0 * core::kPi / 180.0);
      EXPECT_NEAR(out[0].speed_mps(), 4.0, 0.5);
    } else {
      EXPECT_GT(std::abs(out[0].speed_mps() - 4.0), 2.0);
    }
  }
}

TEST(Tracker, FarCarCrossingSeenByAPieceOfItsSideKeepsItsAxes) {
  // A car 35 m ahead drives across the line of sight (+y) at 8 m/s, seen whole for 2 s, then
  // only by the rear 2.4 m of its near side: a short cluster, whose box the L-shape stage
  // turns end-on (its length along the line of sight, 90 deg off). The track's settled
  // heading takes the piece along its own axes: centre within 0.3 m, heading within 5 deg.
  // (Taking the turned box put the centre 1.5 m off; the 5-minute drive missed 95 frames of
  // crossing cars at 30-48 m that way.)
  const core::CounterRng rng(11, core::RandomPurpose::kPerception, 23);
  uint64_t k = 0;
  Tracker tracker;
  const LShapeConfig lshape;
  core::Obstacles out;
  for (int step = 0; step < 80; ++step) {
    const Eigen::Vector2d p(35.0, 4.0 + 8.0 * kDt * step);
    BoxFit fit = See(core::Pose2{}, p, 0.5 * core::kPi, rng, k, 0.02);
    if (step >= 40) {
      core::OrientedBox piece;  // x 34.05 .. 34.35, y from the rear (p.y - 2.3) on 2.4 m
      piece.centre = {p.x() - 0.8, p.y() - 2.3 + 1.2};
      piece.yaw_rad = 0.5 * core::kPi;
      piece.length_m = 2.4;
      piece.width_m = 0.3;
      fit.observed = piece;
      fit.seen_corner = piece.Corners()[0];
      for (const Eigen::Vector2d& c : piece.Corners()) {
        if (c.squaredNorm() < fit.seen_corner.squaredNorm()) fit.seen_corner = c;
      }
      core::OrientedBox turned = piece;  // the end-on rule's axes
      turned.yaw_rad = 0.0;
      turned.length_m = piece.width_m;
      turned.width_m = piece.length_m;
      fit.box =
          AnchorBoxAtCorner(turned, fit.seen_corner, lshape.min_length_m,
                            std::max(turned.width_m, lshape.min_width_m), Eigen::Vector2d::Zero());
      fit.num_points = 30;
    }
    out = tracker.Update({fit}, 0.0, 0.0, kDt);
    if (step < 45) continue;
    ASSERT_EQ(out.size(), 1u) << "step " << step;
    EXPECT_LT((out[0].box.centre - p).norm(), 0.3) << "step " << step;
    EXPECT_LT(std::abs(core::WrapAngle(out[0].box.yaw_rad - 0.5 * core::kPi)),
              5.0 * core::kPi / 180.0)
        << "step " << step;
  }
}

TEST(Tracker, ChiSquareGateRejectsAnImplausibleJump) {
  // A parked car tracked for 2 s has a tight prediction: a box 1.5 m off (inside gate_m, far
  // outside the chi-square gate) is not associated; the track misses instead of jumping.
  const TrackerConfig config;
  ASSERT_LT(1.5, config.gate_m);
  Tracker tracker(config);
  core::OrientedBox car;
  car.centre = {12.0, 3.0};
  for (int step = 0; step < 40; ++step) tracker.Update({Detect(car)}, 0.0, 0.0, kDt);
  core::OrientedBox off = car;
  off.centre.y() += 1.5;
  tracker.Update({Detect(off)}, 0.0, 0.0, kDt);
  ASSERT_GE(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].misses, 1);
  EXPECT_LT((tracker.tracks()[0].x().head<2>() - car.centre).norm(), 0.05);
}

TEST(Tracker, RightAngleCrossingUnseenForAThirdOfASecondKeepsBothIds) {
  // A drives +x, B drives +y, both at 8 m/s; neither is detected for 7 frames around the
  // crossing.
  ExpectCrossingKeepsIds({8.0, 0.5 * core::kPi, 0.16, 3.0, true, 6, 10});
}

TEST(Tracker, OncomingCarHeadingFollowsItsVelocity) {
  // Driving towards the ego at 10 m/s: the box says yaw 0 (mod pi), the motion says pi.
  const core::CounterRng rng(8, core::RandomPurpose::kPerception, 7);
  uint64_t k = 0;
  Tracker tracker;
  core::Obstacles out;
  for (int step = 0; step <= 30; ++step) {
    const Eigen::Vector2d p(40.0 - 10.0 * step * kDt, 3.5);
    out = tracker.Update({See(core::Pose2{}, p, core::kPi, rng, k)}, 0.0, 0.0, kDt);
  }
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LT(std::abs(core::WrapAngle(out[0].box.yaw_rad - core::kPi)), 0.05);
  EXPECT_NEAR(out[0].velocity_mps.x(), -10.0, 0.3);
  EXPECT_NEAR(out[0].velocity_mps.y(), 0.0, 0.3);
}

// A car seen driving +x for 2 s slows to 0.8 m/s; then its box centre jumps back 0.45 m over
// three frames (a follower seen from the front as it stops, on the 5-minute town01 drive) and
// stays there. The filter's speed dips below zero; a car seen driving one way does not reverse
// at walking pace, so the box keeps pointing +x. Returns the largest heading error (2 pi) of
// the output box after the jump began, rad.
double WorstHeadingThroughABackwardJump(const TrackerConfig& config) {
  const core::CounterRng rng(12, core::RandomPurpose::kPerception, 4);
  uint64_t k = 0;
  Tracker tracker(config);
  double x = -30.0, speed = 3.0, worst = 0.0;
  for (int step = 0; step < 100; ++step) {
    if (step >= 40 && step < 60) speed -= (3.0 - 0.8) / 20.0;
    x += speed * kDt;
    const double bias = step < 65 ? 0.0 : -0.15 * std::min(3, step - 64);
    BoxFit seen = See(core::Pose2{}, {x + bias, -3.5}, 0.0, rng, k, 0.03);
    seen.observed.length_m = 1.9;  // its front: the length does not show whole
    const core::Obstacles out = tracker.Update({seen}, 0.0, 0.0, kDt);
    if (step >= 65 && out.size() == 1)
      worst = std::max(worst, std::abs(core::WrapAngle(out[0].box.yaw_rad)));
  }
  return worst;
}

TEST(Tracker, CarSeenDrivingOneWayDoesNotTurnAroundWhenItsBoxJumpsBack) {
  const TrackerConfig settled;
  EXPECT_LT(WorstHeadingThroughABackwardJump(settled), 0.05);
  // Without the settled heading the same track turns around.
  TrackerConfig unsettled;
  unsettled.settled_flip_speed_mps = unsettled.flip_speed_mps;
  EXPECT_GT(WorstHeadingThroughABackwardJump(unsettled), 3.0);
}

TEST(Tracker, StaticCarKeepsTheBoxHeading) {
  const core::CounterRng rng(9, core::RandomPurpose::kPerception, 8);
  uint64_t k = 0;
  Tracker tracker;
  core::Obstacles out;
  for (int step = 0; step <= 40; ++step) {
    out = tracker.Update({See(core::Pose2{}, {10.0, -6.0}, 1.2, rng, k)}, 0.0, 0.0, kDt);
  }
  ASSERT_EQ(out.size(), 1u);
  double d = std::fmod(std::abs(out[0].box.yaw_rad - 1.2), core::kPi);
  d = std::min(d, core::kPi - d);
  EXPECT_LT(d, 1.0 * core::kPi / 180.0);
  EXPECT_LT(out[0].speed_mps(), 0.1);
}

TEST(Tracker, PartlySeenCarGrowsToItsSizeWithTheSeenCornerFixed) {
  // First only the rear face of a 4.8 m car (completed to the 4.0 m minimum), then the whole car:
  // the track keeps the largest extent, and the centre follows the seen rear corner.
  Tracker tracker;
  core::OrientedBox truth;
  truth.centre = {14.4, 0.0};
  truth.length_m = 4.8;
  truth.width_m = 1.9;
  core::OrientedBox partial = truth;
  partial.length_m = 4.0;
  partial.centre.x() = 12.0 + 2.0;  // rear at x = 12 stays right
  for (int step = 0; step < 5; ++step) tracker.Update({Detect(truth)}, 0.0, 0.0, kDt);
  core::Obstacles out;
  for (int step = 0; step < 10; ++step) out = tracker.Update({Detect(partial)}, 0.0, 0.0, kDt);
  ASSERT_EQ(out.size(), 1u);
  // Ten partial views shrink the length by 1 - 0.98^10 = 18 % of the 0.8 m difference only.
  EXPECT_NEAR(out[0].box.length_m, 4.8, 0.16);
  EXPECT_NEAR(out[0].box.centre.x(), 12.0 + 0.5 * out[0].box.length_m, 0.02);  // rear stays
  EXPECT_NEAR(out[0].box.centre.x(), 14.4, 0.1);
}

// What the L-shape stage reports of `truth` (ego frame) seen from the origin: its visible
// faces sampled every 10 cm with 2 cm noise, fitted.
BoxFit FitVisible(const core::OrientedBox& truth, uint64_t seed) {
  const std::vector<Eigen::Vector2d> xy = test::SampleVisibleEdges(truth, 0.10, 0.02, seed);
  Points3f points;
  for (const Eigen::Vector2d& p : xy) {
    points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.6f);
  }
  std::vector<int32_t> idx(points.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int32_t>(i);
  LShapeWorkspace ws;
  return FitLShape(points, idx.data(), static_cast<int>(idx.size()), LShapeConfig{}, ws);
}

TEST(Tracker, HeadingHoldsWhileTheAspectChanges) {
  // An oncoming car passes the standing ego one lane over at 8 m/s, from 30 m ahead to 30 m
  // behind: it is seen end-on (front), as an L, broadside, as an L again and end-on (rear),
  // each box fitted by the L-shape stage. One track throughout; from 1 s on its heading (with
  // direction) is within 3 deg of the truth and its speed within 0.5 m/s.
  Tracker tracker;
  const double v = 8.0;
  int id = -1;
  double worst_yaw = 0.0, worst_speed = 0.0;
  for (int step = 0; step <= 150; ++step) {
    const double t = step * kDt;
    core::OrientedBox truth;
    truth.centre = {30.0 - v * t, 3.5};
    truth.yaw_rad = core::kPi;
    truth.length_m = 4.6;
    truth.width_m = 1.9;
    const core::Obstacles out =
        tracker.Update({FitVisible(truth, static_cast<uint64_t>(step))}, 0.0, 0.0, kDt);
    if (t < 1.0) continue;
    ASSERT_EQ(out.size(), 1u) << "t " << t;
    if (id < 0) id = out[0].id;
    EXPECT_EQ(out[0].id, id) << "t " << t;
    const double yaw_err = std::abs(core::WrapAngle(out[0].box.yaw_rad - core::kPi));
    const double speed_err = std::abs(out[0].speed_mps() - v);
    EXPECT_LT(yaw_err, 3.0 * core::kPi / 180.0) << "t " << t;
    EXPECT_LT(speed_err, 0.5) << "t " << t;
    worst_yaw = std::max(worst_yaw, yaw_err);
    worst_speed = std::max(worst_speed, speed_err);
  }
  std::printf("passing car, 1-7.5 s: worst heading error %.2f deg, worst speed error %.2f m/s\n",
              worst_yaw * 180.0 / core::kPi, worst_speed);
}

TEST(Tracker, ParkedCarPassedByTheEgoKeepsItsHeading) {
  // The ego drives at 6 m/s past a car parked at the curb (3.5 m to the right, 25 m ahead):
  // rear end-on, L, side, L, front. Heading (period pi) within 2 deg and speed below 0.3 m/s
  // from 1 s on, one track.
  Tracker tracker;
  const double v_ego = 6.0;
  const Eigen::Vector2d car(25.0, -3.5);
  int id = -1;
  for (int step = 0; step <= 140; ++step) {
    const double x_ego = v_ego * step * kDt;
    core::OrientedBox truth;
    truth.centre = car - Eigen::Vector2d(x_ego, 0.0);
    truth.yaw_rad = 0.0;
    truth.length_m = 4.6;
    truth.width_m = 1.9;
    const core::Obstacles out =
        tracker.Update({FitVisible(truth, 1000 + static_cast<uint64_t>(step))}, v_ego, 0.0, kDt);
    if (step * kDt < 1.0) continue;
    ASSERT_EQ(out.size(), 1u) << "step " << step;
    if (id < 0) id = out[0].id;
    EXPECT_EQ(out[0].id, id);
    double e = std::fmod(std::abs(out[0].box.yaw_rad), core::kPi);
    EXPECT_LT(std::min(e, core::kPi - e), 2.0 * core::kPi / 180.0) << "step " << step;
    EXPECT_LT(out[0].speed_mps(), 0.3) << "step " << step;
  }
}

TEST(Tracker, TrackBornFromAQuarterTurnedBoxRecovers) {
  // A parked car whose first three boxes came out a quarter turn off (length across the car),
  // then right: after yaw_reseed_updates right boxes the track has the right heading, keeps
  // its id and confirmation, and reports no speed.
  const TrackerConfig config;
  Tracker tracker(config);
  core::OrientedBox truth;
  truth.centre = {12.0, -5.0};
  truth.yaw_rad = 0.3;
  truth.length_m = 4.6;
  truth.width_m = 1.9;
  core::OrientedBox wrong = truth;
  wrong.yaw_rad = truth.yaw_rad + 0.5 * core::kPi;
  wrong.length_m = truth.width_m;
  wrong.width_m = truth.length_m;
  for (int step = 0; step < 3; ++step) tracker.Update({Detect(wrong)}, 0.0, 0.0, kDt);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const int id = tracker.tracks()[0].id;
  EXPECT_TRUE(tracker.tracks()[0].confirmed());
  core::Obstacles out;
  for (int step = 0; step < config.yaw_reseed_updates; ++step) {
    out = tracker.Update({Detect(truth)}, 0.0, 0.0, kDt);
  }
  for (int step = 0; step < 20; ++step) {
    out = tracker.Update({Detect(truth)}, 0.0, 0.0, kDt);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, id);
    double e = std::fmod(std::abs(out[0].box.yaw_rad - truth.yaw_rad), core::kPi);
    EXPECT_LT(std::min(e, core::kPi - e), 0.5 * core::kPi / 180.0) << "step " << step;
    EXPECT_LT(out[0].speed_mps(), 0.2) << "step " << step;
    EXPECT_NEAR(out[0].box.length_m, truth.length_m, 0.05);
    EXPECT_LT((out[0].box.centre - truth.centre).norm(), 0.05);
  }
}

// A parked car 20 m off (the 5-minute drive's): a van passing in front hides it from its left
// end (seen from the sensor) to its right, then uncovers it from the left. Returns the worst
// centre error (m), speed (m/s) and heading error (deg, period 2 pi) of its track while seen,
// and how many ids it had. `flag_cuts`: the detections carry the silhouette's cut ends.
struct HiddenCarRun {
  double centre_m = 0.0, speed_mps = 0.0, heading_deg = 0.0;
  int ids = 0;
};
HiddenCarRun RunCarHiddenByAPassingVan(bool flag_cuts) {
  core::OrientedBox truth;
  truth.centre = {15.9, -13.2};
  truth.yaw_rad = 0.5 * core::kPi;
  truth.length_m = 4.8;
  truth.width_m = 2.0;
  double lo = 1e9, hi = -1e9;  // the car's azimuth span
  for (const Eigen::Vector2d& c : truth.Corners()) {
    lo = std::min(lo, std::atan2(c.y(), c.x()));
    hi = std::max(hi, std::atan2(c.y(), c.x()));
  }
  Tracker tracker;
  HiddenCarRun run;
  std::vector<int> ids;
  // 20 frames whole, 15 being hidden, 10 unseen, 15 uncovered, 10 whole.
  for (int step = 0; step < 70; ++step) {
    double from = lo - 1.0, to = hi + 1.0;  // the azimuths seen
    bool cut_left = false, cut_right = false;
    if (step >= 20 && step < 35) {
      to = hi - (hi - lo) * (step - 19) / 16.0;
      cut_left = true;
    } else if (step >= 35 && step < 45) {
      to = from;
    } else if (step >= 45 && step < 60) {
      from = hi - (hi - lo) * (step - 44) / 16.0;
      cut_right = true;
    }
    std::vector<BoxFit> detections;
    const std::vector<Eigen::Vector2d> xy =
        test::SampleVisibleEdges(truth, 0.10, 0.02, 500 + static_cast<uint64_t>(step));
    Points3f points;
    for (const Eigen::Vector2d& p : xy) {
      const double a = std::atan2(p.y(), p.x());
      if (a >= from && a <= to) points.emplace_back(p.cast<float>().x(), p.cast<float>().y(), 0.6f);
    }
    if (points.size() >= 10) {
      std::vector<int32_t> idx(points.size());
      for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int32_t>(i);
      LShapeWorkspace ws;
      BoxFit fit = FitLShape(points, idx.data(), static_cast<int>(idx.size()), LShapeConfig{}, ws);
      fit.cut_left = flag_cuts && cut_left;
      fit.cut_right = flag_cuts && cut_right;
      detections.push_back(fit);
    }
    const core::Obstacles out = tracker.Update(detections, 0.0, 0.0, kDt);
    if (step < 10 || detections.empty()) continue;
    for (const core::Obstacle& o : out) {
      if ((o.box.centre - truth.centre).norm() > 3.0) continue;
      if (std::find(ids.begin(), ids.end(), o.id) == ids.end()) ids.push_back(o.id);
      run.centre_m = std::max(run.centre_m, (o.box.centre - truth.centre).norm());
      run.speed_mps = std::max(run.speed_mps, o.speed_mps());
      run.heading_deg =
          std::max(run.heading_deg,
                   std::abs(core::WrapAngle(o.box.yaw_rad - truth.yaw_rad)) * 180 / core::kPi);
    }
  }
  run.ids = static_cast<int>(ids.size());
  return run;
}

TEST(Tracker, ACarHiddenFromOneEndStaysWhereItIs) {
  // With the cut ends its box is completed from the end seen whole: the track stays within
  // 0.25 m, at most 0.3 m/s, its heading within 5 deg, one id. Completed from the corner nearest
  // the sensor as before, the box slides back as the van covers the car (the drive read 4.5 m/s
  // backwards and turned round), and the reappearing front end, a short box across the car,
  // turns it a quarter.
  const HiddenCarRun cut = RunCarHiddenByAPassingVan(true);
  const HiddenCarRun plain = RunCarHiddenByAPassingVan(false);
  std::printf(
      "hidden car, with cut ends: centre %.2f m, speed %.2f m/s, heading %.1f deg, %d ids\n",
      cut.centre_m, cut.speed_mps, cut.heading_deg, cut.ids);
  std::printf(
      "              without:      centre %.2f m, speed %.2f m/s, heading %.1f deg, %d ids\n",
      plain.centre_m, plain.speed_mps, plain.heading_deg, plain.ids);
  EXPECT_LT(cut.centre_m, 0.25);
  EXPECT_LT(cut.speed_mps, 0.3);
  EXPECT_LT(cut.heading_deg, 5.0);
  EXPECT_EQ(cut.ids, 1);
  EXPECT_GT(plain.centre_m, 1.0);
}

}  // namespace
}  // namespace jointsim::perception

namespace jointsim::perception {
namespace {

TEST(Tracker, PredictMovingIsWhereTheNextUpdateMovesTheTrack) {
  // A car driving +x at 10 m/s, 15 m ahead of an ego driving at 8 m/s and turning at 0.2 rad/s:
  // once confirmed, PredictMoving gives the box and velocity the next Update predicts (before
  // that update's measurement), without changing the tracker.
  Tracker tracker;
  core::Pose2 T_world_ego;
  const double v_ego = 8.0, w_ego = 0.2;
  for (int f = 0; f < 40; ++f) {
    if (f > 0) T_world_ego = T_world_ego * EgoIncrement(v_ego, w_ego, kDt);
    core::OrientedBox box;
    box.centre = T_world_ego.inverse() * Eigen::Vector2d(15.0 + 10.0 * kDt * f, 0.0);
    box.yaw_rad = -T_world_ego.yaw_rad;
    box.length_m = 4.6;
    box.width_m = 1.9;
    tracker.Update({Detect(box)}, v_ego, w_ego, kDt);
  }
  const std::vector<TrackMotion> moving = tracker.PredictMoving(v_ego, w_ego, kDt, 1.0);
  ASSERT_EQ(moving.size(), 1u);
  const Track before = tracker.tracks().front();
  // The car's true place next frame, in the next ego frame.
  const core::Pose2 T_world_next = T_world_ego * EgoIncrement(v_ego, w_ego, kDt);
  const Eigen::Vector2d truth =
      T_world_next.inverse() * Eigen::Vector2d(15.0 + 10.0 * kDt * 40, 0.0);
  EXPECT_NEAR((moving[0].box.centre - truth).norm(), 0.0, 0.05);  // the filter's own error
  const Eigen::Vector2d v_true =
      10.0 * Eigen::Vector2d(std::cos(-T_world_next.yaw_rad), std::sin(-T_world_next.yaw_rad));
  EXPECT_NEAR((moving[0].velocity_mps - v_true).norm(), 0.0, 0.2);
  EXPECT_EQ(tracker.tracks().front().x(), before.x());  // nothing changed
}

}  // namespace
}  // namespace jointsim::perception
