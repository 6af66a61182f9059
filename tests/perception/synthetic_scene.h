#pragma once
// Synthetic lidar scenes for the perception tests and benchmark (header-only): box-shaped
// vehicles, walls, fences, poles and trees on a flat ground, scanned by a ray-cast model of a
// roof-mounted HDL-64E (64 rings from +2.0 to -24.9 deg, 1042 columns, 2 cm range noise).
// Every ray returns its nearest hit, so visibility and occlusion are those of a real scan.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/obstacle.h"
#include "core/oriented_box.h"
#include "core/point_cloud.h"
#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::perception::test {

enum class ObjectKind { kVehicle, kWall, kFence, kPole, kTrunk, kCanopy };

struct SceneObject {
  ObjectKind kind = ObjectKind::kVehicle;
  int id = -1;
  core::OrientedBox footprint;  ///< world frame at t = 0
  double z_bottom_m = 0.0;
  double z_top_m = 1.5;
  double speed_mps = 0.0;  ///< along footprint.yaw_rad, constant
};

struct Scene {
  std::vector<SceneObject> objects;
};

struct LidarSpec {
  double height_m = 1.9;  ///< sensor above the ego's ground centre
  int columns = 1042;     ///< azimuth steps per revolution (HDL-64E at 20 Hz)
  double max_range_m = 120.0;
  double range_noise_std_m = 0.02;
  double dropout = 0.0;  ///< fraction of returns dropped at random
  uint64_t seed = 7;
};

/// The 64 elevation angles of an HDL-64E: upper block 1/3 deg apart from +2.0 deg, lower
/// block from -8.83 deg down to -24.9 deg.
inline std::vector<double> Hdl64ElevationsRad() {
  std::vector<double> out;
  for (int i = 0; i < 32; ++i) out.push_back((2.0 - i / 3.0) * core::kPi / 180.0);
  for (int i = 0; i < 32; ++i)
    out.push_back((-8.83 - i * (24.9 - 8.83) / 31.0) * core::kPi / 180.0);
  return out;
}

/// The object at time t (constant velocity along its heading).
inline SceneObject ObjectAt(const SceneObject& object, double time_s) {
  SceneObject out = object;
  out.footprint.centre += object.speed_mps * time_s * object.footprint.axis();
  return out;
}

