#pragma once
// The world as the lidar sees it: one Embree scene with the town's static meshes (built once,
// instanced with the identity) and one instance per vehicle of its model's prototype scene,
// moved every tick. An instance id resolves to the actor and semantic class it stands for.
// A motion-blurred scene gives each vehicle instance two time steps - its pose at the start and
// at the end of the lidar's revolution - and Embree moves it in between by the ray's time.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "sim/lidar/materials.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_mesh.h"
#include "sim/vehicle/vehicle_model.h"

struct RTCSceneTy;  // Embree's scene handle type (embree3/rtcore_scene.h)

namespace jointsim::sim {

/// The meshes of all models, in the table's order. Throws as LoadVehicleMesh does.
std::vector<VehicleMesh> LoadVehicleMeshes(const std::vector<VehicleModel>& models);

class LidarScene {
 public:
  /// What a top-level instance stands for. Static geometry has actor_id -1 and takes its class
  /// from the hit geometry; a vehicle has its actor id, class kVehicle and its yaw (to turn the
  /// object-space normals Embree reports into the world frame): at the revolution's end, and
  /// for a motion-blurred scene how it changes over the revolution.
  struct InstanceLabel {
    int32_t actor_id = -1;
    SemanticClass semantic = SemanticClass::kNone;
    float cos_yaw = 1.0f;
    float sin_yaw = 0.0f;
    float yaw_start_rad = 0.0f;        ///< at ray time 0 (motion blur only)
    float yaw_change_rad = 0.0f;       ///< from ray time 0 to 1, in (-pi, pi] (motion blur only)
    int32_t prototype = -1;            ///< vehicles: the model's prototype (its face parts)
    float paint_reflectivity = 0.55f;  ///< vehicles: their paint's (the table's silver until set)
  };

  /// Commits the town's non-empty meshes (world frame) once, and one prototype scene per
  /// vehicle mesh (body frame, matched to models by name). Throws std::runtime_error on an
  /// Embree error. `motion_blur`: vehicles move during the revolution (SetVehicleMotion).
  /// `reflectivity`: each surface class's (materials.h), baked into the static geometry and the
  /// vehicle parts here and used for the paints by SetVehiclePaint.
  LidarScene(const Town& town, const std::vector<VehicleMesh>& prototypes, bool motion_blur = false,
             const ReflectivityTable& reflectivity = {});
  ~LidarScene();
  LidarScene(const LidarScene&) = delete;
  LidarScene& operator=(const LidarScene&) = delete;

  /// Places (first call: adds) the actor's vehicle; the body frame's origin is the footprint
  /// centre on the ground. Takes effect at the next Commit(). Throws std::invalid_argument for a
  /// negative actor id or a model without a prototype (set-up errors: the first call per actor
  /// is where they show).
  void SetVehiclePose(int actor_id, const core::Pose2& T_world_vehicle, const VehicleModel& model) {
    SetVehicleMotion(actor_id, T_world_vehicle, T_world_vehicle, model);
  }
  /// As SetVehiclePose, for a vehicle at T_start when the revolution starts (ray time 0) and at
  /// T_end when it ends (time 1); Embree interpolates the yaw by slerp and the position linearly
  /// (the chord of a 50 ms arc: millimetres). A scene without motion blur places it at T_end.
  void SetVehicleMotion(int actor_id, const core::Pose2& T_start, const core::Pose2& T_end,
                        const VehicleModel& model);
  /// The actor's paint (materials.h), its reflectivity from the scene's table; a vehicle keeps
  /// silver until this is called.
  void SetVehiclePaint(int actor_id, PaintColour paint);
  /// Leaves the actor's vehicle out of the next commits (no ray can reach it) until its next
  /// SetVehicleMotion; nothing for an actor not placed yet.
  void HideVehicle(int actor_id);
  /// Rebuilds the top level over the moved instances (the static and prototype BVHs stay).
  void Commit();

  size_t vehicle_count() const { return vehicle_count_; }
  bool motion_blur() const { return motion_blur_; }
  size_t static_triangle_count() const { return static_triangle_count_; }

  // For the scan (sim/lidar):
  RTCSceneTy* rtc_scene() const;
  const InstanceLabel& label(unsigned instance_id) const { return labels_[instance_id]; }
  /// The class of a hit on the static instance, by geometry id inside the static scene.
  SemanticClass static_semantic(unsigned geometry_id) const {
    return static_semantic_[geometry_id];
  }
  /// The reflectivity of a hit (materials.h): the static geometry's class, or the vehicle
  /// face's part (primitive id in its prototype) with the vehicle's paint.
  float Reflectivity(const InstanceLabel& label, unsigned geometry_id,
                     unsigned primitive_id) const {
    if (label.actor_id < 0) return static_reflectivity_[geometry_id];
    const std::vector<float>& parts = part_reflectivity_[static_cast<size_t>(label.prototype)];
    const float part = primitive_id < parts.size() ? parts[primitive_id] : -1.0f;
    return part < 0.0f ? label.paint_reflectivity : part;
  }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<InstanceLabel> labels_;           ///< by top-level instance id
  std::vector<SemanticClass> static_semantic_;  ///< by geometry id in the static scene
  std::vector<float> static_reflectivity_;      ///< by geometry id in the static scene
  /// By prototype, per face: the part's reflectivity, or -1 for paint (the vehicle's own).
  std::vector<std::vector<float>> part_reflectivity_;
  size_t vehicle_count_ = 0;
  size_t static_triangle_count_ = 0;
  bool motion_blur_ = false;
  ReflectivityTable reflectivity_;
};

}  // namespace jointsim::sim
