// De-skew in the closed loop: the planner drives town01 among traffic on lidar perception, and
// each tick's static points, de-skewed with the ego's odometry (the bicycle model's rear-axle
// speed and yaw rate, and the body centre's lever ahead of the axle, as World and
// PipelineConfigOf hand them to perception), are compared with where the lidar really hit
// them (the firing pose on the ego's true motion over the tick, Box2D's). This measures the
// odometry's share of the de-skew error, which the unit tests (exact arcs) cannot.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "perception/deskew.h"
#include "sim/ego/planner_ego.h"
#include "sim/sensing/sensing.h"
#include "sim/vehicle/bicycle.h"
#include "sim/world.h"
#include "tests/sim/traffic_scenario.h"

namespace jointsim::sim {
namespace {

TEST(DeskewClosedLoop, StaticPointsLandWhereTheyWereHitWithinFiveMillimetres) {
  Scenario sc = testing::TrafficScenario("deskew_closed_loop", "town01", 30, 3, 1e6);
  sc.perception.source = PerceptionSource::kLidar;
  sc.lidar.range_stddev_m = 0.0;  // the truth is the noiseless hit
  World world(sc, 2);
  const core::Pose2 T_ego_lidar{sc.lidar.mount_x_m, sc.lidar.mount_y_m, sc.lidar.mount_yaw_rad};
  const double lever_m = 0.5 * FindVehicleModel(sc.ego.model)->wheelbase_m;
  std::vector<double> errors_m;
  double raw_worst_m = 0.0, max_speed = 0.0;
  core::Pose2 T_world_ego_before;
  for (int tick = 0; tick < 260; ++tick) {
    const double speed = RearAxleSpeed(world.planner_ego()->state());  // the odometry at sensing
    const double yaw_rate = world.planner_ego()->state().yaw_rate_radps;
    const TickRecord& record = world.Step();
    const core::Pose2 T_world_ego = record.vehicles_sensed[0].T_world_vehicle;
    if (tick >= 200) {  // the ego under way
      max_speed = std::max(max_speed, speed);
      const EgoSweep sweep{T_world_ego_before, T_world_ego, sc.dt_s};
      const std::vector<LidarPoint> cloud(record.cloud.begin(), record.cloud.end());
      core::PointCloud raw, deskewed;
      ToPerceptionCloud(cloud, sc.dt_s, raw);
      perception::DeskewCloud(raw, speed, yaw_rate, deskewed, lever_m);
      for (size_t i = 0; i < cloud.size(); ++i) {
        const LidarPoint& p = cloud[i];
        if (p.actor_id >= 0 || std::hypot(p.x, p.y) > 30.0) continue;  // static, within 30 m
        const core::Pose2 T_world_lidar = SweepPose(sweep, p.t_s / sc.dt_s) * T_ego_lidar;
        const Eigen::Vector2d hit = T_world_lidar * Eigen::Vector2d(p.x, p.y);
        const Eigen::Vector2d seen =
            T_world_ego * Eigen::Vector2d(deskewed[i].x_m, deskewed[i].y_m);
        const Eigen::Vector2d skewed = T_world_ego * Eigen::Vector2d(p.x_ego, p.y_ego);
        errors_m.push_back((seen - hit).norm());
        raw_worst_m = std::max(raw_worst_m, (skewed - hit).norm());
      }
    }
    T_world_ego_before = T_world_ego;
  }
  ASSERT_GT(errors_m.size(), 100000u);
  ASSERT_GT(max_speed, 5.0);  // the ego did drive
  std::sort(errors_m.begin(), errors_m.end());
  const double p99 = errors_m[errors_m.size() * 99 / 100], worst = errors_m.back();
  std::printf(
      "static points within 30 m, ticks 200-259 (ego up to %.1f m/s): de-skew error p99 "
      "%.4f m, worst %.4f m; without de-skew worst %.3f m\n",
      max_speed, p99, worst, raw_worst_m);
  EXPECT_LT(worst, 0.005);       // 6 mm without the lever (the centre slips sideways in turns)
  EXPECT_GT(raw_worst_m, 0.25);  // the skew it removed: most of a tick's travel
}

}  // namespace
}  // namespace jointsim::sim
