#pragma once
// Rigid transforms in the plane. A Pose2 named T_a_b maps points from frame b into frame a.

#include <Eigen/Core>
#include <cmath>

namespace jointsim::core {

constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle into (-pi, pi].
double WrapAngle(double angle_rad);

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;  ///< counter-clockwise from +x

  Eigen::Vector2d translation() const { return {x_m, y_m}; }
  Eigen::Vector2d heading() const { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

  /// p_a = T_a_b * p_b
  Eigen::Vector2d operator*(const Eigen::Vector2d& p_b) const;
  /// T_a_c = T_a_b * T_b_c
  Pose2 operator*(const Pose2& T_b_c) const;
  Pose2 inverse() const;
};

}  // namespace jointsim::core
