// CTRV unscented Kalman filter (perception/ukf_ctrv.h).

#include "perception/ukf_ctrv.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::perception {
namespace {

TEST(Ctrv, ProcessFollowsTheCircleExactly) {
  // 8 m/s at 0.4 rad/s: a 20 m circle. After a quarter turn the car is at (20, 20) from
  // (0, 0) heading +x.
  CtrvState x;
  x << 0.0, 0.0, 0.0, 8.0, 0.4;
  const double quarter = 0.5 * core::kPi / 0.4;
  const CtrvState y = CtrvProcess(x, 0.0, 0.0, quarter);
  EXPECT_NEAR(y(kX), 20.0, 1e-9);
  EXPECT_NEAR(y(kY), 20.0, 1e-9);
  EXPECT_NEAR(y(kYaw), 0.5 * core::kPi, 1e-12);
  // Straight-line limit.
  x(kYawRate) = 0.0;
  EXPECT_NEAR(CtrvProcess(x, 0.0, 0.0, 2.0)(kX), 16.0, 1e-12);
}

TEST(Ukf, CarOnACircleSpeedAndYawRateAfterTwoSeconds) {
  // A car on a 20 m circle at 8 m/s (0.4 rad/s), seen at 20 Hz with 5 cm position noise and a
  // box yaw known only modulo pi, with 1 deg noise. Ten noise seeds; every step from 2 s to 6 s
  // must be within the bounds.
  const double dt = 0.05, v = 8.0, w = 0.4, radius = v / w;
  double worst_speed = 0.0, worst_rate = 0.0, worst_yaw = 0.0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const core::CounterRng rng(seed, core::RandomPurpose::kPerception, 1);
    uint64_t k = 0;
    CtrvFilter filter;
    // A steady turn is tracked best with little process noise; the tracker's defaults are set
    // for town traffic that brakes and turns (Tracker.CarOnACircleThroughTheTracker covers them).
    UkfConfig config;
    config.accel_noise_mps2 = 1.0;
    config.yaw_accel_noise_radps2 = 0.3;
    for (int step = 0; step <= 120; ++step) {
      const double t = step * dt, angle = w * t;
      const Eigen::Vector2d truth(10.0 + radius * std::sin(angle),
                                  -5.0 + radius * (1.0 - std::cos(angle)));
      const Eigen::Vector2d z = truth + 0.05 * Eigen::Vector2d(rng.Normal(k), rng.Normal(k + 1));
      k += 2;
      double box_yaw = core::WrapAngle(angle + core::kPi / 180.0 * rng.Normal(k++));
      if (box_yaw > 0.5 * core::kPi) box_yaw -= core::kPi;  // a box has no front
      if (box_yaw <= -0.5 * core::kPi) box_yaw += core::kPi;
      if (step == 0) {
        filter.x << z.x(), z.y(), box_yaw, 0.0, 0.0;
        filter.P.diagonal() << 0.0025, 0.0025, 0.09, 64.0, 0.09;
        continue;
      }
      UkfPredict(filter, config, dt);
      // Align the box yaw with the track (period pi), as the tracker does.
      double d = core::WrapAngle(box_yaw - filter.x(kYaw));
      if (d > 0.5 * core::kPi) d -= core::kPi;
      if (d <= -0.5 * core::kPi) d += core::kPi;
      UkfUpdatePose(filter, z, filter.x(kYaw) + d, true, 0.05, 0.03);
      if (filter.x(kSpeed) < 0.0) FlipHeading(filter);
      if (t >= 2.0) {
        worst_speed = std::max(worst_speed, std::abs(filter.x(kSpeed) - v));
        worst_rate = std::max(worst_rate, std::abs(filter.x(kYawRate) - w));
        worst_yaw = std::max(worst_yaw, std::abs(core::WrapAngle(filter.x(kYaw) - angle)));
      }
    }
  }
  std::printf(
      "circle, 10 seeds, t in [2, 6] s: worst |speed error| %.3f m/s, |yaw rate error| %.4f rad/s, "
      "|yaw error| %.2f deg\n",
      worst_speed, worst_rate, worst_yaw * 180.0 / core::kPi);
  EXPECT_LT(worst_speed, 0.2);
  EXPECT_LT(worst_rate, 0.05);
  EXPECT_LT(worst_yaw, 2.0 * core::kPi / 180.0);
}

TEST(Ukf, FlipHeadingDescribesTheSameMotion) {
  CtrvFilter f;
  f.x << 1.0, 2.0, 0.3, -5.0, 0.2;
  f.P = CtrvCovariance::Identity();
  f.P(2, 3) = f.P(3, 2) = 0.4;
  const CtrvState before = CtrvProcess(f.x, 0.0, 0.0, 1.0);
  FlipHeading(f);
  const CtrvState after = CtrvProcess(f.x, 0.0, 0.0, 1.0);
  EXPECT_NEAR(before(kX), after(kX), 1e-12);
  EXPECT_NEAR(before(kY), after(kY), 1e-12);
  EXPECT_DOUBLE_EQ(f.x(kSpeed), 5.0);
  EXPECT_DOUBLE_EQ(f.P(2, 3), -0.4);
}

TEST(Ukf, PredictionKeepsCovarianceSymmetricPositiveDefinite) {
  CtrvFilter f;
  f.x << 5.0, -2.0, 3.1, 12.0, -0.8;
  f.P.diagonal() << 0.04, 0.04, 0.5, 30.0, 0.5;
  for (int i = 0; i < 200; ++i) UkfPredict(f, UkfConfig{}, 0.05);
  EXPECT_TRUE(f.P.isApprox(f.P.transpose()));
  const Eigen::SelfAdjointEigenSolver<CtrvCovariance> eig(f.P);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace jointsim::perception
