// Tests for sim/sensing: the lidar and perception in the loop see the vehicle ahead, no label
// reaches perception, the cloud does not depend on the thread count, and the helpers.

#include "sim/sensing/sensing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/ego/ground_truth.h"
#include "sim/lidar/cloud_io.h"

namespace jointsim::sim {
namespace {

constexpr double kDt = 0.05;
constexpr double kLaneY = -1.75;  // the eastbound lane of the straight preset

Scenario StraightLidarScenario() {
  Scenario sc;
  sc.name = "sensing_test";
  sc.seed = 5;
  sc.town.preset = "straight";
  sc.perception.source = PerceptionSource::kLidar;
  return sc;
}

/// The straight town without its poles, trees and buildings: only ground, road and sidewalk.
Town OpenGroundTown(const Scenario& sc) {
  Town town = BuildTown(sc.town);
  std::erase_if(town.meshes, [](const TriangleMesh& m) {
    return m.semantic != SemanticClass::kGround && m.semantic != SemanticClass::kRoad &&
           m.semantic != SemanticClass::kSidewalk;
  });
  return town;
}

/// The ego and one sedan ahead on the straight's eastbound lane, both driving east.
struct TwoCars {
  std::vector<Actor> actors;
  std::vector<VehicleState> vehicles;

  TwoCars() {
    const VehicleModel* sedan = FindVehicleModel("sedan");
    actors = {{0, ActorRole::kEgo, sedan}, {1, ActorRole::kNpc, sedan}};
    vehicles.resize(2);
  }
  /// Ego at x_ego with speed v_ego, lead at x_lead (dy_lead to the left) with speed v_lead.
  void Place(double x_ego, double v_ego, double x_lead, double v_lead, double dy_lead = 0.0) {
    vehicles[0] = {{x_ego, kLaneY, 0.0}, {v_ego, 0.0}, v_ego};
    vehicles[1] = {{x_lead, kLaneY + dy_lead, 0.0}, {v_lead, 0.0}, v_lead};
  }
};

/// How well the track of the lead matched the truth in one tick.
struct LeadTrackError {
  size_t obstacles = 0;
  bool confirmed = false;
  int matched_actor = -1;         ///< NearestGroundTruthVehicle of the track
  double centre_m = INFINITY;     ///< box centre distance
  double rear_face_m = INFINITY;  ///< distance between the centres of the rear faces
  double width_error_m = INFINITY;
  double speed_error_mps = INFINITY;
};

/// 30 ticks of the ego at 5 m/s behind a sedan at 4 m/s, 15 m ahead and dy_lead to the side.
std::vector<LeadTrackError> FollowSedan(double dy_lead) {
  const Scenario sc = StraightLidarScenario();
  const Town town = BuildTown(sc.town);
  LidarSensing sensing(sc, town, 2);
  TwoCars cars;
  const double v_ego = 5.0, v_lead = 4.0;
  std::vector<LeadTrackError> errors;
  for (int64_t tick = 0; tick < 30; ++tick) {
    const double t = static_cast<double>(tick) * kDt;
    cars.Place(100.0 + v_ego * t, v_ego, 115.0 + v_lead * t, v_lead, dy_lead);
    sensing.UpdateScene(cars.vehicles, cars.actors);
    const LidarScanStats& stats = sensing.Scan(cars.vehicles[0].T_world_vehicle, tick);
    EXPECT_GT(stats.points, 10000) << "tick " << tick;
    EXPECT_EQ(sensing.cloud_tick(), tick);
    const core::Obstacles& obstacles =
        sensing.Perceive(v_ego, 0.0, kDt, cars.vehicles[0].T_world_vehicle).delayed_obstacles;
    LeadTrackError e;
    e.obstacles = obstacles.size();
    if (!obstacles.empty()) {
      const core::OrientedBox truth =
          BoxInEgoFrame(cars.vehicles[0].T_world_vehicle, cars.vehicles[1], *cars.actors[1].model);
      const core::Obstacle& o = obstacles.front();
      const auto rear = [](const core::OrientedBox& b) -> Eigen::Vector2d {
        return b.centre - 0.5 * b.length_m * b.axis();
      };
      e.confirmed = o.confirmed;
      e.matched_actor = NearestGroundTruthVehicle(o.box.centre, cars.vehicles, 0);
      e.centre_m = (o.box.centre - truth.centre).norm();
      e.rear_face_m = (rear(o.box) - rear(truth)).norm();
      e.width_error_m = std::abs(o.box.width_m - truth.width_m);
      e.speed_error_mps = (o.velocity_mps - Eigen::Vector2d(v_lead, 0.0)).norm();
    }
    errors.push_back(e);
  }
  return errors;
}

TEST(LidarSensing, SeesTheVehicleAheadAsAConfirmedObstacle) {
  // In the ego's lane, seen from straight behind: only the rear face has returns, so the box is
  // completed to LShapeConfig::min_length_m (4.0 m) while the sedan is 4.69 m long. Its centre
  // is then ~0.35 m short of the true centre by construction (measured 0.5-0.75 m with the
  // tracker's lag), so the test holds the face the planner meets to 0.5 m and the centre to
  // 0.8 m, from 0.5 s on (the face is up to 0.6 m off while the heading settles).
  const std::vector<LeadTrackError> errors = FollowSedan(0.0);
  for (size_t tick = 5; tick < errors.size(); ++tick) {  // confirmed after confirm_hits frames
    SCOPED_TRACE("tick " + std::to_string(tick));
    const LeadTrackError& e = errors[tick];
    ASSERT_EQ(e.obstacles, 1u);
    EXPECT_TRUE(e.confirmed);
    EXPECT_EQ(e.matched_actor, 1);
    if (tick < 10) continue;  // the heading settles as the filter learns the motion
    EXPECT_LT(e.rear_face_m, 0.5);
    EXPECT_LT(e.centre_m, 0.8);
    EXPECT_LT(e.width_error_m, 0.5);
    if (tick >= 20) {
      EXPECT_LT(e.speed_error_mps, 1.0);
    }
  }
}

TEST(LidarSensing, SeesTheVehicleAheadInTheNextLaneWithinHalfAMetre) {
  // One lane to the left, its side is in view too and the L-shape measures the whole box.
  const std::vector<LeadTrackError> errors = FollowSedan(3.5);
  for (size_t tick = 5; tick < errors.size(); ++tick) {
    SCOPED_TRACE("tick " + std::to_string(tick));
    const LeadTrackError& e = errors[tick];
    ASSERT_EQ(e.obstacles, 1u);
    EXPECT_TRUE(e.confirmed);
    EXPECT_EQ(e.matched_actor, 1);
    EXPECT_LT(e.centre_m, 0.5);
    EXPECT_LT(e.width_error_m, 0.5);
  }
}

TEST(LidarSensing, EveryVehicleModelIsDetectedWithItsHeading) {
  // Each of the five vehicle meshes alone on open ground (the straight town without its poles,
  // trees and buildings) at 7-18 m from the ego, ahead, behind and to both sides, at headings
  // all round, scanned by the HDL-64E: the front end (stages 1-5) keeps exactly one box near it
  // (within 3 m), whose centre is within the evaluation's 2 m gate and whose heading (period
  // pi) is within 3 deg, 0.5 deg on average over a model's views. (A truck seen end-on is
  // completed to a car's length, so its centre may be 1.3 m short.)
  // The car jumps from view to view, which the tracker reads as speed: object-level de-skew
  // (a tracker feedback into the cloud) is off so that the front end sees each view as it is.
  Scenario sc = StraightLidarScenario();
  sc.perception.pipeline.deskew_tracks.enabled = false;
  // The views put the car off the road too (beside the ego, at any heading): the map filter,
  // which would drop those, is not what is tested here.
  sc.perception.pipeline.map_filter.enabled = false;
  const Town town = OpenGroundTown(sc);
  LidarSensing sensing(sc, town, 2);
  std::vector<Actor> actors = {{0, ActorRole::kEgo, FindVehicleModel("sedan")},
                               {1, ActorRole::kNpc, nullptr}};
  std::vector<VehicleState> vehicles(2);
  vehicles[0] = {{100.0, kLaneY, 0.0}, {0.0, 0.0}, 0.0};
  int64_t tick = 0;
  for (const VehicleModel& model : VehicleModels()) {
    actors[1].model = &model;
    int views = 0;
    double worst_yaw_deg = 0.0, worst_centre_m = 0.0, sum_yaw_deg = 0.0;
    for (const double range : {7.0, 12.0, 18.0}) {
      for (const double bearing : {0.0, 0.5, 1.57, 2.6, 3.14, -0.5, -1.57, -2.6}) {
        for (int deg = 0; deg < 180; deg += 30) {
          const Eigen::Vector2d p = vehicles[0].T_world_vehicle.translation() +
                                    range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
          vehicles[1] = {{p.x(), p.y(), deg * core::kPi / 180.0}, {0.0, 0.0}, 0.0};
          sensing.UpdateScene(vehicles, actors);
          sensing.Scan(vehicles[0].T_world_vehicle, tick++);
          const auto perceived = sensing.Perceive(0.0, 0.0, kDt, vehicles[0].T_world_vehicle);
          const core::OrientedBox truth =
              BoxInEgoFrame(vehicles[0].T_world_vehicle, vehicles[1], model);
          const std::string where = model.name + " range " + std::to_string(range) + " bearing " +
                                    std::to_string(bearing) + " heading " + std::to_string(deg);
          int near = 0;
          for (const perception::BoxFit& d : perceived.frame.detections) {
            if ((d.box.centre - truth.centre).norm() > 3.0) continue;
            ++near;
            double e = std::fmod(std::abs(d.box.yaw_rad - truth.yaw_rad), core::kPi);
            e = std::min(e, core::kPi - e) * 180.0 / core::kPi;
            const double centre = (d.box.centre - truth.centre).norm();
            EXPECT_LT(e, 3.0) << where;
            EXPECT_LT(centre, 2.0) << where;
            sum_yaw_deg += e;
            worst_yaw_deg = std::max(worst_yaw_deg, e);
            worst_centre_m = std::max(worst_centre_m, centre);
          }
          EXPECT_EQ(near, 1) << where;
          ++views;
        }
      }
    }
    std::printf(
        "%-9s %d views: heading error mean %.2f deg, worst %.2f deg; worst centre error %.2f m\n",
        model.name.c_str(), views, sum_yaw_deg / views, worst_yaw_deg, worst_centre_m);
    EXPECT_LT(sum_yaw_deg / views, 0.5) << model.name;
  }
}

TEST(LidarSensing, SeesACarQueuedBehindAnotherOverItsRoof) {
  // The ego stopped in a queue: a sedan 6.7 m behind it and an SUV 13.5 m behind (town01 has
  // this at red lights). Over the sedan's roof only the SUV's upper part shows, floating above
  // 1 m: it is kept because the sedan hides its lower part, its box across the line of sight
  // centred on what shows, along it from 0.5 m before what shows (classifier.h, OccludedBox).
  const Scenario sc = StraightLidarScenario();
  const Town town = OpenGroundTown(sc);
  LidarSensing sensing(sc, town, 2);
  const std::vector<Actor> actors = {{0, ActorRole::kEgo, FindVehicleModel("sedan")},
                                     {1, ActorRole::kNpc, FindVehicleModel("sedan")},
                                     {2, ActorRole::kNpc, FindVehicleModel("suv")}};
  std::vector<VehicleState> vehicles(3);
  vehicles[0] = {{100.0, kLaneY, 0.0}, {0.0, 0.0}, 0.0};
  vehicles[1] = {{100.0 - 6.7, kLaneY, 0.0}, {0.0, 0.0}, 0.0};
  vehicles[2] = {{100.0 - 13.5, kLaneY, 0.0}, {0.0, 0.0}, 0.0};
  sensing.UpdateScene(vehicles, actors);
  sensing.Scan(vehicles[0].T_world_vehicle, 0);
  const auto perceived = sensing.Perceive(0.0, 0.0, kDt, vehicles[0].T_world_vehicle);
  for (size_t i = 1; i < 3; ++i) {
    const core::OrientedBox truth =
        BoxInEgoFrame(vehicles[0].T_world_vehicle, vehicles[i], *actors[i].model);
    int near = 0;
    for (const perception::BoxFit& d : perceived.frame.detections) {
      if ((d.box.centre - truth.centre).norm() > 3.0) continue;
      ++near;
      EXPECT_EQ(d.occluded, i == 2) << "vehicle " << i;
      EXPECT_LT((d.box.centre - truth.centre).norm(), 1.0) << "vehicle " << i;
      double e = std::fmod(std::abs(d.box.yaw_rad - truth.yaw_rad), core::kPi);
      EXPECT_LT(std::min(e, core::kPi - e), 2.0 * core::kPi / 180.0) << "vehicle " << i;
      if (i == 2) {
        EXPECT_GT(d.z_min_m, 1.0);
      }
    }
    EXPECT_EQ(near, 1) << "vehicle " << i;
  }
}

TEST(LidarSensing, NoLabelReachesPerception) {
  std::vector<LidarPoint> cloud(3);
  for (size_t i = 0; i < cloud.size(); ++i) {
    LidarPoint& p = cloud[i];
    p.x = 100.0f + static_cast<float>(i);  // lidar frame: not what perception gets
    p.y = 200.0f;
    p.z = 300.0f;
    p.x_ego = 1.5f + static_cast<float>(i);
    p.y_ego = -2.25f;
    p.z_ego = 0.75f;
    p.intensity = 0.5f;
    p.azimuth_rad = 1.0f;
    p.actor_id = 7;
    p.ring = 12;
    p.semantic = SemanticClass::kVehicle;
    p.t_s = 0.01f * static_cast<float>(i);  // fired 0, 10 and 20 ms into a 50 ms revolution
  }
  core::PointCloud out(10);  // stale contents are overwritten, size follows the cloud
  ToPerceptionCloud(cloud, 0.05, out);
  ASSERT_EQ(out.size(), 3u);
  // CloudPoint has room for nothing but the ego-frame position, the intensity and the age.
  static_assert(sizeof(core::CloudPoint) == 5 * sizeof(float));
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].x_m, 1.5f + static_cast<float>(i));
    EXPECT_EQ(out[i].y_m, -2.25f);
    EXPECT_EQ(out[i].z_m, 0.75f);
    EXPECT_EQ(out[i].intensity, 0.5f);
    EXPECT_EQ(out[i].age_s, 0.05f - 0.01f * static_cast<float>(i));  // to the revolution's end
  }
}

