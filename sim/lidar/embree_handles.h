#pragma once
// Private to sim/lidar: Embree 3 handles behind RAII wrappers. The device records Embree's
// errors (its callback must not throw through C code); Check() turns them into exceptions at
// set-up, where errors belong.

#include <embree3/rtcore.h>
#include <xmmintrin.h>

#include <memory>
#include <string>

namespace jointsim::sim::lidar_detail {

struct SceneReleaser {
  void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
};
struct GeometryReleaser {
  void operator()(RTCGeometry geometry) const { rtcReleaseGeometry(geometry); }
};
using ScenePtr = std::unique_ptr<RTCSceneTy, SceneReleaser>;
using GeometryPtr = std::unique_ptr<RTCGeometryTy, GeometryReleaser>;

/// Embree's advice: flush denormals to zero (FTZ and DAZ) in threads that build or trace. The
/// previous state comes back at scope exit, so code that later runs on the same (pool) thread
/// sees the floating-point environment it expects.
class ScopedFlushToZero {
 public:
  ScopedFlushToZero() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040); }
  ~ScopedFlushToZero() { _mm_setcsr(saved_); }
  ScopedFlushToZero(const ScopedFlushToZero&) = delete;
  ScopedFlushToZero& operator=(const ScopedFlushToZero&) = delete;

 private:
  unsigned saved_;
};

class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  ScenePtr NewScene(RTCBuildQuality quality, RTCSceneFlags flags) const;
  GeometryPtr NewGeometry(RTCGeometryType type) const;
  /// Throws std::runtime_error "Embree: <what>: <message>" if Embree reported an error since
  /// the last check.
  void Check(const char* what) const;

 private:
  static void OnError(void* user, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  std::string first_error_;
};

}  // namespace jointsim::sim::lidar_detail
