#pragma once
// A rectangle in the plane: a vehicle's footprint in bird's-eye view.

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace jointsim::core {

struct OrientedBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;   ///< direction of the length axis (the vehicle's heading)
  double length_m = 4.5;  ///< along yaw
  double width_m = 1.8;   ///< across yaw

  Eigen::Vector2d axis() const { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
  Eigen::Vector2d normal() const { return {-std::sin(yaw_rad), std::cos(yaw_rad)}; }

  /// Corners counter-clockwise: rear-right, front-right, front-left, rear-left.
  /// Indices kFrontRight and kFrontLeft are the front corners.
  static constexpr int kRearRight = 0, kFrontRight = 1, kFrontLeft = 2, kRearLeft = 3;
  std::array<Eigen::Vector2d, 4> Corners() const {
    const Eigen::Vector2d l = 0.5 * length_m * axis();
    const Eigen::Vector2d w = 0.5 * width_m * normal();
    return {centre - l - w, centre + l - w, centre + l + w, centre - l + w};
  }
  double area() const { return length_m * width_m; }
  /// True when the point lies in the box (its outline included).
  bool Contains(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - centre;
    return std::abs(d.dot(axis())) <= 0.5 * length_m && std::abs(d.dot(normal())) <= 0.5 * width_m;
  }
};

/// True when two boxes overlap (separating-axis test on the four edge normals); touching
/// counts as overlapping.
bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b);

/// The least distance between two boxes' outlines; 0 when they overlap.
double BoxDistance(const OrientedBox& a, const OrientedBox& b);

}  // namespace jointsim::core
