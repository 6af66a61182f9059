#pragma once
// Unscented Kalman filter with the constant turn rate and velocity (CTRV) model, one per track
// (paper, "UKF-GNN Framework"). State [x, y, yaw, v, yaw rate] in the ego frame; v is the speed
// over the ground along yaw. The prediction uses augmented sigma points (longitudinal and yaw
// accelerations as noise); the measurement (box centre and yaw) is linear in the state, so the
// update is the Kalman update, which the unscented update reproduces exactly for linear h.

#include <Eigen/Core>

namespace jointsim::perception {

using CtrvState = Eigen::Matrix<double, 5, 1>;
using CtrvCovariance = Eigen::Matrix<double, 5, 5>;

enum CtrvIndex { kX = 0, kY = 1, kYaw = 2, kSpeed = 3, kYawRate = 4 };

struct UkfConfig {
  double accel_noise_mps2 = 2.0;  ///< std of the longitudinal acceleration (white): town traffic
                                  ///< brakes and pulls away at up to 3-4 m/s^2
  double yaw_accel_noise_radps2 = 1.0;  ///< std of the yaw acceleration (white): a junction
                                        ///< turn builds 0.5 rad/s within about a second
  double lambda = 0.0;  ///< sigma-point spread; 0 keeps every weight positive (P stays PSD)
};

struct CtrvFilter {
  CtrvState x = CtrvState::Zero();
  CtrvCovariance P = CtrvCovariance::Identity();
};

/// The CTRV motion over dt with accelerations nu_a (m/s^2) and nu_yaw (rad/s^2) held constant.
CtrvState CtrvProcess(const CtrvState& x, double nu_a, double nu_yaw, double dt_s);

/// Unscented prediction over dt.
void UkfPredict(CtrvFilter& filter, const UkfConfig& config, double dt_s);

/// Kalman update with a measured position (and yaw, when use_yaw): innovation yaw wrapped.
/// Joseph form keeps P symmetric positive definite.
void UkfUpdatePose(CtrvFilter& filter, const Eigen::Vector2d& position_m, double yaw_rad,
                   bool use_yaw, double position_std_m, double yaw_std_rad);

/// Turns the heading around (yaw + pi, speed negated): the same motion, described the other way.
void FlipHeading(CtrvFilter& filter);

}  // namespace jointsim::perception
