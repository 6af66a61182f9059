// The sensor against scenes with known answers: ranges to a plane, a box and a vehicle mesh
// without noise; labels; noise statistics; the same bytes for any thread count.

#include "sim/lidar/lidar.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <optional>

#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim {
namespace {

using lidar_scenes::Box;
using lidar_scenes::Plane;
using lidar_scenes::TownOf;

constexpr double kRangeTolM = 1e-4;

// The idealised sensor: no range noise, every hit returned (materials off: CARLA's intensity).
LidarConfig Noiseless() {
  LidarConfig c;
  c.range_stddev_m = 0.0;
  c.materials.enabled = false;
  return c;
}

std::vector<LidarPoint> ScanOnce(const LidarScene& scene, const LidarConfig& config,
                                 const core::Pose2& T_world_ego, int threads = 1, int64_t tick = 0,
                                 uint64_t seed = 1, LidarScanStats* stats = nullptr) {
  Lidar lidar(config, threads);
  std::vector<LidarPoint> points;
  const LidarScanStats s = lidar.Scan(scene, T_world_ego, tick, seed, &points);
  if (stats != nullptr) *stats = s;
  return points;
}

double Range(const LidarPoint& p) {
  return std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
}

// Column index of a point (azimuths are 2 pi c / columns).
int ColumnOf(const LidarPoint& p, int columns) {
  return static_cast<int>(std::lround(p.azimuth_rad / (2.0 * core::kPi) * columns)) % columns;
}

TEST(Lidar, GroundPlaneRangesAreExactAndComplete) {
  const LidarScene scene(TownOf({Plane(0.0, 1000.0, SemanticClass::kGround)}), {});
  const LidarConfig config = Noiseless();
  const auto points = ScanOnce(scene, config, {});
  const auto& elevations = MakeBeamPattern(config).elevations_rad;
  size_t expected_count = 0;
  for (const double e : elevations) {
    const double r = e < 0.0 ? config.mount_z_m / std::sin(-e) : 1e9;
    if (r <= config.max_range_m) expected_count += static_cast<size_t>(config.columns);
  }
  ASSERT_EQ(points.size(), expected_count);
  for (const LidarPoint& p : points) {
    const double e = elevations[p.ring];
    ASSERT_NEAR(Range(p), config.mount_z_m / std::sin(-e), kRangeTolM) << "ring " << p.ring;
    EXPECT_NEAR(p.z_ego, 0.0, kRangeTolM);
    EXPECT_EQ(p.semantic, SemanticClass::kGround);
    EXPECT_EQ(p.actor_id, -1);
    // Lambertian incidence on a horizontal plane, then CARLA's exp(-0.004 d).
    EXPECT_NEAR(p.intensity, std::sin(-e) * std::exp(-config.attenuation_per_m * Range(p)), 1e-5);
  }
}

TEST(Lidar, BoxAtKnownDistanceFromARotatedAndTranslatedEgo) {
  // Ego at (3, -2) facing +y: column 0 looks along world +y at a wall 10 m ahead of the lidar.
  const core::Pose2 T_world_ego{3.0, -2.0, core::kPi / 2.0};
  const LidarScene scene(
      TownOf({Box({-3.0f, 8.0f, 0.0f}, {9.0f, 10.0f, 4.0f}, SemanticClass::kBuilding)}), {});
  const LidarConfig config = Noiseless();
  const auto points = ScanOnce(scene, config, T_world_ego);
  const auto& elevations = MakeBeamPattern(config).elevations_rad;
  int column0 = 0;
  for (const LidarPoint& p : points) {
    if (ColumnOf(p, config.columns) != 0) continue;
    ++column0;
    const double e = elevations[p.ring];
    EXPECT_NEAR(Range(p), 10.0 / std::cos(e), kRangeTolM) << "ring " << p.ring;
    EXPECT_NEAR(p.x_ego, 10.0, kRangeTolM);
    EXPECT_NEAR(p.y_ego, 0.0, kRangeTolM);
    EXPECT_EQ(p.semantic, SemanticClass::kBuilding);
  }
  // Every ring that meets the wall between z = 0 and 4 m returns: 1.9 + 10 tan(e) in [0, 4].
  int expected = 0;
  for (const double e : elevations) expected += std::abs(10.0 * std::tan(e) + 1.9 - 2.0) < 2.0;
  EXPECT_EQ(column0, expected);
  EXPECT_EQ(expected, 36);  // the upper block and four lower-block rings
}

// Möller-Trumbore in double, the reference for Embree's hits.
std::optional<double> RayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                  const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = e2.dot(q) / det;
  return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

TEST(Lidar, VehicleMeshRangesMatchAReferenceIntersection) {
  const std::vector<VehicleMesh> meshes = LoadVehicleMeshes(VehicleModels());
  LidarScene scene(TownOf({}), meshes);
  const VehicleModel& sedan = *FindVehicleModel("sedan");
  const core::Pose2 T_world_car{9.0, 2.5, 0.4};
  scene.SetVehiclePose(7, T_world_car, sedan);
  scene.Commit();
  const LidarConfig config = Noiseless();
  const auto points = ScanOnce(scene, config, {});
  const VehicleMesh& mesh = meshes[0];
  ASSERT_EQ(mesh.name, "sedan");
  std::vector<Eigen::Vector3d> world;
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector2d xy = T_world_car * Eigen::Vector2d(v.x(), v.y());
    world.emplace_back(xy.x(), xy.y(), v.z());
  }
  const Eigen::Vector3d origin(0.0, 0.0, config.mount_z_m);
  ASSERT_GT(points.size(), 300u);
  for (const LidarPoint& p : points) {
    EXPECT_EQ(p.actor_id, 7);
    EXPECT_EQ(p.semantic, SemanticClass::kVehicle);
    const Eigen::Vector3d dir = Eigen::Vector3d(p.x, p.y, p.z).normalized();
    double nearest = 1e9;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (const auto& t : mesh.triangles) {
      const auto hit = RayTriangle(origin, dir, world[t[0]], world[t[1]], world[t[2]]);
      if (hit && *hit < nearest) {
        nearest = *hit;
        normal = (world[t[1]] - world[t[0]]).cross(world[t[2]] - world[t[0]]).normalized();
      }
    }
    EXPECT_NEAR(Range(p), nearest, kRangeTolM);
    // Intensity from the incidence on the world-frame face (Embree's normal is turned by the
    // instance's yaw) and the distance.
    const double expected =
        std::abs(normal.dot(dir)) * std::exp(-config.attenuation_per_m * nearest);
    EXPECT_NEAR(p.intensity, expected, 1e-4);
  }
}

