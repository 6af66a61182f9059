#pragma once
// Cameras of the two views as plain matrices (OpenGL conventions: the camera looks down its -z,
// clip space in [-1, 1]), and the projection of a world point to a pixel of the image — the
// same arithmetic the GPU does, so tests can say where a thing must appear.

#include <Eigen/Core>
#include <optional>

#include "core/pose2.h"
#include "sim/render/render_config.h"

namespace jointsim::sim {

struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        ///< T_camera_world
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  ///< camera -> clip
  /// Where the light and fog are measured from: the eye (the orthographic view's eye is high
  /// above the ground, so everything is seen from straight above).
  Eigen::Vector3d eye_world = Eigen::Vector3d::Zero();
  int width_px = 1;
  int height_px = 1;
  bool orthographic = false;
  Eigen::Matrix4d view_projection() const { return projection * view; }
};

/// Pixel coordinates: x to the right and y down from the image's top-left corner; pixel
/// (i, j) covers [i, i + 1) x [j, j + 1), so its centre is (i + 0.5, j + 0.5).
struct PixelPoint {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double depth = 0.0;  ///< window depth in [0, 1] (0 at the near plane)
};

/// A world point's pixel, or nothing when it lies behind the eye or outside the near/far
/// range. Points outside the image still get their (off-image) pixel.
std::optional<PixelPoint> ProjectToPixel(const Camera& camera, const Eigen::Vector3d& p_world);

/// False when a sphere lies wholly outside the camera's view volume (its six clip planes); true
/// when it may be seen. For skipping vehicles off the image before the GPU transforms them.
bool SphereMayBeVisible(const Camera& camera, const Eigen::Vector3d& centre_world, double radius_m);

/// The 4x4 homogeneous matrix of a planar pose (rotation about z, translation in the plane).
Eigen::Matrix4d PlanarTransform(const core::Pose2& T);

/// A right-handed look-at view matrix (gluLookAt).
Eigen::Matrix4d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up);
/// glm::perspective: vertical field of view, aspect = width / height.
Eigen::Matrix4d Perspective(double fov_y_rad, double aspect, double near_m, double far_m);
/// glOrtho.
Eigen::Matrix4d Orthographic(double left, double right, double bottom, double top, double near_m,
                             double far_m);

/// Top-down, the ego's heading up in the image and its left to the left; the image centre is
/// config.centre_ahead_m ahead of the ego; each pixel covers metres_per_pixel on the ground.
Camera BevCamera(const core::Pose2& T_world_ego, const BevViewConfig& config, int width_px,
                 int height_px);

/// Behind and above the ego, looking at a point ahead of it, world z up.
Camera ChaseCamera(const core::Pose2& T_world_ego, const ChaseViewConfig& config, int width_px,
                   int height_px);

}  // namespace jointsim::sim
