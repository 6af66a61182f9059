// The IMM estimator (perception/imm.h): each step against a hand computation, then the filter on
// a parked car, a turning car and a braking car.

#include "perception/imm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/pose2.h"
#include "core/random.h"

namespace jointsim::perception {
namespace {

constexpr double kDt = 0.05;

TEST(Imm, MixingProbabilitiesByHand) {
  // p = [[0.9 0.05 0.05] [0.1 0.8 0.1] [0.2 0.2 0.6]], mu = (0.5, 0.3, 0.2):
  // c = p^T mu = (0.45 + 0.03 + 0.04, 0.025 + 0.24 + 0.04, 0.025 + 0.03 + 0.12)
  //   = (0.52, 0.305, 0.175); mu_{i|j} = p_ij mu_i / c_j.
  ModeMatrix p;
  p << 0.9, 0.05, 0.05, 0.1, 0.8, 0.1, 0.2, 0.2, 0.6;
  const ImmMixing m = MixingProbabilities(p, ModeVector(0.5, 0.3, 0.2));
  EXPECT_NEAR(m.predicted(0), 0.52, 1e-15);
  EXPECT_NEAR(m.predicted(1), 0.305, 1e-15);
  EXPECT_NEAR(m.predicted(2), 0.175, 1e-15);
  EXPECT_NEAR(m.weights(0, 0), 0.45 / 0.52, 1e-15);
  EXPECT_NEAR(m.weights(1, 0), 0.03 / 0.52, 1e-15);
  EXPECT_NEAR(m.weights(2, 0), 0.04 / 0.52, 1e-15);
  EXPECT_NEAR(m.weights(0, 1), 0.025 / 0.305, 1e-15);
  EXPECT_NEAR(m.weights(1, 1), 0.24 / 0.305, 1e-15);
  EXPECT_NEAR(m.weights(2, 2), 0.12 / 0.175, 1e-15);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(m.weights.col(j).sum(), 1.0, 1e-15);
}

TEST(Imm, MergeGaussiansByHand) {
  // x positions 0, 2 and 4 with weights 0.5, 0.5, 0 and P = I: mean 1, variance
  // 0.5 (1 + 1) + 0.5 (1 + 1) = 2; the spread also correlates nothing else.
  std::array<GaussianState, 3> states;
  states[1].x(kX) = 2.0;
  states[2].x(kX) = 4.0;
  const GaussianState merged = MergeGaussians(states, ModeVector(0.5, 0.5, 0.0));
  EXPECT_NEAR(merged.x(kX), 1.0, 1e-15);
  EXPECT_NEAR(merged.P(kX, kX), 2.0, 1e-15);
  EXPECT_NEAR(merged.P(kY, kY), 1.0, 1e-15);
  EXPECT_NEAR(merged.P(kX, kY), 0.0, 1e-15);
  // Yaws either side of +-pi average to pi, not to 0.
  states[0].x(kYaw) = core::kPi - 0.1;
  states[1].x(kYaw) = -core::kPi + 0.1;
  const GaussianState yaw = MergeGaussians(states, ModeVector(0.5, 0.5, 0.0));
  EXPECT_NEAR(std::abs(yaw.x(kYaw)), core::kPi, 1e-12);
  EXPECT_NEAR(yaw.P(kYaw, kYaw), 1.0 + 0.01, 1e-12);
}

TEST(Imm, ModeProbabilitiesByHand) {
  // c = (0.5, 0.3, 0.2), likelihoods (1, 2, 0.5): (0.5, 0.6, 0.1) / 1.2.
  const ModeVector c(0.5, 0.3, 0.2);
  const ModeVector mu = UpdateModeProbabilities(c, ModeVector(0.0, std::log(2.0), std::log(0.5)));
  EXPECT_NEAR(mu(0), 0.5 / 1.2, 1e-15);
  EXPECT_NEAR(mu(1), 0.6 / 1.2, 1e-15);
  EXPECT_NEAR(mu(2), 0.1 / 1.2, 1e-15);
  // The same ratios from likelihoods that would underflow as plain numbers.
  const ModeVector far = UpdateModeProbabilities(
      c, ModeVector(-2000.0, -2000.0 + std::log(2.0), -2000.0 - std::log(2.0)));
  EXPECT_NEAR(far(1), 0.5, 1e-12);
}

TEST(Imm, PredictHandsOnThePredictedModeProbabilities) {
  ImmConfig config;
  ImmFilter filter;
  filter.probability = ModeVector(0.7, 0.2, 0.1);
  ImmPredict(config, kDt, filter);
  const ModeVector expected = config.transition.Matrix().transpose() * ModeVector(0.7, 0.2, 0.1);
  EXPECT_NEAR((filter.probability - expected).norm(), 0.0, 1e-15);
}

// A car's world pose and speed over time, seen at 20 Hz with centre and yaw noise (the box yaw
// known modulo pi).
PoseMeasurement Measure(const Eigen::Vector2d& p, double yaw, const core::CounterRng& rng,
                        uint64_t& k) {
  PoseMeasurement z;
  z.position_m = p + 0.05 * Eigen::Vector2d(rng.Normal(k), rng.Normal(k + 1));
  z.yaw_rad = core::WrapAngle(yaw + core::kPi / 180.0 * rng.Normal(k + 2));
  k += 3;
  z.use_yaw = true;
  z.position_std_m = 0.2;  // the tracker's default
  z.yaw_std_rad = 0.05;
  return z;
}

GaussianState Birth(const PoseMeasurement& z) {
  GaussianState s;
  s.x << z.position_m.x(), z.position_m.y(), z.yaw_rad, 0.0, 0.0, 0.0;
  s.P = MotionCovariance::Zero();
  s.P.diagonal() << 0.04, 0.04, 0.09, 64.0, 0.09, 4.0;
  return s;
}

TEST(Imm, ParkedCarStaysParked) {
  // A static car, 5 cm centre and 1 deg yaw noise, ten seeds: from 2 s on to 10 s the combined
  // speed never exceeds 0.1 m/s, and CV is the likeliest model.
  const ImmConfig config;
  double worst = 0.0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const core::CounterRng rng(seed, core::RandomPurpose::kPerception, 12);
    uint64_t k = 0;
    ImmFilter filter;
    ImmInitialise(Birth(Measure({12.0, 4.0}, 0.6, rng, k)), filter);
    for (int step = 1; step <= 200; ++step) {
      ImmPredict(config, kDt, filter);
      ImmUpdatePose(Measure({12.0, 4.0}, 0.6, rng, k), filter);
      if (step * kDt < 2.0) continue;
      worst = std::max(worst, std::abs(filter.combined.x(kSpeed)));
    }
    EXPECT_GT(filter.probability(0), filter.probability(1)) << "seed " << seed;
    EXPECT_GT(filter.probability(0), filter.probability(2)) << "seed " << seed;
  }
  std::printf("parked car, IMM, 10 seeds, 1-10 s: worst speed %.3f m/s\n", worst);
  EXPECT_LE(worst, 0.1);
}

TEST(Imm, ModeProbabilityMovesToCtrvOnATurn) {
  // 8 m/s straight for 4 s, then a 0.4 rad/s turn: the CTRV probability, low on the straight
  // (mean below 0.2 over its last 2 s), exceeds 0.8 on average over the turn's second second,
  // and the combined yaw rate is within 0.12 rad/s there. Five seeds.
  const ImmConfig config;
  const double v = 8.0, w = 0.4, t_turn = 4.0;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const core::CounterRng rng(seed, core::RandomPurpose::kPerception, 13);
    uint64_t k = 0;
    Eigen::Vector2d p(0.0, 0.0);
    double yaw = 0.0;
    ImmFilter filter;
    ImmInitialise(Birth(Measure(p, yaw, rng, k)), filter);
    double straight = 0.0, turning = 0.0, worst_rate = 0.0;
    int n_straight = 0, n_turning = 0;
    for (int step = 1; step * kDt <= t_turn + 2.0 + 1e-9; ++step) {
      const double t = step * kDt, rate = t > t_turn ? w : 0.0;
      // Exact CTRV motion of the truth over the step.
      if (rate != 0.0) {
        p += v / rate *
             Eigen::Vector2d(std::sin(yaw + rate * kDt) - std::sin(yaw),
                             std::cos(yaw) - std::cos(yaw + rate * kDt));
      } else {
        p += v * kDt * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
      }
      yaw += rate * kDt;
      ImmPredict(config, kDt, filter);
      ImmUpdatePose(Measure(p, yaw, rng, k), filter);
      if (t > t_turn - 2.0 && t <= t_turn) {
        straight += filter.probability(1);
        ++n_straight;
      }
      if (t > t_turn + 1.0) {
        turning += filter.probability(1);
        ++n_turning;
        worst_rate = std::max(worst_rate, std::abs(filter.combined.x(kYawRate) - w));
      }
    }
    std::printf("turn, seed %d: mean P(CTRV) straight %.3f, turning %.3f; yaw rate error %.3f\n",
                static_cast<int>(seed), straight / n_straight, turning / n_turning, worst_rate);
    EXPECT_LT(straight / n_straight, 0.2);
    EXPECT_GT(turning / n_turning, 0.8);
    EXPECT_LT(worst_rate, 0.12);
  }
}