TEST(Lidar, LabelsNameTheActorAndClassHit) {
  LidarScene scene(
      TownOf({Plane(0.0, 200.0, SemanticClass::kRoad),
              Box({30.0f, -20.0f, 0.0f}, {32.0f, 20.0f, 8.0f}, SemanticClass::kBuilding)}),
      LoadVehicleMeshes(VehicleModels()));
  scene.SetVehiclePose(3, {8.0, 0.0, 0.0}, *FindVehicleModel("sedan"));
  scene.SetVehiclePose(9, {-12.0, 4.0, 1.0}, *FindVehicleModel("truck"));
  scene.Commit();
  const auto points = ScanOnce(scene, Noiseless(), {});
  int by_actor[10] = {};
  for (const LidarPoint& p : points) {
    if (p.actor_id >= 0) {
      ASSERT_LT(p.actor_id, 10);
      ++by_actor[p.actor_id];
      EXPECT_EQ(p.semantic, SemanticClass::kVehicle);
      const core::Pose2 T =
          p.actor_id == 3 ? core::Pose2{8.0, 0.0, 0.0} : core::Pose2{-12.0, 4.0, 1.0};
      const VehicleModel& m = *FindVehicleModel(p.actor_id == 3 ? "sedan" : "truck");
      const Eigen::Vector2d q = T.inverse() * Eigen::Vector2d(p.x_ego, p.y_ego);
      EXPECT_LE(std::abs(q.x()), m.length_m / 2 + 1e-3);
      EXPECT_LE(std::abs(q.y()), m.width_m / 2 + 0.3);  // mirrors stick out
      EXPECT_LE(p.z_ego, m.height_m + 1e-3);
    } else if (p.semantic == SemanticClass::kRoad) {
      EXPECT_NEAR(p.z_ego, 0.0, kRangeTolM);
    } else {
      EXPECT_EQ(p.semantic, SemanticClass::kBuilding);
      EXPECT_NEAR(p.x_ego, 30.0, kRangeTolM);
    }
  }
  EXPECT_GT(by_actor[3], 100);
  EXPECT_GT(by_actor[9], 100);
  EXPECT_EQ(by_actor[0] + by_actor[1] + by_actor[2], 0);
}

