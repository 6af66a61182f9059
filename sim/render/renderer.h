#pragma once
// The off-screen renderer (DESIGN.md "Rendering"): an OSMesa core-profile context (llvmpipe; no
// window, no GPU), the town's meshes uploaded once, one prototype per vehicle mesh drawn with
// each vehicle's pose, and per frame the lidar points and the overlays. It reads SceneFrames
// only: nothing it does reaches the simulation.

#include <memory>
#include <vector>

#include "sim/render/camera.h"
#include "sim/render/frame_geometry.h"
#include "sim/render/image.h"
#include "sim/render/render_config.h"
#include "sim/render/scene_frame.h"
#include "sim/town/town.h"
#include "sim/vehicle/vehicle_mesh.h"

namespace jointsim::sim {

class Renderer {
 public:
  /// Creates the context and uploads the town's non-empty meshes and the vehicle meshes (matched
  /// to models by name). Throws std::runtime_error when OSMesa or OpenGL fail (or cannot give
  /// config.samples), std::invalid_argument for a size outside 16..4096.
  Renderer(const Town& town, const std::vector<VehicleMesh>& prototypes,
           const RenderConfig& config);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws a view of the frame and reads it back, overlay text included. The image is reused:
  /// it is valid until the next Draw. Throws std::invalid_argument for a vehicle whose model
  /// has no mesh.
  const Image& Draw(RenderView view, const SceneFrame& frame);

  /// The camera a view of a frame with this ego pose uses.
  Camera CameraFor(RenderView view, const core::Pose2& T_world_ego) const;
  const RenderConfig& config() const { return config_; }

 private:
  struct Impl;
  void DrawScene(RenderView view, const Camera& camera, const SceneFrame& frame);
  void DrawOverlayAndPoints(RenderView view, const Camera& camera, const SceneFrame& frame);
  void ReadBack();
  void DrawOverlays(RenderView view, const SceneFrame& frame);

  RenderConfig config_;
  std::unique_ptr<Impl> impl_;
  OverlayGeometry overlay_;
  Image image_;
};

}  // namespace jointsim::sim