TEST(LidarSensing, CloudBytesIdenticalForOneAndTwoThreads) {
  Scenario sc = StraightLidarScenario();
  sc.lidar.range_stddev_m = 0.05;  // noise and drop-off on, so the generator is exercised
  sc.lidar.dropout_rate = 0.1;
  sc.lidar.intensity_dropoff.enabled = true;
  const Town town = BuildTown(sc.town);
  LidarSensing one(sc, town, 1), two(sc, town, 2);
  TwoCars cars;
  for (int64_t tick = 0; tick < 3; ++tick) {
    cars.Place(100.0 + 0.25 * static_cast<double>(tick), 5.0, 112.0, 0.0);
    one.UpdateScene(cars.vehicles, cars.actors);
    two.UpdateScene(cars.vehicles, cars.actors);
    one.Scan(cars.vehicles[0].T_world_vehicle, tick);
    two.Scan(cars.vehicles[0].T_world_vehicle, tick);
    ASSERT_GT(one.cloud().size(), 0u);
    ASSERT_EQ(one.cloud().size(), two.cloud().size());
    EXPECT_EQ(std::memcmp(one.cloud().data(), two.cloud().data(),
                          one.cloud().size() * sizeof(LidarPoint)),
              0)
        << "tick " << tick;
    EXPECT_EQ(EncodePcd(one.cloud()), EncodePcd(two.cloud()));
  }
}