TEST(Imm, BrakingCarSpeedFollowsAndCaGainsWeight) {
  // 12 m/s, braking at 4 m/s^2 from 2 s: from 1 s after the braking starts until the car is
  // down to 2 m/s the combined speed is within 0.4 m/s of the truth, and CA is likelier during
  // the braking than on the steady part before. Five seeds.
  const ImmConfig config;
  const double v0 = 12.0, decel = 4.0, t_brake = 2.0;
  double worst = 0.0;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const core::CounterRng rng(seed, core::RandomPurpose::kPerception, 14);
    uint64_t k = 0;
    ImmFilter filter;
    ImmInitialise(Birth(Measure({0.0, 0.0}, 0.0, rng, k)), filter);
    double ca_steady = 0.0, ca_braking = 0.0;
    int n_steady = 0, n_braking = 0;
    for (int step = 1; step * kDt < t_brake + 2.8; ++step) {
      const double t = step * kDt, tb = std::max(0.0, t - t_brake);
      const double x = v0 * std::min(t, t_brake) + v0 * tb - 0.5 * decel * tb * tb;
      const double v_true = v0 - decel * tb;
      ImmPredict(config, kDt, filter);
      ImmUpdatePose(Measure({x, 0.0}, 0.0, rng, k), filter);
      if (t > 1.0 && t <= t_brake) {
        ca_steady += filter.probability(2);
        ++n_steady;
      }
      if (t > t_brake + 0.5) {
        ca_braking += filter.probability(2);
        ++n_braking;
      }
      if (t > t_brake + 1.0 && t < t_brake + 2.5) {
        worst = std::max(worst, std::abs(filter.combined.x(kSpeed) - v_true));
      }
    }
    EXPECT_GT(ca_braking / n_braking, 0.5) << "seed " << seed;
    EXPECT_GT(ca_braking / n_braking, ca_steady / n_steady) << "seed " << seed;
  }
  std::printf("braking car, IMM, 5 seeds: worst speed error %.3f m/s\n", worst);
  EXPECT_LT(worst, 0.4);
}

}  // namespace
}  // namespace jointsim::perception