/// BEV entry/exit distances of the ray p = t * dir (t >= 0) through a box given in the ray's
/// frame; false when it misses.
inline bool RayBoxInterval(const core::OrientedBox& box, const Eigen::Vector2d& dir, double* t_in,
                           double* t_out) {
  const Eigen::Vector2d a = box.axis(), n = box.normal();
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  const double o[2] = {-box.centre.dot(a), -box.centre.dot(n)};
  const double d[2] = {dir.dot(a), dir.dot(n)};
  const double half[2] = {0.5 * box.length_m, 0.5 * box.width_m};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > half[k]) return false;
      continue;
    }
    double t0 = (-half[k] - o[k]) / d[k], t1 = (half[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  *t_in = lo;
  *t_out = hi;
  return true;
}

/// Ray-casts the scene at time t from the ego pose T_world_ego. Points in the ego frame.
inline core::PointCloud ScanScene(const Scene& scene, const core::Pose2& T_world_ego, double time_s,
                                  const LidarSpec& spec, uint64_t frame) {
  struct Local {
    core::OrientedBox box;
    double z0, z1;
  };
  const core::Pose2 T_ego_world = T_world_ego.inverse();
  std::vector<Local> local;
  for (const SceneObject& object : scene.objects) {
    const SceneObject now = ObjectAt(object, time_s);
    Local l{now.footprint, now.z_bottom_m, now.z_top_m};
    l.box.centre = T_ego_world * now.footprint.centre;
    l.box.yaw_rad = now.footprint.yaw_rad + T_ego_world.yaw_rad;
    if (l.box.centre.norm() - 0.5 * std::hypot(l.box.length_m, l.box.width_m) > spec.max_range_m) {
      continue;
    }
    local.push_back(l);
  }
  const std::vector<double> elevations = Hdl64ElevationsRad();
  const core::CounterRng rng(spec.seed, core::RandomPurpose::kLidarNoise, frame);
  core::PointCloud cloud;
  cloud.reserve(elevations.size() * static_cast<size_t>(spec.columns));
  std::vector<std::pair<double, double>> intervals(local.size());
  std::vector<char> hit_bev(local.size());
  for (int col = 0; col < spec.columns; ++col) {
    const double az = 2.0 * core::kPi * col / spec.columns;
    const Eigen::Vector2d dir(std::cos(az), std::sin(az));
    for (size_t k = 0; k < local.size(); ++k) {
      hit_bev[k] = RayBoxInterval(local[k].box, dir, &intervals[k].first, &intervals[k].second);
    }
    for (size_t ring = 0; ring < elevations.size(); ++ring) {
      const double slope = std::tan(elevations[ring]);  // dz per metre of horizontal range
      double best = slope < 0.0 ? -spec.height_m / slope : std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < local.size(); ++k) {
        if (!hit_bev[k] || intervals[k].first >= best) continue;
        const double r_in = intervals[k].first, r_out = intervals[k].second;
        const double z_in = spec.height_m + slope * r_in;
        double r_hit = -1.0;
        if (z_in >= local[k].z0 && z_in <= local[k].z1) {
          r_hit = r_in;  // through a side face
        } else if (z_in > local[k].z1 && slope < 0.0) {
          r_hit = (local[k].z1 - spec.height_m) / slope;  // down onto the top
        } else if (z_in < local[k].z0 && slope > 0.0) {
          r_hit = (local[k].z0 - spec.height_m) / slope;  // up into the bottom
        }
        if (r_hit >= r_in && r_hit <= r_out && r_hit < best) best = r_hit;
      }
      const uint64_t counter = static_cast<uint64_t>(col) * elevations.size() + ring;
      const double range = best * std::sqrt(1.0 + slope * slope);
      if (!(range <= spec.max_range_m)) continue;
      if (spec.dropout > 0.0 && rng.Uniform(2 * counter + 1) < spec.dropout) continue;
      const double noisy = range + spec.range_noise_std_m * rng.Normal(2 * counter);
      const double s = noisy / std::sqrt(1.0 + slope * slope);  // horizontal distance
      core::CloudPoint p;
      p.x_m = static_cast<float>(s * dir.x());
      p.y_m = static_cast<float>(s * dir.y());
      p.z_m = static_cast<float>(spec.height_m + slope * s);
      p.intensity = static_cast<float>(std::exp(-0.004 * noisy));
      cloud.push_back(p);
    }
  }
  return cloud;
}

/// A vehicle: body from 0.25 m above the ground (wheels are not modelled) to height_m.
inline SceneObject MakeVehicle(int id, const Eigen::Vector2d& centre, double yaw_rad,
                               double length_m = 4.6, double width_m = 1.9, double height_m = 1.5,
                               double speed_mps = 0.0) {
  SceneObject o;
  o.kind = ObjectKind::kVehicle;
  o.id = id;
  o.footprint.centre = centre;
  o.footprint.yaw_rad = yaw_rad;
  o.footprint.length_m = length_m;
  o.footprint.width_m = width_m;
  o.z_bottom_m = 0.25;
  o.z_top_m = height_m;
  o.speed_mps = speed_mps;
  return o;
}

inline SceneObject MakeStatic(ObjectKind kind, const Eigen::Vector2d& centre, double yaw_rad,
                              double length_m, double width_m, double z0_m, double z1_m) {
  SceneObject o;
  o.kind = kind;
  o.footprint.centre = centre;
  o.footprint.yaw_rad = yaw_rad;
  o.footprint.length_m = length_m;
  o.footprint.width_m = width_m;
  o.z_bottom_m = z0_m;
  o.z_top_m = z1_m;
  return o;
}