TEST(LidarSensing, ScenarioReflectivityReachesTheCloud) {
  // lidar.materials.reflectivity.road doubled: every road return of the default cloud is
  // returned again at twice its 8-bit intensity (within the rounding), and more of the road is
  // detected (the threshold reaches further).
  const auto road_returns = [](const Scenario& sc) {
    const Town town = BuildTown(sc.town);
    LidarSensing sensing(sc, town, 1);
    sensing.Scan(core::Pose2{100.0, kLaneY, 0.0}, 0);
    std::map<std::pair<int, float>, int> out;  // (ring, azimuth) -> intensity x 255
    for (const LidarPoint& p : sensing.cloud()) {
      if (p.semantic == SemanticClass::kRoad && p.actor_id < 0) {
        out[{p.ring, p.azimuth_rad}] = static_cast<int>(std::lround(p.intensity * 255.0f));
      }
    }
    return out;
  };
  Scenario sc = StraightLidarScenario();
  sc.lidar.range_stddev_m = 0.0;
  const auto base = road_returns(sc);
  sc.lidar.materials.reflectivity.road = 0.20;
  const auto doubled = road_returns(sc);
  ASSERT_GT(base.size(), 1000u);
  EXPECT_GT(doubled.size(), base.size());
  for (const auto& [ray, value] : base) {
    ASSERT_TRUE(doubled.count(ray)) << "ring " << ray.first << " azimuth " << ray.second;
    EXPECT_LE(std::abs(doubled.at(ray) - 2 * value), 1);
  }
}

