#include "sim/lidar/lidar_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "sim/lidar/embree_handles.h"

namespace jointsim::sim {

using lidar_detail::EmbreeDevice;
using lidar_detail::GeometryPtr;
using lidar_detail::ScenePtr;

namespace {

constexpr unsigned kStaticInstanceId = 0;  // vehicles are 1 + actor id

// A committed triangle geometry from a vertex and index list.
GeometryPtr MakeTriangles(const EmbreeDevice& device, const std::vector<Eigen::Vector3f>& vertices,
                          const std::vector<std::array<uint32_t, 3>>& triangles,
                          const std::string& what) {
  for (const auto& t : triangles) {
    for (const uint32_t v : t) {
      if (v >= vertices.size()) throw std::runtime_error(what + ": vertex index out of range");
    }
  }
  GeometryPtr geometry = device.NewGeometry(RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        vertices.size()));
  auto* i = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_INDEX, 0,
                                                           RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                                                           triangles.size()));
  device.Check(what.c_str());
  for (size_t k = 0; k < vertices.size(); ++k)
    std::memcpy(v + 3 * k, vertices[k].data(), 3 * sizeof(float));
  for (size_t k = 0; k < triangles.size(); ++k)
    std::memcpy(i + 3 * k, triangles[k].data(), 3 * sizeof(uint32_t));
  rtcCommitGeometry(geometry.get());
  device.Check(what.c_str());
  return geometry;
}

// Embree's 3x4 column-major affine matrix of a planar pose.
void SetPlanarTransform(RTCGeometry instance, const core::Pose2& T) {
  const float c = static_cast<float>(std::cos(T.yaw_rad));
  const float s = static_cast<float>(std::sin(T.yaw_rad));
  const float xfm[12] = {c,
                         s,
                         0.0f,
                         -s,
                         c,
                         0.0f,
                         0.0f,
                         0.0f,
                         1.0f,
                         static_cast<float>(T.x_m),
                         static_cast<float>(T.y_m),
                         0.0f};
  rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  rtcCommitGeometry(instance);
}

// The two time steps of a motion-blurred instance as quaternion decompositions, so that Embree
// slerps the yaw rather than blending matrices (which would shrink the car mid-turn). The end
// yaw is unwrapped to the start's side so the slerp takes the short way through +-pi.
void SetPlanarMotion(RTCGeometry instance, const core::Pose2& T_start, const core::Pose2& T_end) {
  const double yaw_end = T_start.yaw_rad + core::WrapAngle(T_end.yaw_rad - T_start.yaw_rad);
  const core::Pose2 steps[2] = {T_start, {T_end.x_m, T_end.y_m, yaw_end}};
  for (unsigned k = 0; k < 2; ++k) {
    RTCQuaternionDecomposition qd;
    rtcInitQuaternionDecomposition(&qd);
    rtcQuaternionDecompositionSetQuaternion(
        &qd, static_cast<float>(std::cos(0.5 * steps[k].yaw_rad)), 0.0f, 0.0f,
        static_cast<float>(std::sin(0.5 * steps[k].yaw_rad)));
    rtcQuaternionDecompositionSetTranslation(&qd, static_cast<float>(steps[k].x_m),
                                             static_cast<float>(steps[k].y_m), 0.0f);
    rtcSetGeometryTransformQuaternion(instance, k, &qd);
  }
  rtcCommitGeometry(instance);
}

}  // namespace

struct LidarScene::Impl {
  struct Prototype {
    std::string name;
    ScenePtr scene;
  };
  struct Vehicle {
    GeometryPtr instance;  ///< null until the actor's first pose
    int prototype = -1;
    bool hidden = false;  ///< disabled: out of the top level's build (HideVehicle)
  };
  EmbreeDevice device;
  ScenePtr static_scene;
  std::vector<Prototype> prototypes;
  ScenePtr top;
  GeometryPtr static_instance;
  std::vector<Vehicle> vehicles;  ///< by actor id