// A closed room: every one of the 64 x 2000 = 128,000 rays returns.
LidarScene Room() {
  return LidarScene(
      TownOf({Box({-20.0f, -15.0f, -3.0f}, {25.0f, 18.0f, 12.0f}, SemanticClass::kBuilding)}), {});
}

TEST(Lidar, PatternElevationsAndAzimuthsAreTheTables) {
  const LidarScene scene = Room();
  LidarConfig config = Noiseless();
  const auto points = ScanOnce(scene, config, {});
  const BeamPattern pattern = MakeBeamPattern(config);
  ASSERT_EQ(points.size(), 64u * 1042u);
  for (size_t k = 0; k < points.size(); ++k) {
    const LidarPoint& p = points[k];
    ASSERT_EQ(p.ring, k % 64);  // column order, then ring order
    const size_t column = k / 64;
    EXPECT_EQ(p.azimuth_rad, static_cast<float>(pattern.azimuths_rad[column]));
    const double elevation = std::atan2(p.z, std::hypot(p.x, p.y));
    EXPECT_NEAR(elevation, Hdl64eElevationsDeg()[p.ring] * core::kPi / 180.0, 1e-6);
    double azimuth = std::atan2(p.y, p.x);
    if (azimuth < -1e-6) azimuth += 2.0 * core::kPi;
    EXPECT_NEAR(azimuth, pattern.azimuths_rad[column], 1e-6);
  }
  // A uniform pattern through the same code.
  config.pattern = BeamPatternKind::kUniform;
  config.channels = 16;
  config.upper_fov_deg = 15.0;
  config.lower_fov_deg = -15.0;
  config.columns = 900;
  const auto uniform = ScanOnce(scene, config, {});
  ASSERT_EQ(uniform.size(), 16u * 900u);
  for (const LidarPoint& p : uniform) {
    EXPECT_NEAR(std::atan2(p.z, std::hypot(p.x, p.y)), (15.0 - 2.0 * p.ring) * core::kPi / 180.0,
                1e-6);
  }
}

TEST(Lidar, RangeNoiseHasTheConfiguredMeanAndStddev) {
  const LidarScene scene = Room();
  LidarConfig config = Noiseless();
  config.columns = 2000;
  const auto exact = ScanOnce(scene, config, {});
  config.range_stddev_m = 0.05;
  const auto noisy = ScanOnce(scene, config, {}, 1, /*tick=*/17, /*seed=*/42);
  ASSERT_EQ(exact.size(), 128000u);
  ASSERT_EQ(noisy.size(), exact.size());
  double sum = 0.0, sum2 = 0.0;
  for (size_t k = 0; k < exact.size(); ++k) {
    const double e = Range(noisy[k]) - Range(exact[k]);
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(exact.size());
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 0.02 * config.range_stddev_m) << mean;  // mean 0, within 2 % of sigma
  EXPECT_NEAR(stddev, config.range_stddev_m, 0.02 * config.range_stddev_m);
}

TEST(Lidar, GeneralDropoutRemovesTheConfiguredFraction) {
  const LidarScene scene = Room();
  LidarConfig config;
  config.columns = 2000;
  config.dropout_rate = 0.45;  // CARLA's default
  LidarScanStats stats;
  ScanOnce(scene, config, {}, 1, 3, 7, &stats);
  ASSERT_EQ(stats.hits, 128000);
  const double rate = static_cast<double>(stats.dropped) / static_cast<double>(stats.hits);
  EXPECT_NEAR(rate, config.dropout_rate, 0.02 * config.dropout_rate);
  EXPECT_EQ(stats.points + stats.dropped, stats.hits);
}

TEST(Lidar, IntensityDropoffKeepsLowIntensityReturnsAsCarlaDoes) {
  const LidarScene scene = Room();
  LidarConfig config = Noiseless();
  config.columns = 2000;
  const auto all = ScanOnce(scene, config, {});
  config.intensity_dropoff.enabled = true;
  const auto kept = ScanOnce(scene, config, {}, 1, 5, 9);
  const double limit = config.intensity_dropoff.limit,
               zero = config.intensity_dropoff.zero_intensity_drop;
  double expected = 0.0;
  for (const LidarPoint& p : all)
    expected += p.intensity >= limit ? 1.0 : 1.0 - zero * (1.0 - p.intensity / limit);
  EXPECT_NEAR(static_cast<double>(kept.size()), expected,
              0.02 * (static_cast<double>(all.size()) - expected));
  size_t bright_all = 0, bright_kept = 0;
  for (const LidarPoint& p : all) bright_all += p.intensity >= limit;
  for (const LidarPoint& p : kept) bright_kept += p.intensity >= limit;
  EXPECT_EQ(bright_kept, bright_all);  // returns at or above the limit are never dropped
}

