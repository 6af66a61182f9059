// The IMM's motion models (perception/motion_models.h): CV, CTRV and CA predictions, their
// Jacobians, process noise, and the EKF predict/update.

#include "perception/motion_models.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::perception {
namespace {

MotionState State(double x, double y, double yaw, double v, double w, double a) {
  MotionState s;
  s << x, y, yaw, v, w, a;
  return s;
}

TEST(MotionModels, CtrvFollowsTheCircleExactly) {
  // 8 m/s at 0.4 rad/s: a 20 m circle. After a quarter turn the car is at (20, 20) from (0, 0)
  // heading +x; the acceleration is dropped by the model.
  const double quarter = 0.5 * core::kPi / 0.4;
  const MotionState y =
      PredictMotion(MotionModel::kCtrv, State(0.0, 0.0, 0.0, 8.0, 0.4, 1.0), quarter);
  EXPECT_NEAR(y(kX), 20.0, 1e-9);
  EXPECT_NEAR(y(kY), 20.0, 1e-9);
  EXPECT_NEAR(y(kYaw), 0.5 * core::kPi, 1e-12);
  EXPECT_EQ(y(kSpeed), 8.0);
  EXPECT_EQ(y(kAccel), 0.0);
  // Straight-line limit.
  EXPECT_NEAR(PredictMotion(MotionModel::kCtrv, State(0, 0, 0, 8.0, 0.0, 0), 2.0)(kX), 16.0, 1e-12);
}

TEST(MotionModels, CvDrivesStraightAndDropsTurnAndAcceleration) {
  // 10 m/s at yaw 30 deg for 0.5 s: 5 m along the heading; yaw rate and acceleration set to 0.
  const double yaw = core::kPi / 6.0;
  const MotionState y = PredictMotion(MotionModel::kCv, State(1, 2, yaw, 10.0, 0.3, -2.0), 0.5);
  EXPECT_NEAR(y(kX), 1.0 + 5.0 * std::cos(yaw), 1e-12);
  EXPECT_NEAR(y(kY), 2.0 + 5.0 * std::sin(yaw), 1e-12);
  EXPECT_EQ(y(kYaw), yaw);
  EXPECT_EQ(y(kSpeed), 10.0);
  EXPECT_EQ(y(kYawRate), 0.0);
  EXPECT_EQ(y(kAccel), 0.0);
}

TEST(MotionModels, CaBrakesAlongTheHeading) {
  // 12 m/s braking at 4 m/s^2 for 1 s along -y: 12 - 2 = 10 m, 8 m/s.
  const MotionState y =
      PredictMotion(MotionModel::kCa, State(0, 0, -0.5 * core::kPi, 12.0, 0.2, -4.0), 1.0);
  EXPECT_NEAR(y(kX), 0.0, 1e-12);
  EXPECT_NEAR(y(kY), -10.0, 1e-12);
  EXPECT_NEAR(y(kSpeed), 8.0, 1e-12);
  EXPECT_EQ(y(kAccel), -4.0);
  EXPECT_EQ(y(kYawRate), 0.0);
}

TEST(MotionModels, JacobiansMatchCentralDifferences) {
  // Each model's closed-form Jacobian against central differences (h = 1e-6), at a turning and
  // at a nearly straight state (the CTRV small-yaw-rate branch). Tolerance 1e-6: the
  // differences' truncation error is O(h^2) times third derivatives of order v dt^3.
  const double dt = 0.05, h = 1e-6;
  for (const MotionModel model : kMotionModels) {
    for (const MotionState& x :
         {State(3, -2, 0.7, 9.0, 0.35, -1.5), State(3, -2, 2.9, 6.0, 2e-5, 0.8)}) {
      const MotionCovariance F = MotionJacobian(model, x, dt);
      for (int c = 0; c < 6; ++c) {
        MotionState plus = x, minus = x;
        plus(c) += h;
        minus(c) -= h;
        MotionState d = PredictMotion(model, plus, dt) - PredictMotion(model, minus, dt);
        d(kYaw) = core::WrapAngle(d(kYaw));
        for (int r = 0; r < 6; ++r) {
          EXPECT_NEAR(F(r, c), d(r) / (2.0 * h), 1e-6)
              << kMotionModelNames[static_cast<size_t>(model)] << " d" << r << "/d" << c;
        }
      }
    }
  }
}

TEST(MotionModels, ProcessNoiseByHand) {
  // CV at yaw 0, dt 0.1, sigma_a 0.5: G = [dt^2/2, 0, 0, dt, 0, 0], so Q_xx = 0.25 * 0.005^2,
  // Q_xv = 0.25 * 0.005 * 0.1, Q_vv = 0.25 * 0.01; the heading input gives Q_yaw,yaw =
  // sigma_w^2 dt^2 = 0.05^2 * 0.01. CA with sigma_j 4: Q_aa = 16 dt^2, Q_va = 16 dt^3 / 2.
  MotionNoiseConfig noise;
  noise.cv_accel_noise_mps2 = 0.5;
  noise.cv_yaw_rate_noise_radps = 0.05;
  noise.ca_jerk_noise_mps3 = 4.0;
  const MotionState x = State(0, 0, 0, 5, 0, 0);
  const MotionCovariance Q = ProcessNoise(MotionModel::kCv, x, noise, 0.1);
  EXPECT_NEAR(Q(kX, kX), 0.25 * 0.005 * 0.005, 1e-15);
  EXPECT_NEAR(Q(kX, kSpeed), 0.25 * 0.005 * 0.1, 1e-15);
  EXPECT_NEAR(Q(kSpeed, kSpeed), 0.25 * 0.01, 1e-15);
  EXPECT_NEAR(Q(kYaw, kYaw), 0.0025 * 0.01, 1e-15);
  EXPECT_EQ(Q(kY, kY), 0.0);
  EXPECT_EQ(Q(kAccel, kAccel), 0.0);
  const MotionCovariance Qa = ProcessNoise(MotionModel::kCa, x, noise, 0.1);
  EXPECT_NEAR(Qa(kAccel, kAccel), 16.0 * 0.01, 1e-14);
  EXPECT_NEAR(Qa(kSpeed, kAccel), 16.0 * 0.0005, 1e-14);
}

TEST(MotionModels, KalmanUpdateByHand) {
  // Prior P = I, R = 1 (position std 1 m): the posterior position is halfway to the measurement,
  // its variance 0.5; S = 2 I, so the squared Mahalanobis distance of a (2, 0) residual is 2 and
  // its log-likelihood -0.5 (2 + ln 4 + 2 ln 2 pi).
  GaussianState state;
  PoseMeasurement z;
  z.position_m = {2.0, 0.0};
  z.position_std_m = 1.0;
  const Innovation in = KalmanUpdatePose(z, state);
  EXPECT_NEAR(in.MahalanobisSquared(), 2.0, 1e-12);
  EXPECT_NEAR(in.LogLikelihood(), -0.5 * (2.0 + std::log(4.0) + 2.0 * std::log(2.0 * core::kPi)),
              1e-12);
  EXPECT_NEAR(state.x(kX), 1.0, 1e-12);
  EXPECT_NEAR(state.P(kX, kX), 0.5, 1e-12);
  EXPECT_NEAR(state.P(kSpeed, kSpeed), 1.0, 1e-12);  // uncorrelated: untouched
  // Yaw residuals wrap: a measured yaw of -pi + 0.1 against pi - 0.1 is +0.2.
  state.x(kYaw) = core::kPi - 0.1;
  z.position_m = {state.x(kX), state.x(kY)};
  z.use_yaw = true;
  z.yaw_rad = -core::kPi + 0.1;
  EXPECT_NEAR(PoseInnovation(state, z).residual(2), 0.2, 1e-12);
}

TEST(MotionModels, SpeedUpdateByHand) {
  // P_vv = 4 with a speed-acceleration covariance 1, a measured speed 3 m/s off with std 1:
  // S = 5, K = P e_v / S, so the speed moves 4/5 of the way and the acceleration 1/5 of the
  // residual; P_vv becomes 4 - 16/5 = 0.8; log-likelihood -0.5 (9/5 + ln 5 + ln 2 pi).
  GaussianState state;
  state.P(kSpeed, kSpeed) = 4.0;
  state.P(kSpeed, kAccel) = state.P(kAccel, kSpeed) = 1.0;
  state.x(kSpeed) = 2.0;
  EXPECT_NEAR(SpeedInnovationVariance(state, 1.0), 5.0, 1e-12);
  const double log_likelihood = KalmanUpdateSpeed(5.0, 1.0, state);
  EXPECT_NEAR(log_likelihood, -0.5 * (9.0 / 5.0 + std::log(5.0) + std::log(2.0 * core::kPi)),
              1e-12);
  EXPECT_NEAR(state.x(kSpeed), 2.0 + 0.8 * 3.0, 1e-12);
  EXPECT_NEAR(state.x(kAccel), 0.2 * 3.0, 1e-12);
  EXPECT_NEAR(state.x(kX), 0.0, 1e-12);  // uncorrelated: untouched
  EXPECT_NEAR(state.P(kSpeed, kSpeed), 0.8, 1e-12);
  EXPECT_NEAR(state.P(kAccel, kAccel), 1.0 - 1.0 / 5.0, 1e-12);
  EXPECT_NEAR(state.P(kX, kX), 1.0, 1e-12);
}

TEST(MotionModels, CaEkfTracksABrakingVehicle) {
  // A car at 12 m/s brakes at 4 m/s^2 from t = 1 s to a stop at t = 4 s, seen at 20 Hz with 5 cm
  // centre noise and the tracker's measurement std (0.2 m). From 1 s after the braking starts
  // until the stop, the CA EKF (defaults) estimates the deceleration within 0.8 m/s^2 (mean
  // error below 0.25) and the speed within 0.45 m/s (mean below 0.12); ten noise seeds.
  const double dt = 0.05, v0 = 12.0, decel = 4.0, t_brake = 1.0;
  const MotionNoiseConfig noise;
  double worst_a = 0.0, worst_v = 0.0, sum_a = 0.0, sum_v = 0.0;
  int n = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const core::CounterRng rng(seed, core::RandomPurpose::kPerception, 11);
    uint64_t k = 0;
    GaussianState state;
    state.x = State(0.0, 0.0, 0.0, v0, 0.0, 0.0);
    state.P.diagonal() << 0.0025, 0.0025, 0.01, 1.0, 0.01, 4.0;
    for (int step = 1; step * dt < 3.9; ++step) {
      const double t = step * dt, tb = std::max(0.0, t - t_brake);
      const double x_true = v0 * std::min(t, t_brake) + v0 * tb - 0.5 * decel * tb * tb;
      const double v_true = v0 - decel * tb, a_true = t > t_brake ? -decel : 0.0;
      EkfPredict(MotionModel::kCa, noise, dt, state);
      PoseMeasurement z;
      z.position_m = {x_true + 0.05 * rng.Normal(k), 0.05 * rng.Normal(k + 1)};
      k += 2;
      z.position_std_m = 0.2;
      KalmanUpdatePose(z, state);
      if (t < t_brake + 1.0) continue;
      const double e_a = std::abs(state.x(kAccel) - a_true);
      const double e_v = std::abs(state.x(kSpeed) - v_true);
      worst_a = std::max(worst_a, e_a);
      worst_v = std::max(worst_v, e_v);
      sum_a += e_a;
      sum_v += e_v;
      ++n;
    }
  }
  std::printf(
      "CA EKF, braking 4 m/s^2: accel error worst %.3f mean %.3f m/s^2, speed error worst %.3f "
      "mean %.3f m/s\n",
      worst_a, sum_a / n, worst_v, sum_v / n);
  EXPECT_LT(worst_a, 0.8);
  EXPECT_LT(sum_a / n, 0.25);
  EXPECT_LT(worst_v, 0.45);
  EXPECT_LT(sum_v / n, 0.12);
}

TEST(MotionModels, FlipHeadingDescribesTheSameMotion) {
  // Flipped, every model predicts the same positions; the covariance stays the same quadratic
  // form (P(v, x) changes sign with v).
  GaussianState state;
  state.x = State(1, 2, 0.3, 7.0, 0.2, -1.0);
  state.P(kX, kSpeed) = state.P(kSpeed, kX) = 0.3;
  GaussianState flipped = state;
  FlipHeading(flipped);
  EXPECT_NEAR(flipped.P(kX, kSpeed), -0.3, 1e-15);
  for (const MotionModel model : kMotionModels) {
    const MotionState a = PredictMotion(model, state.x, 0.5);
    const MotionState b = PredictMotion(model, flipped.x, 0.5);
    EXPECT_NEAR(a(kX), b(kX), 1e-12);
    EXPECT_NEAR(a(kY), b(kY), 1e-12);
  }
}

}  // namespace
}  // namespace jointsim::perception