/// A street scene in the world frame: a 4-lane road along x (lanes at y = -5.25, -1.75 east-
/// bound, 1.75, 5.25 westbound), a cross street at x = 30, parked cars at |y| = 8.5, and
/// buildings, fences, poles and trees along the sidewalks. The ego starts at (0, -1.75) heading
/// +x; its lane is kept clear 10 m around it.
inline Scene MakeTownScene(uint64_t seed, int num_vehicles = 50) {
  const core::CounterRng rng(seed, core::RandomPurpose::kSpawn);
  uint64_t c = 0;
  auto uniform = [&](double lo, double hi) { return rng.Uniform(c++, lo, hi); };
  Scene scene;
  const double lanes_y[4] = {-5.25, -1.75, 1.75, 5.25};
  for (int i = 0; i < num_vehicles; ++i) {
    const double length = uniform(3.8, 5.2), width = uniform(1.7, 2.1);
    const double height = i % 9 == 0 ? uniform(2.0, 2.4) : uniform(1.4, 1.8);
    if (i < 16) {  // parked along both curbs, 8 per side, 7-9 m apart
      const double side = i % 2 == 0 ? -1.0 : 1.0;
      const double x = -50.0 + 12.5 * (i / 2) + uniform(-1.5, 1.5);
      scene.objects.push_back(
          MakeVehicle(i, {x, side * 8.5}, side < 0 ? 0.0 : core::kPi, length, width, height, 0.0));
    } else if (i < 40) {  // six per main lane, moving
      const int lane = (i - 16) % 4;
      const int slot = (i - 16) / 4;
      double x = -65.0 + 24.0 * slot + uniform(-4.0, 4.0);
      if (lane == 1 && std::abs(x) < 10.0) x += 14.0;  // the ego's own slot
      const bool east = lanes_y[lane] < 0.0;
      scene.objects.push_back(MakeVehicle(i, {x, lanes_y[lane]}, east ? 0.0 : core::kPi, length,
                                          width, height, uniform(3.0, 9.0)));
    } else {  // cross street at x = 30, lanes at x = 28.25 (south) and 31.75 (north)
      const bool north = i % 2 == 0;
      const double y = -40.0 + 16.0 * ((i - 40) / 2) + uniform(-3.0, 3.0);
      scene.objects.push_back(MakeVehicle(i, {north ? 31.75 : 28.25, y},
                                          north ? 0.5 * core::kPi : -0.5 * core::kPi, length, width,
                                          height, uniform(0.0, 7.0)));
    }
  }
  for (const double side : {-1.0, 1.0}) {
    for (double x = -110.0; x < 110.0;) {  // buildings with gaps, the cross street left open
      const double len = uniform(10.0, 25.0);
      if (!(x + len > 20.0 && x < 40.0)) {
        scene.objects.push_back(MakeStatic(ObjectKind::kWall, {x + 0.5 * len, side * 15.0}, 0.0,
                                           len, 0.4, 0.0, uniform(6.0, 12.0)));
      }
      x += len + uniform(2.0, 6.0);
    }
    for (double x = -75.0; x < 75.0; x += 20.0) {
      if (std::abs(x - 30.0) < 8.0) continue;
      scene.objects.push_back(
          MakeStatic(ObjectKind::kPole, {x, side * 10.5}, 0.0, 0.25, 0.25, 0.0, 6.0));
      const Eigen::Vector2d tree(x + 10.0, side * 11.5);
      scene.objects.push_back(MakeStatic(ObjectKind::kTrunk, tree, 0.0, 0.4, 0.4, 0.0, 2.5));
      scene.objects.push_back(MakeStatic(ObjectKind::kCanopy, tree, 0.3, 3.5, 3.5, 2.2, 6.0));
    }
    for (const double x : {-45.0, 5.0, 55.0}) {  // fences in front of the buildings
      scene.objects.push_back(
          MakeStatic(ObjectKind::kFence, {x, side * 12.5}, 0.0, 9.0, 0.05, 0.0, 1.2));
    }
  }
  return scene;
}

