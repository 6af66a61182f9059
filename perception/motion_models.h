#pragma once
// The three motion models of the tracker's IMM (imm.h), each an extended Kalman filter over one
// common state [x, y, yaw, v, yaw rate, a] in the ego frame (v the speed over the ground along
// yaw, a its rate of change), so that the IMM can mix the models' estimates:
//   CV   constant velocity: yaw rate and acceleration are zero (set so by the prediction);
//   CTRV constant turn rate and velocity: acceleration zero;
//   CA   constant (longitudinal) acceleration: yaw rate zero.
// Why EKF and not UKF: the measurement (box centre and yaw) is linear in the state, so only the
// prediction is non-linear, and its Jacobians are short closed forms; three models per track at
// 20 Hz then cost three 6x6 products instead of three sets of 17 sigma points.
// Process noise is the discretised white-noise input of each model (Bar-Shalom, Li and
// Kirubarajan 2001, sec. 6.2: Q = G q G^T).

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace jointsim::perception {

using MotionState = Eigen::Matrix<double, 6, 1>;
using MotionCovariance = Eigen::Matrix<double, 6, 6>;

enum MotionIndex { kX = 0, kY = 1, kYaw = 2, kSpeed = 3, kYawRate = 4, kAccel = 5 };

enum class MotionModel : int { kCv = 0, kCtrv = 1, kCa = 2 };
inline constexpr int kMotionModelCount = 3;
inline constexpr std::array<MotionModel, kMotionModelCount> kMotionModels = {
    MotionModel::kCv, MotionModel::kCtrv, MotionModel::kCa};
inline constexpr std::array<std::string_view, kMotionModelCount> kMotionModelNames = {"cv", "ctrv",
                                                                                      "ca"};

struct MotionNoiseConfig {
  double cv_accel_noise_mps2 = 0.3;  ///< CV: std of the white acceleration (speed drift): small,
                                     ///< so that a parked car's speed stays below 0.1 m/s
  double cv_yaw_rate_noise_radps = 0.05;     ///< CV and CA: std of the white yaw rate (lane drift)
  double ctrv_accel_noise_mps2 = 1.0;        ///< CTRV: std of the white acceleration
  double ctrv_yaw_accel_noise_radps2 = 1.0;  ///< CTRV: std of the white yaw acceleration (a
                                             ///< junction turn builds 0.5 rad/s in ~1 s)
  double ca_jerk_noise_mps3 = 8.0;  ///< CA: std of the white jerk (braking builds 4 m/s^2 within
                                    ///< half a second)
};

/// A Gaussian over the common state: one model's estimate, or the IMM's combination.
struct GaussianState {
  MotionState x = MotionState::Zero();
  MotionCovariance P = MotionCovariance::Identity();
};

/// The model's noise-free motion over dt.
MotionState PredictMotion(MotionModel model, const MotionState& x, double dt_s);

/// d PredictMotion / d x at x.
MotionCovariance MotionJacobian(MotionModel model, const MotionState& x, double dt_s);

/// The model's process noise over dt at x, G q G^T.
MotionCovariance ProcessNoise(MotionModel model, const MotionState& x,
                              const MotionNoiseConfig& noise, double dt_s);

/// EKF prediction: x = f(x), P = F P F^T + Q.
void EkfPredict(MotionModel model, const MotionNoiseConfig& noise, double dt_s,
                GaussianState& state);

/// A pose measurement of the state: box centre, and the box yaw when use_yaw (already aligned
/// with the state's yaw modulo pi by the caller).
struct PoseMeasurement {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  bool use_yaw = false;
  double position_std_m = 0.2;
  double yaw_std_rad = 0.1;
};

/// The innovation of a measurement against a state: residual (yaw wrapped) and its covariance
/// S = H P H^T + R, for the first `rows` components (2: position; 3: and yaw).
struct Innovation {
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  int rows = 2;
  double MahalanobisSquared() const;  ///< r^T S^-1 r over the used rows
  double LogLikelihood() const;       ///< log N(r; 0, S) over the used rows
};
Innovation PoseInnovation(const GaussianState& state, const PoseMeasurement& z);

/// Kalman update with the pose (linear measurement, Joseph form); returns the innovation it
/// used, whose LogLikelihood is the model's likelihood for the IMM.
Innovation KalmanUpdatePose(const PoseMeasurement& z, GaussianState& state);

/// Kalman update with a measured speed along the state's heading (H selects v; the speed's
/// innovation variance S = P_vv + std^2); returns log N(residual; 0, S), the model's
/// likelihood for the IMM.
double KalmanUpdateSpeed(double speed_mps, double std_mps, GaussianState& state);

/// The speed's innovation variance P_vv + std^2.
inline double SpeedInnovationVariance(const GaussianState& state, double std_mps) {
  return state.P(kSpeed, kSpeed) + std_mps * std_mps;
}

/// Turns the heading around (yaw + pi, speed and acceleration negated): the same motion.
void FlipHeading(GaussianState& state);

}  // namespace jointsim::perception
