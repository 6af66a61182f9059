#pragma once
// Scenes for the renderer tests: a square ground plane, one box-shaped vehicle model, and a
// frame with the ego at a known pose, one vehicle ahead of it and a perceived box beside it.

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/render/image.h"
#include "sim/render/render_config.h"
#include "sim/render/scene_frame.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_mesh.h"
#include "sim/vehicle/vehicle_model.h"
#include "tests/lidar/lidar_scenes.h"

namespace jointsim::sim::render_scenes {

constexpr double kBoxLengthM = 4.0;
constexpr double kBoxWidthM = 2.0;
constexpr double kBoxHeightM = 1.5;

/// A model and mesh of a plain box, 4 x 2 x 1.5 m, standing on z = 0.
inline VehicleModel BoxModel() {
  VehicleModel m;
  m.name = "box";
  m.length_m = kBoxLengthM;
  m.width_m = kBoxWidthM;
  m.height_m = kBoxHeightM;
  return m;
}

inline VehicleMesh BoxMesh() {
  TriangleMesh box;
  lidar_scenes::AddBox({-0.5f * kBoxLengthM, -0.5f * kBoxWidthM, 0.0f},
                       {0.5f * kBoxLengthM, 0.5f * kBoxWidthM, kBoxHeightM}, &box);
  VehicleMesh mesh;
  mesh.name = "box";
  mesh.vertices = box.vertices;
  mesh.triangles = box.triangles;
  mesh.length_m = kBoxLengthM;
  mesh.width_m = kBoxWidthM;
  mesh.height_m = kBoxHeightM;
  return mesh;
}

/// Ground from -half to +half around `centre` at z = 0.
inline Town GroundTown(const Eigen::Vector2d& centre, double half_size_m) {
  TriangleMesh ground;
  ground.semantic = SemanticClass::kGround;
  const auto x = static_cast<float>(centre.x()), y = static_cast<float>(centre.y());
  const auto h = static_cast<float>(half_size_m);
  ground.vertices = {
      {x - h, y - h, 0.0f}, {x + h, y - h, 0.0f}, {x + h, y + h, 0.0f}, {x - h, y + h, 0.0f}};
  ground.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  return lidar_scenes::TownOf({ground});
}

/// The known scene: the ego at (20, 10) heading 0.7 rad, the box vehicle 8 m ahead and 1.5 m
/// to the left (turned 0.3 rad against the ego), a perceived box 3 m ahead and 5 m to the right.
struct KnownScene {
  VehicleModel model = BoxModel();
  core::Pose2 T_world_ego{20.0, 10.0, 0.7};
  core::Pose2 T_ego_vehicle{8.0, 1.5, 0.3};
  std::vector<core::Obstacle> perceived;
  SceneFrame frame;

  KnownScene() {
    core::Obstacle o;
    o.id = 7;
    o.box.centre = {3.0, -5.0};
    o.box.yaw_rad = 0.5;
    o.box.length_m = 4.0;
    o.box.width_m = 1.8;
    perceived = {o};
    frame.T_world_ego = T_world_ego;
    frame.vehicles = {{0, true, &model, T_world_ego}, {1, false, &model, T_world_vehicle()}};
    frame.perceived = perceived;
    frame.status.speed_case = "free";
  }
  core::Pose2 T_world_vehicle() const { return T_world_ego * T_ego_vehicle; }
};

/// The mean pixel centre (x + 0.5, y + 0.5) of the pixels that pass `select`, and their count.
template <typename Select>
Eigen::Vector2d Centroid(const Image& image, Select select, int* count) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  *count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!select(image.At(x, y), x, y)) continue;
      sum += Eigen::Vector2d(x + 0.5, y + 0.5);
      ++*count;
    }
  }
  return *count > 0 ? Eigen::Vector2d(sum / *count) : sum;
}

/// Writes the image to $JOINTSIM_TEST_IMAGES/<name>.png when that variable is set: a way to
/// look at what a test saw.
inline void MaybeSave(const Image& image, const std::string& name) {
  const char* dir = std::getenv("JOINTSIM_TEST_IMAGES");
  if (dir == nullptr || *dir == '\0') return;
  std::string scratch;
  WritePng(std::filesystem::path(dir) / (name + ".png"), image, &scratch);
}

/// True when every channel is within tolerance.
inline bool Near(Rgba a, Rgba b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

}  // namespace jointsim::sim::render_scenes
