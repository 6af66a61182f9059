#include "sim/render/camera.h"

#include <Eigen/Geometry>
#include <cmath>

namespace jointsim::sim {
namespace {

constexpr double kBevEyeHeightM = 500.0;  // above everything a town holds
constexpr double kChaseNearM = 0.5;
constexpr double kChaseFarM = 600.0;

}  // namespace

std::optional<PixelPoint> ProjectToPixel(const Camera& camera, const Eigen::Vector3d& p_world) {
  const Eigen::Vector4d clip = camera.view_projection() * p_world.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;  // behind the eye
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1.0 || ndc.z() > 1.0) return std::nullopt;
  PixelPoint p;
  p.pixel.x() = 0.5 * (ndc.x() + 1.0) * camera.width_px;
  p.pixel.y() = 0.5 * (1.0 - ndc.y()) * camera.height_px;  // image rows run downwards
  p.depth = 0.5 * (ndc.z() + 1.0);
  return p;
}

bool SphereMayBeVisible(const Camera& camera, const Eigen::Vector3d& centre_world,
                        double radius_m) {
  // Gribb and Hartmann: the clip planes are row 3 plus or minus rows 0, 1, 2 of the matrix.
  const Eigen::Matrix4d m = camera.view_projection();
  const Eigen::Vector4d p = centre_world.homogeneous();
  for (int row = 0; row < 3; ++row) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector4d plane = m.row(3).transpose() + sign * m.row(row).transpose();
      const double distance = plane.dot(p) / plane.head<3>().norm();
      if (distance < -radius_m) return false;
    }
  }
  return true;
}

Eigen::Matrix4d PlanarTransform(const core::Pose2& T) {
  const double c = std::cos(T.yaw_rad), s = std::sin(T.yaw_rad);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = c;
  m(0, 1) = -s;
  m(1, 0) = s;
  m(1, 1) = c;
  m(0, 3) = T.x_m;
  m(1, 3) = T.y_m;
  return m;
}

Eigen::Matrix4d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Perspective(double fov_y_rad, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(0.5 * fov_y_rad);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d Orthographic(double left, double right, double bottom, double top, double near_m,
                             double far_m) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (right - left);
  m(1, 1) = 2.0 / (top - bottom);
  m(2, 2) = -2.0 / (far_m - near_m);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

Camera BevCamera(const core::Pose2& T_world_ego, const BevViewConfig& config, int width_px,
                 int height_px) {
  const Eigen::Vector2d forward = T_world_ego.heading();
  const Eigen::Vector2d centre = T_world_ego.translation() + config.centre_ahead_m * forward;
  Camera camera;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.orthographic = true;
  camera.eye_world = {centre.x(), centre.y(), kBevEyeHeightM};
  // Looking straight down with the ego's heading as "up" in the image.
  camera.view =
      LookAt(camera.eye_world, {centre.x(), centre.y(), 0.0}, {forward.x(), forward.y(), 0.0});
  const double half_w = 0.5 * width_px * config.metres_per_pixel;
  const double half_h = 0.5 * height_px * config.metres_per_pixel;
  camera.projection = Orthographic(-half_w, half_w, -half_h, half_h, 1.0, 2.0 * kBevEyeHeightM);
  return camera;
}

Camera ChaseCamera(const core::Pose2& T_world_ego, const ChaseViewConfig& config, int width_px,
                   int height_px) {
  const Eigen::Vector2d forward = T_world_ego.heading();
  const Eigen::Vector2d p = T_world_ego.translation();
  const Eigen::Vector2d eye_xy = p - config.distance_m * forward;
  const Eigen::Vector2d target_xy = p + config.look_ahead_m * forward;
  Camera camera;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.eye_world = {eye_xy.x(), eye_xy.y(), config.height_m};
  camera.view = LookAt(camera.eye_world, {target_xy.x(), target_xy.y(), config.look_height_m},
                       Eigen::Vector3d::UnitZ());
  camera.projection =
      Perspective(config.fov_deg * core::kPi / 180.0, static_cast<double>(width_px) / height_px,
                  kChaseNearM, kChaseFarM);
  return camera;
}

}  // namespace jointsim::sim
