#include "core/pose2.h"

namespace jointsim::core {

double WrapAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& p_b) const {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  return {x_m + c * p_b.x() - s * p_b.y(), y_m + s * p_b.x() + c * p_b.y()};
}

Pose2 Pose2::operator*(const Pose2& T_b_c) const {
  const Eigen::Vector2d t = (*this) * T_b_c.translation();
  return {t.x(), t.y(), WrapAngle(yaw_rad + T_b_c.yaw_rad)};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  return {-(c * x_m + s * y_m), s * x_m - c * y_m, WrapAngle(-yaw_rad)};
}

}  // namespace jointsim::core
