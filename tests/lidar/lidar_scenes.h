#pragma once
// Scenes shared by the lidar tests and tests/bench/lidar_bench.cpp: hand-made towns of planes and
// boxes with known answers, and town01 with its traffic as the closed loop builds it.

#include <memory>
#include <string>

#include "sim/lidar/lidar_config.h"
#include "sim/lidar/lidar_scene.h"
#include "sim/world.h"
#include "tests/sim/traffic_scenario.h"

namespace jointsim::sim::lidar_scenes {

/// An upward-facing square at height z.
inline TriangleMesh Plane(double z_m, double half_size_m, SemanticClass semantic) {
  TriangleMesh m;
  m.semantic = semantic;
  const auto h = static_cast<float>(half_size_m), z = static_cast<float>(z_m);
  m.vertices = {{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}};
  m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  return m;
}

/// An axis-aligned box, outward-facing, appended to `mesh`.
inline void AddBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, TriangleMesh* mesh) {
  const auto base = static_cast<uint32_t>(mesh->vertices.size());
  for (int i = 0; i < 8; ++i) {  // index = 4 ix + 2 iy + iz
    mesh->vertices.emplace_back(i & 4 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                                i & 1 ? hi.z() : lo.z());
  }
  const uint32_t quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : quads) {
    mesh->triangles.push_back({base + q[0], base + q[1], base + q[2]});
    mesh->triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

inline TriangleMesh Box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                        SemanticClass semantic) {
  TriangleMesh m;
  m.semantic = semantic;
  AddBox(lo, hi, &m);
  return m;
}

/// One horizontal ring without range noise: every column meets a wall facing the sensor at
/// normal incidence (column 0) or obliquely.
inline LidarConfig OneRing() {
  LidarConfig c;
  c.pattern = BeamPatternKind::kUniform;
  c.channels = 1;
  c.upper_fov_deg = 0.0;
  c.lower_fov_deg = 0.0;
  c.range_stddev_m = 0.0;
  return c;
}

inline Town TownOf(std::vector<TriangleMesh> meshes) {
  Town town;
  town.name = "lidar_test";
  town.meshes = std::move(meshes);
  return town;
}

/// town01 with 50 NPCs warmed up for `warmup_ticks`, and its lidar scene with every vehicle but
/// the ego placed at the current poses (as the closed loop will do it each tick).
struct TrafficScene {
  std::unique_ptr<World> world;
  std::unique_ptr<LidarScene> scene;
  const TickRecord* last = nullptr;  ///< the warm-up's last Step (valid until the next Step)

  void PlaceVehicles() {
    const auto& actors = world->actors();
    for (size_t i = 0; i < actors.size(); ++i) {
      if (actors[i].role == ActorRole::kEgo) continue;
      scene->SetVehiclePose(actors[i].id, world->vehicles()[i].T_world_vehicle, *actors[i].model);
    }
    scene->Commit();
  }
  core::Pose2 T_world_ego() const { return world->vehicles()[0].T_world_vehicle; }
  /// A sensor pose `gap_m` behind an NPC in its heading: a view with a vehicle in it whatever
  /// the traffic did during the warm-up.
  core::Pose2 BehindActor(int actor_id, double gap_m) const {
    return world->vehicles()[static_cast<size_t>(actor_id)].T_world_vehicle *
           core::Pose2{-gap_m, 0.0, 0.0};
  }
};

inline TrafficScene MakeTrafficScene(const std::string& town = "town01", int vehicles = 50,
                                     int warmup_ticks = 200, uint64_t seed = 1) {
  TrafficScene t;
  t.world =
      std::make_unique<World>(testing::TrafficScenario("lidar_traffic", town, vehicles, seed, 1e6));
  for (int i = 0; i < warmup_ticks; ++i) t.last = &t.world->Step();
  t.scene = std::make_unique<LidarScene>(t.world->town(), LoadVehicleMeshes(VehicleModels()));
  t.PlaceVehicles();
  return t;
}

}  // namespace jointsim::sim::lidar_scenes