TEST(LidarSensing, LatencyHandsOverAnEarlierFrame) {
  Scenario sc = StraightLidarScenario();
  sc.perception.latency_ticks = 3;
  const Town town = BuildTown(sc.town);
  LidarSensing delayed(sc, town);
  sc.perception.latency_ticks = 0;
  LidarSensing direct(sc, town);
  TwoCars cars;
  std::vector<core::Obstacles> direct_outputs;
  for (int64_t tick = 0; tick < 12; ++tick) {
    cars.Place(100.0, 0.0, 110.0 + 0.2 * static_cast<double>(tick), 4.0);
    for (LidarSensing* s : {&delayed, &direct}) {
      s->UpdateScene(cars.vehicles, cars.actors);
      s->Scan(cars.vehicles[0].T_world_vehicle, tick);
    }
    direct_outputs.push_back(
        direct.Perceive(0.0, 0.0, kDt, cars.vehicles[0].T_world_vehicle).delayed_obstacles);
    const core::Obstacles& late =
        delayed.Perceive(0.0, 0.0, kDt, cars.vehicles[0].T_world_vehicle).delayed_obstacles;
    if (tick < 3) {
      EXPECT_TRUE(late.empty());
      continue;
    }
    const core::Obstacles& expected = direct_outputs[static_cast<size_t>(tick - 3)];
    ASSERT_EQ(late.size(), expected.size()) << "tick " << tick;
    for (size_t i = 0; i < late.size(); ++i) {
      EXPECT_EQ(late[i].box.centre, expected[i].box.centre);
    }
  }
}