/// The scene's vehicles in the ego frame at time t: boxes and velocities over the ground in the
/// ego's axes, with the scene object id.
inline core::Obstacles GroundTruthVehicles(const Scene& scene, const core::Pose2& T_world_ego,
                                           double time_s) {
  const core::Pose2 T_ego_world = T_world_ego.inverse();
  core::Obstacles out;
  for (const SceneObject& object : scene.objects) {
    if (object.kind != ObjectKind::kVehicle) continue;
    const SceneObject now = ObjectAt(object, time_s);
    core::Obstacle& o = out.emplace_back();
    o.id = object.id;
    o.box = now.footprint;
    o.box.centre = T_ego_world * now.footprint.centre;
    o.box.yaw_rad = core::WrapAngle(now.footprint.yaw_rad + T_ego_world.yaw_rad);
    o.velocity_mps = object.speed_mps * o.box.axis();
  }
  return out;
}

/// Points along the two edges of `box` that a sensor at the origin sees (an L, or one edge),
/// every spacing_m, with Gaussian noise of noise_std_m normal to the edge (BEV).
inline std::vector<Eigen::Vector2d> SampleVisibleEdges(const core::OrientedBox& box,
                                                       double spacing_m, double noise_std_m,
                                                       uint64_t seed) {
  const core::CounterRng rng(seed, core::RandomPurpose::kLidarNoise, 99);
  uint64_t c = 0;
  std::vector<Eigen::Vector2d> out;
  const auto corners = box.Corners();
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d a = corners[static_cast<size_t>(e)];
    const Eigen::Vector2d b = corners[static_cast<size_t>((e + 1) % 4)];
    const Eigen::Vector2d mid = 0.5 * (a + b);
    const Eigen::Vector2d outward = (mid - box.centre).normalized();
    if (outward.dot(-mid) <= 0.0) continue;  // faces away from the sensor
    const int n = std::max(2, static_cast<int>((b - a).norm() / spacing_m));
    for (int i = 0; i <= n; ++i) {
      out.push_back(a + (b - a) * (static_cast<double>(i) / n) +
                    noise_std_m * rng.Normal(c++) * outward);
    }
  }
  return out;
}

/// Points along the two edges that meet at the corner of `box` nearest the origin (an L),
/// every spacing_m, with Gaussian noise of noise_std_m normal to each edge (BEV).
inline std::vector<Eigen::Vector2d> SampleLShapeEdges(const core::OrientedBox& box,
                                                      double spacing_m, double noise_std_m,
                                                      uint64_t seed) {
  const core::CounterRng rng(seed, core::RandomPurpose::kLidarNoise, 98);
  uint64_t c = 0;
  const auto corners = box.Corners();
  size_t k = 0;
  for (size_t i = 1; i < 4; ++i) {
    if (corners[i].squaredNorm() < corners[k].squaredNorm()) k = i;
  }
  std::vector<Eigen::Vector2d> out;
  for (const size_t other : {(k + 1) % 4, (k + 3) % 4}) {
    const Eigen::Vector2d a = corners[k], b = corners[other];
    const Eigen::Vector2d mid = 0.5 * (a + b);
    const Eigen::Vector2d outward = (mid - box.centre).normalized();
    const int n = std::max(2, static_cast<int>((b - a).norm() / spacing_m));
    for (int i = other == (k + 1) % 4 ? 0 : 1; i <= n; ++i) {
      out.push_back(a + (b - a) * (static_cast<double>(i) / n) +
                    noise_std_m * rng.Normal(c++) * outward);
    }
  }
  return out;
}

}  // namespace jointsim::perception::test
