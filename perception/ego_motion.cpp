#include "perception/ego_motion.h"

#include <cmath>

namespace jointsim::perception {

core::Pose2 EgoIncrement(double speed_mps, double yaw_rate_radps, double dt_s, double lever_arm_m) {
  const double d = speed_mps * dt_s;            // eq. 2: d_ego = v_ego dt
  const double dtheta = yaw_rate_radps * dt_s;  // heading change over the frame
  core::Pose2 T_prev_curr;
  T_prev_curr.yaw_rad = dtheta;
  if (std::abs(dtheta) > 1e-9) {
    const double radius = d / dtheta;
    T_prev_curr.x_m = radius * std::sin(dtheta);
    T_prev_curr.y_m = radius * (1.0 - std::cos(dtheta));
  } else {  // the arc's limit, with the first-order term of the lateral drift
    T_prev_curr.x_m = d;
    T_prev_curr.y_m = 0.5 * d * dtheta;
  }
  if (lever_arm_m != 0.0) {  // R(dtheta) (lever, 0) - (lever, 0)
    T_prev_curr.x_m -= lever_arm_m * (1.0 - std::cos(dtheta));
    T_prev_curr.y_m += lever_arm_m * std::sin(dtheta);
  }
  return T_prev_curr;
}

void TransformState(const core::Pose2& T_curr_prev, GaussianState& filter) {
  // eq. 4: [x_t, y_t, 1]^T = R(theta, dx, dy) [x_{t-1}, y_{t-1}, 1]^T with eq. 1's matrix.
  const Eigen::Vector2d p_curr = T_curr_prev * Eigen::Vector2d(filter.x(kX), filter.x(kY));
  filter.x(kX) = p_curr.x();
  filter.x(kY) = p_curr.y();
  filter.x(kYaw) = core::WrapAngle(filter.x(kYaw) + T_curr_prev.yaw_rad);
  // P' = J P J^T with J = d(state_curr)/d(state_prev): a rotation in (x, y), identity else.
  const double c = std::cos(T_curr_prev.yaw_rad), s = std::sin(T_curr_prev.yaw_rad);
  MotionCovariance J = MotionCovariance::Identity();
  J(0, 0) = c;
  J(0, 1) = -s;
  J(1, 0) = s;
  J(1, 1) = c;
  filter.P = J * filter.P * J.transpose();
}

}  // namespace jointsim::perception

namespace jointsim::perception {

void TransformFilter(const core::Pose2& T_curr_prev, ImmFilter& filter) {
  for (GaussianState& model : filter.models) TransformState(T_curr_prev, model);
  TransformState(T_curr_prev, filter.combined);
}

}  // namespace jointsim::perception
