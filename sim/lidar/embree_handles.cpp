#include "sim/lidar/embree_handles.h"

#include <stdexcept>

namespace jointsim::sim::lidar_detail {

EmbreeDevice::EmbreeDevice() {
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) {
    throw std::runtime_error("Embree: cannot create a device (error " +
                             std::to_string(rtcGetDeviceError(nullptr)) + ")");
  }
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::OnError, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::OnError(void* user, RTCError code, const char* message) {
  auto* self = static_cast<EmbreeDevice*>(user);
  if (self->first_error_.empty()) {
    self->first_error_ = "error " + std::to_string(static_cast<int>(code)) + ": " +
                         (message != nullptr ? message : "");
  }
}

ScenePtr EmbreeDevice::NewScene(RTCBuildQuality quality, RTCSceneFlags flags) const {
  ScenePtr scene(rtcNewScene(device_));
  Check("rtcNewScene");
  rtcSetSceneBuildQuality(scene.get(), quality);
  rtcSetSceneFlags(scene.get(), flags);
  return scene;
}

GeometryPtr EmbreeDevice::NewGeometry(RTCGeometryType type) const {
  GeometryPtr geometry(rtcNewGeometry(device_, type));
  Check("rtcNewGeometry");
  return geometry;
}

void EmbreeDevice::Check(const char* what) const {
  if (first_error_.empty()) return;
  throw std::runtime_error(std::string("Embree: ") + what + ": " + first_error_);
}

}  // namespace jointsim::sim::lidar_detail