  int FindPrototype(const std::string& name) const {
    for (size_t k = 0; k < prototypes.size(); ++k) {
      if (prototypes[k].name == name) return static_cast<int>(k);
    }
    return -1;
  }
};

std::vector<VehicleMesh> LoadVehicleMeshes(const std::vector<VehicleModel>& models) {
  std::vector<VehicleMesh> meshes;
  for (const VehicleModel& m : models) meshes.push_back(LoadVehicleMesh(VehicleMeshPath(m.name)));
  return meshes;
}

LidarScene::LidarScene(const Town& town, const std::vector<VehicleMesh>& prototypes,
                       bool motion_blur, const ReflectivityTable& reflectivity)
    : impl_(std::make_unique<Impl>()), motion_blur_(motion_blur), reflectivity_(reflectivity) {
  const lidar_detail::ScopedFlushToZero ftz;
  Impl& d = *impl_;
  // Static town: medium quality (Embree's builds are deterministic below RTC_BUILD_QUALITY_HIGH).
  d.static_scene = d.device.NewScene(RTC_BUILD_QUALITY_MEDIUM, RTC_SCENE_FLAG_NONE);
  for (const TriangleMesh& mesh : town.meshes) {
    if (mesh.triangles.empty()) continue;
    GeometryPtr g = MakeTriangles(d.device, mesh.vertices, mesh.triangles,
                                  std::string("town mesh ") + SemanticClassName(mesh.semantic));
    const unsigned id = rtcAttachGeometry(d.static_scene.get(), g.get());
    if (id >= static_semantic_.size()) static_semantic_.resize(id + 1, SemanticClass::kNone);
    static_semantic_[id] = mesh.semantic;
    if (id >= static_reflectivity_.size()) static_reflectivity_.resize(id + 1, 0.0f);
    static_reflectivity_[id] = static_cast<float>(StaticReflectivity(reflectivity_, mesh.semantic));
    static_triangle_count_ += mesh.triangles.size();
  }
  rtcCommitScene(d.static_scene.get());
  d.device.Check("committing the town");

  for (const VehicleMesh& mesh : prototypes) {
    ScenePtr scene = d.device.NewScene(RTC_BUILD_QUALITY_MEDIUM, RTC_SCENE_FLAG_NONE);
    GeometryPtr g =
        MakeTriangles(d.device, mesh.vertices, mesh.triangles, "vehicle mesh " + mesh.name);
    rtcAttachGeometry(scene.get(), g.get());
    rtcCommitScene(scene.get());
    d.device.Check(("committing vehicle mesh " + mesh.name).c_str());
    d.prototypes.push_back({mesh.name, std::move(scene)});
    std::vector<float>& parts = part_reflectivity_.emplace_back(mesh.triangles.size(), -1.0f);
    for (size_t k = 0; k < mesh.parts.size() && k < parts.size(); ++k) {
      if (mesh.parts[k] != VehiclePart::kPaint) {
        parts[k] = static_cast<float>(
            VehiclePartReflectivity(reflectivity_, mesh.parts[k], PaintColour::kSilver));
      }
    }
  }

  // Top level: instances only, rebuilt every tick (low quality: the fast build for ~50 boxes).
  d.top = d.device.NewScene(RTC_BUILD_QUALITY_LOW, RTC_SCENE_FLAG_DYNAMIC);
  d.static_instance = d.device.NewGeometry(RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(d.static_instance.get(), d.static_scene.get());
  SetPlanarTransform(d.static_instance.get(), core::Pose2{});
  rtcAttachGeometryByID(d.top.get(), d.static_instance.get(), kStaticInstanceId);
  labels_.resize(1);
  labels_[kStaticInstanceId] = InstanceLabel{};
  Commit();
}

LidarScene::~LidarScene() = default;

void LidarScene::SetVehicleMotion(int actor_id, const core::Pose2& T_start,
                                  const core::Pose2& T_end, const VehicleModel& model) {
  Impl& d = *impl_;
  if (actor_id < 0)
    throw std::invalid_argument("lidar scene: negative actor id " + std::to_string(actor_id));
  const auto index = static_cast<size_t>(actor_id);
  if (index >= d.vehicles.size()) d.vehicles.resize(index + 1);
  Impl::Vehicle& v = d.vehicles[index];
  if (v.instance == nullptr || d.prototypes[static_cast<size_t>(v.prototype)].name != model.name) {
    const int prototype = d.FindPrototype(model.name);
    if (prototype < 0) {
      throw std::invalid_argument("lidar scene: no mesh for vehicle model '" + model.name + "'");
    }
    if (v.instance == nullptr) {
      v.instance = d.device.NewGeometry(RTC_GEOMETRY_TYPE_INSTANCE);
      // Motion blur: two time steps, the revolution's start and end (Embree's time range [0, 1]).
      if (motion_blur_) rtcSetGeometryTimeStepCount(v.instance.get(), 2);
      rtcAttachGeometryByID(d.top.get(), v.instance.get(),
                            kStaticInstanceId + 1 + static_cast<unsigned>(index));
      d.device.Check("adding a vehicle instance");
      ++vehicle_count_;
    }
    rtcSetGeometryInstancedScene(v.instance.get(),
                                 d.prototypes[static_cast<size_t>(prototype)].scene.get());
    v.prototype = prototype;
  }
  if (v.hidden) {
    rtcEnableGeometry(v.instance.get());
    v.hidden = false;
  }
  if (motion_blur_)
    SetPlanarMotion(v.instance.get(), T_start, T_end);
  else
    SetPlanarTransform(v.instance.get(), T_end);
  const size_t id = kStaticInstanceId + 1 + index;
  if (id >= labels_.size()) labels_.resize(id + 1);
  InstanceLabel& label = labels_[id];
  if (label.actor_id != actor_id) {  // a new vehicle: silver until SetVehiclePaint
    label.paint_reflectivity =
        static_cast<float>(PaintReflectivity(reflectivity_, PaintColour::kSilver));
  }
  label.actor_id = actor_id;
  label.semantic = SemanticClass::kVehicle;
  label.cos_yaw = static_cast<float>(std::cos(T_end.yaw_rad));
  label.sin_yaw = static_cast<float>(std::sin(T_end.yaw_rad));
  label.yaw_start_rad = static_cast<float>(T_start.yaw_rad);
  label.yaw_change_rad = static_cast<float>(core::WrapAngle(T_end.yaw_rad - T_start.yaw_rad));
  label.prototype = v.prototype;
}

void LidarScene::HideVehicle(int actor_id) {
  Impl& d = *impl_;
  if (actor_id < 0 || static_cast<size_t>(actor_id) >= d.vehicles.size()) return;
  Impl::Vehicle& v = d.vehicles[static_cast<size_t>(actor_id)];
  if (v.instance == nullptr || v.hidden) return;
  rtcDisableGeometry(v.instance.get());
  v.hidden = true;
}

void LidarScene::SetVehiclePaint(int actor_id, PaintColour paint) {
  const size_t id = kStaticInstanceId + 1 + static_cast<size_t>(std::max(0, actor_id));
  if (actor_id < 0 || id >= labels_.size() || labels_[id].actor_id != actor_id) {
    throw std::invalid_argument("lidar scene: paint for actor " + std::to_string(actor_id) +
                                ", which has no pose yet");
  }
  labels_[id].paint_reflectivity = static_cast<float>(PaintReflectivity(reflectivity_, paint));
}

void LidarScene::Commit() {
  const lidar_detail::ScopedFlushToZero ftz;
  rtcCommitScene(impl_->top.get());
}

RTCSceneTy* LidarScene::rtc_scene() const { return impl_->top.get(); }

}  // namespace jointsim::sim
