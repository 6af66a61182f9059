#include "perception/motion_models.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "core/pose2.h"

namespace jointsim::perception {

namespace {

constexpr double kSmallYawRate = 1e-4;  // below: the straight-line limit of the CTRV arc

// The first column of a white-noise input: position and speed driven along the heading.
using NoiseInput = Eigen::Matrix<double, 6, 1>;

}  // namespace

MotionState PredictMotion(MotionModel model, const MotionState& x, double dt_s) {
  const double yaw = x(kYaw), v = x(kSpeed), w = x(kYawRate), a = x(kAccel);
  const double c = std::cos(yaw), s = std::sin(yaw);
  MotionState out = x;
  switch (model) {
    case MotionModel::kCv:
      out(kX) += v * c * dt_s;
      out(kY) += v * s * dt_s;
      out(kYawRate) = 0.0;
      out(kAccel) = 0.0;
      break;
    case MotionModel::kCtrv:
      if (std::abs(w) > kSmallYawRate) {
        out(kX) += v / w * (std::sin(yaw + w * dt_s) - s);
        out(kY) += v / w * (c - std::cos(yaw + w * dt_s));
      } else {  // the arc's limit, with the first-order term of the bend (as the Jacobian)
        out(kX) += v * c * dt_s - 0.5 * v * s * w * dt_s * dt_s;
        out(kY) += v * s * dt_s + 0.5 * v * c * w * dt_s * dt_s;
      }
      out(kYaw) = core::WrapAngle(yaw + w * dt_s);
      out(kAccel) = 0.0;
      break;
    case MotionModel::kCa: {
      const double d = v * dt_s + 0.5 * a * dt_s * dt_s;
      out(kX) += d * c;
      out(kY) += d * s;
      out(kSpeed) = v + a * dt_s;
      out(kYawRate) = 0.0;
      break;
    }
  }
  return out;
}

MotionCovariance MotionJacobian(MotionModel model, const MotionState& x, double dt_s) {
  const double yaw = x(kYaw), v = x(kSpeed), w = x(kYawRate), a = x(kAccel);
  const double c = std::cos(yaw), s = std::sin(yaw);
  MotionCovariance F = MotionCovariance::Identity();
  switch (model) {
    case MotionModel::kCv:
      F(kX, kYaw) = -v * s * dt_s;
      F(kX, kSpeed) = c * dt_s;
      F(kY, kYaw) = v * c * dt_s;
      F(kY, kSpeed) = s * dt_s;
      F(kYawRate, kYawRate) = 0.0;
      F(kAccel, kAccel) = 0.0;
      break;
    case MotionModel::kCtrv:
      if (std::abs(w) > kSmallYawRate) {
        const double s1 = std::sin(yaw + w * dt_s), c1 = std::cos(yaw + w * dt_s);
        F(kX, kYaw) = v / w * (c1 - c);
        F(kX, kSpeed) = (s1 - s) / w;
        F(kX, kYawRate) = v / (w * w) * (s - s1) + v / w * dt_s * c1;
        F(kY, kYaw) = v / w * (s1 - s);
        F(kY, kSpeed) = (c - c1) / w;
        F(kY, kYawRate) = v / (w * w) * (c1 - c) + v / w * dt_s * s1;
      } else {  // the limit w -> 0, with the first-order term of the bend
        F(kX, kYaw) = -v * s * dt_s;
        F(kX, kSpeed) = c * dt_s;
        F(kX, kYawRate) = -0.5 * v * s * dt_s * dt_s;
        F(kY, kYaw) = v * c * dt_s;
        F(kY, kSpeed) = s * dt_s;
        F(kY, kYawRate) = 0.5 * v * c * dt_s * dt_s;
      }
      F(kYaw, kYawRate) = dt_s;
      F(kAccel, kAccel) = 0.0;
      break;
    case MotionModel::kCa: {
      const double d = v * dt_s + 0.5 * a * dt_s * dt_s;
      F(kX, kYaw) = -d * s;
      F(kX, kSpeed) = c * dt_s;
      F(kX, kAccel) = 0.5 * c * dt_s * dt_s;
      F(kY, kYaw) = d * c;
      F(kY, kSpeed) = s * dt_s;
      F(kY, kAccel) = 0.5 * s * dt_s * dt_s;
      F(kSpeed, kAccel) = dt_s;
      F(kYawRate, kYawRate) = 0.0;
      break;
    }
  }
  return F;
}

MotionCovariance ProcessNoise(MotionModel model, const MotionState& x,
                              const MotionNoiseConfig& noise, double dt_s) {
  const double c = std::cos(x(kYaw)), s = std::sin(x(kYaw));
  const double dt2 = 0.5 * dt_s * dt_s, dt3 = dt_s * dt_s * dt_s / 6.0;
  // Longitudinal input: white acceleration (CV, CTRV) or white jerk (CA), along the heading.
  NoiseInput longitudinal = NoiseInput::Zero();
  // Heading input: white yaw rate (CV, CA) or white yaw acceleration (CTRV).
  NoiseInput heading = NoiseInput::Zero();
  double q_long = 0.0, q_heading = 0.0;
  switch (model) {
    case MotionModel::kCv:
      longitudinal << dt2 * c, dt2 * s, 0.0, dt_s, 0.0, 0.0;
      heading << 0.0, 0.0, dt_s, 0.0, 0.0, 0.0;
      q_long = noise.cv_accel_noise_mps2 * noise.cv_accel_noise_mps2;
      q_heading = noise.cv_yaw_rate_noise_radps * noise.cv_yaw_rate_noise_radps;
      break;
    case MotionModel::kCtrv:
      longitudinal << dt2 * c, dt2 * s, 0.0, dt_s, 0.0, 0.0;
      heading << 0.0, 0.0, dt2, 0.0, dt_s, 0.0;
      q_long = noise.ctrv_accel_noise_mps2 * noise.ctrv_accel_noise_mps2;
      q_heading = noise.ctrv_yaw_accel_noise_radps2 * noise.ctrv_yaw_accel_noise_radps2;
      break;
    case MotionModel::kCa:
      longitudinal << dt3 * c, dt3 * s, 0.0, dt2, 0.0, dt_s;
      heading << 0.0, 0.0, dt_s, 0.0, 0.0, 0.0;
      q_long = noise.ca_jerk_noise_mps3 * noise.ca_jerk_noise_mps3;
      q_heading = noise.cv_yaw_rate_noise_radps * noise.cv_yaw_rate_noise_radps;
      break;
  }
  return q_long * longitudinal * longitudinal.transpose() +
         q_heading * heading * heading.transpose();
}

void EkfPredict(MotionModel model, const MotionNoiseConfig& noise, double dt_s,
                GaussianState& state) {
  const MotionCovariance F = MotionJacobian(model, state.x, dt_s);
  const MotionCovariance Q = ProcessNoise(model, state.x, noise, dt_s);
  state.x = PredictMotion(model, state.x, dt_s);
  const MotionCovariance P = F * state.P * F.transpose() + Q;
  state.P = 0.5 * (P + P.transpose());
}

double Innovation::MahalanobisSquared() const {
  if (rows == 3) return residual.dot(S.ldlt().solve(residual));
  const Eigen::Vector2d r = residual.head<2>();
  return r.dot(S.topLeftCorner<2, 2>().ldlt().solve(r));
}

double Innovation::LogLikelihood() const {
  const double det = rows == 3 ? S.determinant() : S.topLeftCorner<2, 2>().determinant();
  return -0.5 * (MahalanobisSquared() + std::log(det) +
                 static_cast<double>(rows) * std::log(2.0 * core::kPi));
}

Innovation PoseInnovation(const GaussianState& state, const PoseMeasurement& z) {
  Innovation in;
  in.rows = z.use_yaw ? 3 : 2;
  in.residual << z.position_m.x() - state.x(kX), z.position_m.y() - state.x(kY),
      z.use_yaw ? core::WrapAngle(z.yaw_rad - state.x(kYaw)) : 0.0;
  in.S = state.P.topLeftCorner<3, 3>();
  in.S(0, 0) += z.position_std_m * z.position_std_m;
  in.S(1, 1) += z.position_std_m * z.position_std_m;
  in.S(2, 2) += z.yaw_std_rad * z.yaw_std_rad;
  return in;
}

namespace {

// Kalman update for the first M rows of z = [x, y, yaw] (H selects state 0..M-1; fixed sizes:
// no allocation).
template <int M>
void UpdateRows(const Innovation& in, const Eigen::Vector3d& r_diag, GaussianState& state) {
  const Eigen::Matrix<double, M, M> S = in.S.topLeftCorner<M, M>();
  const Eigen::Matrix<double, 6, M> PHt = state.P.leftCols<M>();
  const Eigen::Matrix<double, 6, M> K = PHt * S.inverse();
  state.x += K * in.residual.head<M>();
  state.x(kYaw) = core::WrapAngle(state.x(kYaw));
  Eigen::Matrix<double, M, 6> H = Eigen::Matrix<double, M, 6>::Zero();
  for (int row = 0; row < M; ++row) H(row, row) = 1.0;
  const Eigen::Matrix<double, M, M> R = r_diag.head<M>().asDiagonal();
  const MotionCovariance I_KH = MotionCovariance::Identity() - K * H;
  const MotionCovariance P = I_KH * state.P * I_KH.transpose() + K * R * K.transpose();
  state.P = 0.5 * (P + P.transpose());
}

}  // namespace

Innovation KalmanUpdatePose(const PoseMeasurement& z, GaussianState& state) {
  const Innovation in = PoseInnovation(state, z);
  const Eigen::Vector3d r(z.position_std_m * z.position_std_m, z.position_std_m * z.position_std_m,
                          z.yaw_std_rad * z.yaw_std_rad);
  if (in.rows == 3) {
    UpdateRows<3>(in, r, state);
  } else {
    UpdateRows<2>(in, r, state);
  }
  return in;
}

double KalmanUpdateSpeed(double speed_mps, double std_mps, GaussianState& state) {
  const double r = std_mps * std_mps;
  const double S = SpeedInnovationVariance(state, std_mps);
  const double residual = speed_mps - state.x(kSpeed);
  const MotionState K = state.P.col(kSpeed) / S;
  state.x += K * residual;
  state.x(kYaw) = core::WrapAngle(state.x(kYaw));
  // Joseph form with H = e_v: (I - K H) P (I - K H)^T + K r K^T.
  MotionCovariance I_KH = MotionCovariance::Identity();
  I_KH.col(kSpeed) -= K;
  const MotionCovariance P = I_KH * state.P * I_KH.transpose() + r * K * K.transpose();
  state.P = 0.5 * (P + P.transpose());
  return -0.5 * (residual * residual / S + std::log(S) + std::log(2.0 * core::kPi));
}

void FlipHeading(GaussianState& state) {
  state.x(kYaw) = core::WrapAngle(state.x(kYaw) + core::kPi);
  state.x(kSpeed) = -state.x(kSpeed);
  state.x(kAccel) = -state.x(kAccel);
  // Jacobian diag(1, 1, 1, -1, 1, -1): covariances with speed or acceleration change sign.
  for (const int i : {static_cast<int>(kSpeed), static_cast<int>(kAccel)}) {
    state.P.row(i) *= -1.0;
    state.P.col(i) *= -1.0;
  }
}

}  // namespace jointsim::perception