// With a latency and 2 threads, a scan's perception runs beside the next scan (ScanAndPerceive):
// the planner's obstacles and the weather filter's removals are those of Scan then Perceive on
// one thread, bit for bit, tick by tick (in rain, so the filter removes points, with the ego
// and a car ahead both moving, so tracks are de-skewed and have a speed).
TEST(LidarSensing, OverlappedPerceptionHandsOverTheSameObstacles) {
  Scenario sc = StraightLidarScenario();
  sc.perception.latency_ticks = 1;
  sc.lidar.weather.rain_mm_per_h = 25.0;
  const Town town = BuildTown(sc.town);
  LidarSensing serial(sc, town, 1);
  LidarSensing overlapped(sc, town, 2);
  EXPECT_FALSE(serial.overlaps_perception());
  ASSERT_TRUE(overlapped.overlaps_perception());
  sc.perception.latency_ticks = 0;
  EXPECT_FALSE(LidarSensing(sc, town, 2).overlaps_perception());

  TwoCars cars;
  const double v_ego = 5.0;
  size_t confirmed = 0, removed = 0;
  for (int64_t tick = 0; tick < 30; ++tick) {
    const double t = kDt * static_cast<double>(tick);
    cars.Place(100.0 + v_ego * t, v_ego, 115.0 + 8.0 * t, 8.0);
    std::vector<VehicleState> before = cars.vehicles;
    for (VehicleState& v : before) v = StateBefore(v, kDt);
    const core::Pose2& T_before = before[0].T_world_vehicle;
    const core::Pose2& T_now = cars.vehicles[0].T_world_vehicle;
    serial.UpdateScene(before, cars.vehicles, cars.actors);
    overlapped.UpdateScene(before, cars.vehicles, cars.actors);
    serial.Scan(T_before, T_now, tick);
    const core::Obstacles expected = serial.Perceive(v_ego, 0.0, kDt, T_now).delayed_obstacles;
    const std::vector<int32_t> expected_removed(serial.pipeline().weather_removed().begin(),
                                                serial.pipeline().weather_removed().end());
    const auto got = overlapped.ScanAndPerceive(T_before, T_now, tick, v_ego, 0.0, kDt);
    ASSERT_EQ(overlapped.cloud().size(), serial.cloud().size()) << "tick " << tick;
    const auto got_removed = overlapped.pipeline().weather_removed();
    ASSERT_EQ(got_removed.size(), expected_removed.size()) << "tick " << tick;
    EXPECT_TRUE(std::equal(got_removed.begin(), got_removed.end(), expected_removed.begin()));
    removed += expected_removed.size();
    const core::Obstacles& obstacles = got.delayed_obstacles;
    ASSERT_EQ(obstacles.size(), expected.size()) << "tick " << tick;
    for (size_t i = 0; i < obstacles.size(); ++i) {
      EXPECT_EQ(obstacles[i].id, expected[i].id);
      EXPECT_EQ(obstacles[i].box.centre, expected[i].box.centre) << "tick " << tick;
      EXPECT_EQ(obstacles[i].box.yaw_rad, expected[i].box.yaw_rad);
      EXPECT_EQ(obstacles[i].box.length_m, expected[i].box.length_m);
      EXPECT_EQ(obstacles[i].box.width_m, expected[i].box.width_m);
      EXPECT_EQ(obstacles[i].velocity_mps, expected[i].velocity_mps);
    }
    confirmed += obstacles.size();
  }
  EXPECT_GT(confirmed, 15u);  // the car ahead is tracked for most of the ticks
  EXPECT_GT(removed, 100u);   // and the rain's false returns are filtered
}