TEST(Lidar, TheCloudIsTheSameBytesForOneAndTwoThreads) {
  lidar_scenes::TrafficScene traffic = lidar_scenes::MakeTrafficScene();
  LidarConfig config;
  config.dropout_rate = 0.1;
  config.intensity_dropoff.enabled = true;
  const core::Pose2 T_world_sensor = traffic.BehindActor(1, 10.0);
  const auto one = ScanOnce(*traffic.scene, config, T_world_sensor, 1, 200, 5);
  const auto two = ScanOnce(*traffic.scene, config, T_world_sensor, 2, 200, 5);
  const auto again = ScanOnce(*traffic.scene, config, T_world_sensor, 2, 200, 5);
  ASSERT_GT(one.size(), 10000u);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(two.size(), again.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(LidarPoint)), 0);
  EXPECT_EQ(std::memcmp(two.data(), again.data(), two.size() * sizeof(LidarPoint)), 0);
  // The noise is keyed by the tick: the next tick draws differently from the same pose.
  const auto next = ScanOnce(*traffic.scene, config, T_world_sensor, 2, 201, 5);
  EXPECT_TRUE(next.size() != one.size() ||
              std::memcmp(one.data(), next.data(), one.size() * sizeof(LidarPoint)) != 0);
  size_t actor1_points = 0;
  for (const LidarPoint& p : one) actor1_points += p.actor_id == 1;
  EXPECT_GT(actor1_points, 200u);
}

TEST(Lidar, MovingAnInstanceMovesItsReturns) {
  LidarScene scene(TownOf({}), LoadVehicleMeshes(VehicleModels()));
  const VehicleModel& van = *FindVehicleModel("van");
  scene.SetVehiclePose(1, {10.0, 0.0, 0.0}, van);
  scene.Commit();
  const auto before = ScanOnce(scene, Noiseless(), {});
  scene.SetVehiclePose(1, {0.0, 15.0, core::kPi / 2.0}, van);
  scene.Commit();
  const auto after = ScanOnce(scene, Noiseless(), {});
  ASSERT_FALSE(before.empty());
  ASSERT_FALSE(after.empty());
  for (const LidarPoint& p : before) EXPECT_NEAR(p.x_ego, 10.0, van.length_m / 2 + 1e-3);
  for (const LidarPoint& p : after) EXPECT_NEAR(p.y_ego, 15.0, van.length_m / 2 + 1e-3);
  EXPECT_EQ(scene.vehicle_count(), 1u);
}

TEST(Lidar, AHiddenVehicleIsNotHitUntilItIsPlacedAgain) {
  LidarScene scene(TownOf({}), LoadVehicleMeshes(VehicleModels()));
  const VehicleModel& van = *FindVehicleModel("van");
  const auto van_points = [&] {
    scene.Commit();
    size_t n = 0;
    for (const LidarPoint& p : ScanOnce(scene, Noiseless(), {})) n += p.actor_id == 1;
    return n;
  };
  scene.HideVehicle(2);  // never placed: nothing to hide
  scene.SetVehiclePose(1, {10.0, 0.0, 0.0}, van);
  const size_t seen = van_points();
  EXPECT_GT(seen, 500u);
  scene.HideVehicle(1);
  EXPECT_EQ(van_points(), 0u);
  scene.HideVehicle(1);  // twice: still hidden
  EXPECT_EQ(van_points(), 0u);
  scene.SetVehiclePose(1, {10.0, 0.0, 0.0}, van);
  EXPECT_EQ(van_points(), seen);
  EXPECT_EQ(scene.vehicle_count(), 1u);
}

TEST(Lidar, SetUpErrorsNameTheProblem) {
  LidarScene scene(TownOf({}), {});
  EXPECT_THROW(scene.SetVehiclePose(0, {}, *FindVehicleModel("sedan")), std::invalid_argument);
  EXPECT_THROW(scene.SetVehiclePose(-1, {}, *FindVehicleModel("sedan")), std::invalid_argument);
  LidarConfig bad;
  bad.columns = 0;
  EXPECT_THROW(Lidar(bad, 1), std::invalid_argument);
  EXPECT_THROW(Lidar(LidarConfig{}, 0), std::invalid_argument);
  bad = LidarConfig{};
  bad.min_range_m = 200.0;
  try {
    Lidar lidar(bad);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lidar.min_range_m = 200"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jointsim::sim
