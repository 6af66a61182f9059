#include "perception/ukf_ctrv.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "core/pose2.h"

namespace jointsim::perception {

CtrvState CtrvProcess(const CtrvState& x, double nu_a, double nu_yaw, double dt_s) {
  const double yaw = x(kYaw), v = x(kSpeed), w = x(kYawRate);
  const double dt2 = 0.5 * dt_s * dt_s;
  CtrvState out = x;
  if (std::abs(w) > 1e-4) {
    out(kX) += v / w * (std::sin(yaw + w * dt_s) - std::sin(yaw));
    out(kY) += v / w * (std::cos(yaw) - std::cos(yaw + w * dt_s));
  } else {
    out(kX) += v * std::cos(yaw) * dt_s;
    out(kY) += v * std::sin(yaw) * dt_s;
  }
  out(kX) += dt2 * std::cos(yaw) * nu_a;
  out(kY) += dt2 * std::sin(yaw) * nu_a;
  out(kYaw) = core::WrapAngle(yaw + w * dt_s + dt2 * nu_yaw);
  out(kSpeed) = v + dt_s * nu_a;
  out(kYawRate) = w + dt_s * nu_yaw;
  return out;
}

void UkfPredict(CtrvFilter& filter, const UkfConfig& config, double dt_s) {
  constexpr int kN = 7;  // state + two noise terms
  Eigen::Matrix<double, kN, 1> x_aug = Eigen::Matrix<double, kN, 1>::Zero();
  x_aug.head<5>() = filter.x;
  Eigen::Matrix<double, kN, kN> P_aug = Eigen::Matrix<double, kN, kN>::Zero();
  P_aug.topLeftCorner<5, 5>() = filter.P;
  P_aug(5, 5) = config.accel_noise_mps2 * config.accel_noise_mps2;
  P_aug(6, 6) = config.yaw_accel_noise_radps2 * config.yaw_accel_noise_radps2;
  const Eigen::Matrix<double, kN, kN> L = P_aug.llt().matrixL();
  const double spread = std::sqrt(config.lambda + kN);

  // Sigma points through the process; yaw kept continuous around the centre point.
  Eigen::Matrix<double, 5, 2 * kN + 1> X;
  for (int i = 0; i < 2 * kN + 1; ++i) {
    Eigen::Matrix<double, kN, 1> s = x_aug;
    if (i > 0) s += (i <= kN ? 1.0 : -1.0) * spread * L.col((i - 1) % kN);
    X.col(i) = CtrvProcess(s.head<5>(), s(5), s(6), dt_s);
  }
  const double w0 = config.lambda / (config.lambda + kN);
  const double wi = 0.5 / (config.lambda + kN);
  const double yaw0 = X(kYaw, 0);
  CtrvState mean = CtrvState::Zero();
  for (int i = 0; i < 2 * kN + 1; ++i) {
    X(kYaw, i) = yaw0 + core::WrapAngle(X(kYaw, i) - yaw0);
    mean += (i == 0 ? w0 : wi) * X.col(i);
  }
  CtrvCovariance P = CtrvCovariance::Zero();
  for (int i = 0; i < 2 * kN + 1; ++i) {
    const CtrvState d = X.col(i) - mean;
    P += (i == 0 ? w0 : wi) * d * d.transpose();
  }
  mean(kYaw) = core::WrapAngle(mean(kYaw));
  filter.x = mean;
  filter.P = 0.5 * (P + P.transpose());
}

namespace {

// Kalman update for the first M rows of z = [x, y, yaw] (fixed sizes: no allocation).
template <int M>
void UpdateRows(CtrvFilter& filter, const Eigen::Vector3d& innovation, const Eigen::Vector3d& r) {
  Eigen::Matrix<double, M, 5> H = Eigen::Matrix<double, M, 5>::Zero();
  for (int row = 0; row < M; ++row) H(row, row) = 1.0;  // x, y, yaw are state 0, 1, 2
  const Eigen::Matrix<double, M, M> R = r.head<M>().asDiagonal();
  const Eigen::Matrix<double, M, M> S = H * filter.P * H.transpose() + R;
  const Eigen::Matrix<double, 5, M> K = filter.P * H.transpose() * S.inverse();
  filter.x += K * innovation.head<M>();
  filter.x(kYaw) = core::WrapAngle(filter.x(kYaw));
  const CtrvCovariance I_KH = CtrvCovariance::Identity() - K * H;
  const CtrvCovariance P = I_KH * filter.P * I_KH.transpose() + K * R * K.transpose();
  filter.P = 0.5 * (P + P.transpose());
}

}  // namespace

void UkfUpdatePose(CtrvFilter& filter, const Eigen::Vector2d& position_m, double yaw_rad,
                   bool use_yaw, double position_std_m, double yaw_std_rad) {
  const Eigen::Vector3d innovation(position_m.x() - filter.x(kX), position_m.y() - filter.x(kY),
                                   core::WrapAngle(yaw_rad - filter.x(kYaw)));
  const Eigen::Vector3d r(position_std_m * position_std_m, position_std_m * position_std_m,
                          yaw_std_rad * yaw_std_rad);
  if (use_yaw) {
    UpdateRows<3>(filter, innovation, r);
  } else {
    UpdateRows<2>(filter, innovation, r);
  }
}

void FlipHeading(CtrvFilter& filter) {
  filter.x(kYaw) = core::WrapAngle(filter.x(kYaw) + core::kPi);
  filter.x(kSpeed) = -filter.x(kSpeed);
  // Jacobian diag(1, 1, 1, -1, 1): the speed's covariances change sign.
  filter.P.row(kSpeed) *= -1.0;
  filter.P.col(kSpeed) *= -1.0;
}

}  // namespace jointsim::perception