TEST(NearestGroundTruthVehicle, NearestWithinThreeMetresElseNone) {
  // Ego at (10, 5) facing +y: ego-frame x is world +y, ego-frame y is world -x.
  std::vector<VehicleState> v(4);
  v[0].T_world_vehicle = {10.0, 5.0, 0.5 * M_PI};
  v[1].T_world_vehicle = {10.0, 25.0, 0.0};  // 20 m ahead
  v[2].T_world_vehicle = {8.0, 26.0, 0.0};   // 21 m ahead, 2 m to the left
  v[3].T_world_vehicle = {10.0, 5.5, 0.0};   // on top of the ego (never the answer)
  EXPECT_EQ(NearestGroundTruthVehicle({20.4, 0.3}, v, 0), 1);
  EXPECT_EQ(NearestGroundTruthVehicle({21.0, 1.6}, v, 0), 2);
  EXPECT_EQ(NearestGroundTruthVehicle({20.0, 5.0}, v, 0), -1);  // 3.6 m from vehicle 2
  EXPECT_EQ(NearestGroundTruthVehicle({0.0, 0.0}, v, 0), 3);
  EXPECT_EQ(NearestGroundTruthVehicle({0.9, 0.0}, v, 0, 0.2), -1);  // 0.4 m from vehicle 3
}

TEST(YawRateFromHeadings, WrapsAcrossPi) {
  EXPECT_NEAR(YawRateFromHeadings(0.1, 0.2, 0.05), 2.0, 1e-12);
  EXPECT_NEAR(YawRateFromHeadings(M_PI - 0.01, -M_PI + 0.01, 0.05), 0.4, 1e-9);
  EXPECT_NEAR(YawRateFromHeadings(-M_PI + 0.01, M_PI - 0.01, 0.05), -0.4, 1e-9);
}

}  // namespace
}  // namespace jointsim::sim
